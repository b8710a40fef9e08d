#pragma once
// Shared by the render tests: one headless GL context per test process, small synthetic
// volumes, GPU and CPU renders of them, and golden-image checks.

#include <array>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "rubble/octree/octree.hpp"
#include "rubble/render/camera.hpp"
#include "rubble/render/gl_context.hpp"
#include "rubble/render/gpu_octree.hpp"
#include "rubble/render/gpu_volume.hpp"
#include "rubble/render/image.hpp"
#include "rubble/render/ray_caster.hpp"
#include "rubble/render/render_target.hpp"
#include "rubble/voxel/material_volume.hpp"

namespace rubble::test {

inline constexpr int kWidth = 160;
inline constexpr int kHeight = 120;
// Golden tolerance: RMSE over RGB in 0..255 units. Renders on the same llvmpipe are identical;
// the margin absorbs other CPUs' rounding. A one-voxel shift of a test object gives several
// times this (GoldenTolerance.OneVoxelShiftExceedsIt).
inline constexpr double kGoldenRmse = 2.0;

// The process's context and ray caster, created on first use (headless).
render::GlContext& gl();
render::RayCaster& caster();

// A material volume whose voxels are set where `inside(x, y, z)` with palette index
// `colour(x, y, z)`; the palette has a few distinct colours.
voxel::MaterialVolume make_material(glm::ivec3 dims, const std::function<bool(int, int, int)>& inside,
                                    const std::function<int(int, int, int)>& colour = {});
// A sphere of radius r centred in a cube of side n, coloured by octant.
voxel::MaterialVolume make_sphere(int n, float r);
// The full-depth octree of a material volume (solid alpha).
octree::Octree solid_octree(const voxel::MaterialVolume& m);

// Renders objects (all of the same volume and octree, at the given model matrices) on the GPU,
// counting steps (RenderSettings::count_steps).
struct GpuRender {
  render::Image image;
  render::StepStats steps;
};
GpuRender render_gpu(const render::GpuVolume& volume, const render::GpuOctree* tree,
                     const std::vector<glm::mat4>& models, const render::Camera& camera,
                     const render::RenderSettings& settings, int width = kWidth, int height = kHeight);

// A camera orbiting the origin at `distance` times the radius of a box of `dims`.
render::Camera orbit_camera(glm::ivec3 dims, float azimuth, float elevation, float distance_in_radii = 2.2f);

// Compares with tests/render/golden/NAME.png (or rewrites it when RUBBLE_UPDATE_GOLDENS=1);
// the render is also written to the build tree's render-output/ to look at.
void expect_matches_golden(const std::string& name, const render::Image& image);

// Volume and iso modes of a scalar object drawn by the octree caster (with the tree of each
// mode) and by brute force: each within the golden tolerance, no ray capped. Returns the
// steps per ray, brute force and octree, per mode (volume first).
struct ModeSteps {
  double brute = 0.0, octree = 0.0;
};
std::array<ModeSteps, 2> expect_scalar_agreement(const render::GpuVolume& volume, const render::GpuOctree& alpha_tree,
                                                 const render::GpuOctree& iso_tree, const glm::mat4& model,
                                                 const render::Camera& camera, float iso_value, const std::string& what);

// Pixels that differ from the background colour of `settings`.
std::size_t covered_pixels(const render::Image& image, const render::RenderSettings& settings);

}  // namespace rubble::test
