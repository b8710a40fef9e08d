#pragma once
// The 2011 study's CPU ray caster, kept as a baseline: one ray per pixel walking the CPU
// octree with the same cell walk and shading as the GPU programs (solid, volume, iso), on the thread pool (whose workers
// produce pixels only and never touch GL).

#include <span>

#include "rubble/octree/octree.hpp"
#include "rubble/render/camera.hpp"
#include "rubble/render/image.hpp"
#include "rubble/render/ray_caster.hpp"
#include "rubble/render/render_target.hpp"
#include "rubble/voxel/dense_volume.hpp"
#include "rubble/voxel/material_volume.hpp"
#include "rubble/voxel/transfer_function.hpp"

namespace rubble::render {

struct CpuRenderObject {
  const voxel::MaterialVolume* material = nullptr;
  const octree::Octree* tree = nullptr;
  glm::mat4 model{1.0f};  // voxel coordinates -> world
  // The deepest level drawn (a progressive build's ready level), as RenderObject::draw_level;
  // the settings' draw_level still caps it.
  int draw_level = 1 << 20;
};

// Solid mode (settings.mode must be Solid). threads <= 0: the hardware's thread count.
// `steps` (optional) receives the steps per ray over pixels whose rays entered a box.
Image cpu_render_solid(const Camera& camera, int width, int height, std::span<const CpuRenderObject> objects,
                       const RenderSettings& settings, int threads = 0, StepStats* steps = nullptr);

// Volume and iso modes over scanned data: the same sampling and shading as shaders/volume.frag
// and shaders/iso.frag (trilinear samples every settings.step voxels, the transfer function's
// table, opacity corrected for the step, early termination at 0.95; the iso crossing refined
// linearly; gradient normals, two-sided diffuse + ambient), skipping the empty cells of the
// object's render octree (render_octree.hpp) as the GPU does.
struct CpuScalarObject {
  const voxel::ScalarVolume* volume = nullptr;
  const voxel::TransferFunction* tf = nullptr;
  const octree::Octree* tree = nullptr;  // build_scalar_octree of the same mode
  glm::mat4 model{1.0f};
};
Image cpu_render_scalar(const Camera& camera, int width, int height, std::span<const CpuScalarObject> objects,
                        const RenderSettings& settings, int threads = 0, StepStats* steps = nullptr);

}  // namespace rubble::render
