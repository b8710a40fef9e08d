#pragma once
// The 2011 study's CPU ray caster, kept as a baseline: one ray per pixel walking the CPU
// octree with the same cell walk and shading as shaders/solid.frag, on worker threads (which
// produce pixels only and never touch GL).

#include <span>

#include "rubble/octree/octree.hpp"
#include "rubble/render/camera.hpp"
#include "rubble/render/image.hpp"
#include "rubble/render/ray_caster.hpp"
#include "rubble/render/render_target.hpp"
#include "rubble/voxel/material_volume.hpp"

namespace rubble::render {

struct CpuRenderObject {
  const voxel::MaterialVolume* material = nullptr;
  const octree::Octree* tree = nullptr;
  glm::mat4 model{1.0f};  // voxel coordinates -> world
};

// Solid mode (settings.mode must be Solid). threads <= 0: the hardware's thread count.
// `steps` (optional) receives the steps per ray over pixels whose rays entered a box.
Image cpu_render_solid(const Camera& camera, int width, int height, std::span<const CpuRenderObject> objects,
                       const RenderSettings& settings, int threads = 0, StepStats* steps = nullptr);

}  // namespace rubble::render
