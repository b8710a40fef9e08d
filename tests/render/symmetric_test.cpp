// Objects centred in their boxes, with the symmetry of the eight octants, and every MagicaVoxel
// model of the test data: the octree casters (GPU and CPU) draw what brute-force marching
// draws, in solid, volume and iso modes, from several directions. The study's subdivision rule
// collapses these shapes into their root and fails the same comparison (checked too, so the
// test can tell).

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "render_support.hpp"
#include "rubble/octree/alpha_lut.hpp"
#include "rubble/octree/full_build.hpp"
#include "rubble/render/cpu_ray_caster.hpp"
#include "rubble/render/render_octree.hpp"
#include "rubble/voxel/vox_io.hpp"
#include "symmetric_shapes.hpp"
#include "test_support.hpp"

namespace rubble::test {
namespace {

using render::RenderMode;
using render::RenderSettings;
using render::Traversal;

constexpr int kSide = 32;

RenderSettings settings(RenderMode mode, Traversal t) {
  RenderSettings s;
  s.mode = mode;
  s.traversal = t;
  return s;
}

struct View {
  float azimuth, elevation;
};
constexpr View kViews[] = {{35.0f, 20.0f}, {125.0f, -15.0f}, {215.0f, 50.0f}, {305.0f, 5.0f}};

// Solid mode: GPU octree and CPU octree casters against GPU brute force, one view. Returns the
// GPU octree's RMSE against brute force.
double solid_rmse(const voxel::MaterialVolume& m, const octree::Octree& tree, View view, const std::string& what,
                  bool expect_match = true, const char* golden = nullptr) {
  const auto vol = render::GpuVolume::from_material(m);
  const render::GpuOctree gpu_tree(tree);
  const glm::ivec3 dims = m.indices.dims();
  const glm::mat4 model = render::object_model(dims, glm::vec3(1), glm::vec3(0));
  const auto camera = orbit_camera(dims, view.azimuth, view.elevation, 2.0f);
  const auto brute = render_gpu(vol, nullptr, {model}, camera, settings(RenderMode::Solid, Traversal::BruteForce));
  const auto oct = render_gpu(vol, &gpu_tree, {model}, camera, settings(RenderMode::Solid, Traversal::Octree));
  const double gpu = render::compare_images(brute.image, oct.image).rmse;
  if (golden) expect_matches_golden(golden, oct.image);
  if (!expect_match) return gpu;
  const render::CpuRenderObject cpu_object{&m, &tree, model};
  const auto cpu_image = render::cpu_render_solid(camera, kWidth, kHeight, {&cpu_object, 1},
                                                  settings(RenderMode::Solid, Traversal::Octree), 2, nullptr);
  const double cpu = render::compare_images(brute.image, cpu_image).rmse;
  EXPECT_LE(gpu, kGoldenRmse) << what << ": GPU octree vs brute force";
  EXPECT_LE(cpu, kGoldenRmse) << what << ": CPU octree vs brute force";
  EXPECT_GT(covered_pixels(brute.image, settings(RenderMode::Solid, Traversal::BruteForce)), 0u) << what;
  std::printf("%-28s az %3.0f el %3.0f: GPU octree RMSE %.3f, CPU RMSE %.3f, steps/ray brute %.2f octree %.2f\n",
              what.c_str(), view.azimuth, view.elevation, gpu, cpu, brute.steps.mean, oct.steps.mean);
  return gpu;
}

voxel::MaterialVolume shape_material(const SymmetricShape& shape) {
  return make_material(
      glm::ivec3(kSide), [&](int x, int y, int z) { return shape.inside(x, y, z, kSide); },
      [](int x, int y, int z) {
        return 1 + (x * 2 >= kSide ? 1 : 0) + (y * 2 >= kSide ? 2 : 0) + (z * 2 >= kSide ? 4 : 0);
      });
}

TEST(Symmetric, SolidShapesMatchBruteForce) {
  gl();
  for (const SymmetricShape& shape : symmetric_shapes()) {
    const auto m = shape_material(shape);
    const auto tree = solid_octree(m);
    const std::string golden = "symmetric_" + shape.name + "_solid";
    solid_rmse(m, tree, kViews[0], shape.name, true, golden.c_str());
    solid_rmse(m, tree, kViews[2], shape.name);
  }
}

TEST(Symmetric, StudyRuleDrawsTheShapesAsBlocks) {
  // The comparison above can fail: under the 2011 rule every one of these trees is one root
  // node and the octree caster draws the whole box.
  gl();
  for (const SymmetricShape& shape : symmetric_shapes()) {
    const auto m = shape_material(shape);
    const auto study = octree::build_octree(m.indices, octree::AlphaLut::solid8(), {.rule = octree::SubdivisionRule::Study});
    EXPECT_EQ(study.nodes.size(), 1u) << shape.name;
    EXPECT_GT(solid_rmse(m, study, kViews[0], shape.name, false), 4.0 * kGoldenRmse) << shape.name;
  }
}

// A scalar volume of the shape: values falling off from the centre, 0 outside.
voxel::Volume8 shape_field(const SymmetricShape& shape) {
  auto v = voxel::Volume8::create(glm::ivec3(kSide)).value();
  for (int z = 0; z < kSide; ++z)
    for (int y = 0; y < kSide; ++y)
      for (int x = 0; x < kSide; ++x)
        if (shape.inside(x, y, z, kSide))
          v.set(x, y, z, static_cast<std::uint8_t>(std::lround(255.0f - 250.0f * Centred(x, y, z, kSide).r())));
  return v;
}

TEST(Symmetric, VolumeAndIsoShapesMatchBruteForce) {
  gl();
  const auto tf = voxel::TransferFunction::from_points({{0.0f, {0, 0, 0, 0}},
                                                        {40.0f, {0.2f, 0.4f, 0.9f, 0.0f}},
                                                        {150.0f, {0.9f, 0.7f, 0.3f, 0.3f}},
                                                        {255.0f, {1, 1, 1, 0.9f}}})
                      .value();
  const std::uint8_t iso = 140;
  for (const SymmetricShape& shape : symmetric_shapes()) {
    const voxel::ScalarVolume scalar = shape_field(shape);
    const auto vol = render::GpuVolume::from_scalar(scalar, tf);
    const glm::ivec3 dims(kSide);
    const glm::mat4 model = render::object_model(dims, glm::vec3(1), glm::vec3(0));
    const render::GpuOctree alpha_tree(render::build_scalar_octree(scalar, RenderMode::Volume, tf, 0.0f));
    const render::GpuOctree iso_tree(render::build_scalar_octree(scalar, RenderMode::Isosurface, tf, float(iso) / 255.0f));
    for (View view : {kViews[1], kViews[3]})
      expect_scalar_agreement(vol, alpha_tree, iso_tree, model, orbit_camera(dims, view.azimuth, view.elevation, 2.0f),
                              float(iso) / 255.0f, shape.name + " az " + std::to_string(int(view.azimuth)));
    // Empty space is skipped: the scalar octrees are not one node (but the checkerboard's, whose
    // one-voxel dilation fills the box: nothing there can be skipped).
    if (shape.name != "checkerboard") {
      EXPECT_GT(render::build_scalar_octree(scalar, RenderMode::Volume, tf, 0.0f).nodes.size(), 1u) << shape.name;
    }
  }
}

TEST(Symmetric, EveryTestdataModelFromFourDirections) {
  gl();
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(testdata_dir() / "vox")) {
    if (entry.path().extension() != ".vox") continue;
    auto file = voxel::load_vox(entry.path());
    ASSERT_TRUE(file.ok()) << file.error().message;
    const std::string name = entry.path().filename().string();
    for (std::size_t i = 0; i < file->models.size(); ++i) {
      const auto m = file->material(i, name);
      const auto tree = solid_octree(m);
      for (View view : kViews) solid_rmse(m, tree, view, name + " model " + std::to_string(i));
    }
    ++files;
  }
  EXPECT_GE(files, 8);
}

}  // namespace
}  // namespace rubble::test
