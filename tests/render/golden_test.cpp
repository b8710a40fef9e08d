// Golden images: small headless renders compared with tests/render/golden/*.png by a
// tolerance that a one-voxel shift exceeds. RUBBLE_UPDATE_GOLDENS=1 rewrites them.

#include <gtest/gtest.h>

#include "render_support.hpp"
#include "rubble/octree/alpha_lut.hpp"
#include "rubble/octree/full_build.hpp"
#include "rubble/render/debug_lines.hpp"
#include "rubble/voxel/raw_io.hpp"
#include "rubble/voxel/vox_io.hpp"
#include "test_support.hpp"

namespace rubble::test {
namespace {

using render::RenderMode;
using render::RenderSettings;
using render::Traversal;

RenderSettings solid(Traversal t = Traversal::BruteForce) {
  RenderSettings s;
  s.mode = RenderMode::Solid;
  s.traversal = t;
  return s;
}

TEST(Golden, SolidSphere) {
  gl();
  const auto m = make_sphere(16, 7.0f);
  const auto vol = render::GpuVolume::from_material(m);
  const auto r = render_gpu(vol, nullptr, {render::object_model(m.indices.dims(), glm::vec3(1))},
                            orbit_camera(m.indices.dims(), 30.0f, 25.0f), solid());
  expect_matches_golden("solid_sphere_16", r.image);
}

TEST(Golden, SolidRotated45OnTwoAxes) {
  gl();
  const auto m = make_material(glm::ivec3(12, 6, 16), [](int, int, int) { return true; },
                               [](int x, int y, int z) { return 1 + (x + y + z) % 8; });
  const auto vol = render::GpuVolume::from_material(m);
  const auto r = render_gpu(vol, nullptr, {render::object_model(m.indices.dims(), glm::vec3(1), {45.0f, 45.0f, 0.0f})},
                            orbit_camera(m.indices.dims(), 0.0f, 0.0f), solid());
  expect_matches_golden("solid_rotated_45_45", r.image);
}

TEST(Golden, OverlappingObjectsIntersect) {
  gl();
  const auto m = make_sphere(16, 7.5f);
  const auto vol = render::GpuVolume::from_material(m);
  const auto r = render_gpu(vol, nullptr,
                            {render::object_model(m.indices.dims(), glm::vec3(1), {}, {-4.0f, 0.0f, 0.0f}),
                             render::object_model(m.indices.dims(), glm::vec3(1), {0.0f, 40.0f, 0.0f}, {4.0f, 1.0f, 2.0f})},
                            orbit_camera(m.indices.dims(), 20.0f, 20.0f, 2.6f), solid());
  expect_matches_golden("solid_overlapping", r.image);
}

// A radial scalar field: high in the middle, zero near the faces.
voxel::Volume8 radial_field(int n) {
  auto v = voxel::Volume8::create(glm::ivec3(n)).value();
  const float c = 0.5f * float(n);
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        const float d = glm::length(glm::vec3(x, y, z) + 0.5f - c) / (0.45f * float(n));
        v.set(x, y, z, static_cast<std::uint8_t>(255.0f * std::max(0.0f, 1.0f - d)));
      }
  return v;
}

voxel::TransferFunction test_transfer_function() {
  return voxel::TransferFunction::from_points({{0.0f, {0, 0, 0, 0}},
                                               {60.0f, {0.2f, 0.3f, 0.9f, 0.0f}},
                                               {120.0f, {0.3f, 0.9f, 0.4f, 0.08f}},
                                               {200.0f, {1.0f, 0.6f, 0.2f, 0.5f}},
                                               {255.0f, {1.0f, 1.0f, 1.0f, 0.9f}}})
      .value();
}

TEST(Golden, VolumeRadialField) {
  gl();
  const voxel::ScalarVolume field = radial_field(32);
  const auto vol = render::GpuVolume::from_scalar(field, test_transfer_function());
  RenderSettings s;
  s.mode = RenderMode::Volume;
  const auto r = render_gpu(vol, nullptr, {render::object_model(glm::ivec3(32), glm::vec3(1))},
                            orbit_camera(glm::ivec3(32), 30.0f, 20.0f), s);
  expect_matches_golden("volume_radial_32", r.image);
}

TEST(Golden, IsosurfaceRadialField) {
  gl();
  const voxel::ScalarVolume field = radial_field(32);
  const auto vol = render::GpuVolume::from_scalar(field, test_transfer_function());
  RenderSettings s;
  s.mode = RenderMode::Isosurface;
  s.iso_value = 100.0f / 255.0f;
  const auto r = render_gpu(vol, nullptr, {render::object_model(glm::ivec3(32), glm::vec3(1))},
                            orbit_camera(glm::ivec3(32), 30.0f, 20.0f), s);
  expect_matches_golden("iso_radial_32", r.image);
}

TEST(Golden, TestdataDeerVox) {
  gl();
  auto file = voxel::load_vox(testdata_dir() / "vox" / "deer.vox");
  ASSERT_TRUE(file.ok()) << file.error().message;
  const auto m = file->material(0, "deer");
  const auto vol = render::GpuVolume::from_material(m);
  const auto r = render_gpu(vol, nullptr, {render::object_model(m.indices.dims(), glm::vec3(1))},
                            orbit_camera(m.indices.dims(), 35.0f, 20.0f, 1.9f), solid());
  expect_matches_golden("testdata_deer", r.image);
}

TEST(Golden, TestdataBrainVolumeAndIso) {
  gl();
  const auto path = testdata_dir() / "raw" / "mni152_gm_197x233x189_u8.raw.gz";
  auto format = voxel::resolve_raw_format(path);
  ASSERT_TRUE(format.ok()) << format.error().message;
  auto brain = voxel::load_raw(path, format.value());
  ASSERT_TRUE(brain.ok()) << brain.error().message;
  const auto tf = voxel::TransferFunction::from_points({{0.0f, {0, 0, 0, 0}},
                                                        {40.0f, {0.6f, 0.4f, 0.3f, 0.0f}},
                                                        {160.0f, {0.9f, 0.7f, 0.55f, 0.15f}},
                                                        {255.0f, {1.0f, 0.95f, 0.9f, 0.6f}}})
                      .value();
  const auto vol = render::GpuVolume::from_scalar(brain.value(), tf);
  const glm::ivec3 dims = voxel::dims_of(brain.value());
  RenderSettings s;
  s.mode = RenderMode::Volume;
  s.step = 1.0f;
  const auto model = render::object_model(dims, glm::vec3(1));
  const auto camera = orbit_camera(dims, 60.0f, 15.0f, 2.0f);
  expect_matches_golden("testdata_brain_volume", render_gpu(vol, nullptr, {model}, camera, s).image);
  s.mode = RenderMode::Isosurface;
  s.iso_value = 128.0f / 255.0f;
  expect_matches_golden("testdata_brain_iso", render_gpu(vol, nullptr, {model}, camera, s).image);
}

// The study's wire-frame of one octree level, drawn over the object and depth-tested against
// the depth the ray caster wrote.
TEST(Golden, OctreeLevelWireFrame) {
  gl();
  const auto m = make_sphere(32, 13.0f);
  const auto vol = render::GpuVolume::from_material(m);
  const auto tree = solid_octree(m);
  const glm::mat4 model = render::object_model(m.indices.dims(), glm::vec3(1));
  const auto camera = orbit_camera(m.indices.dims(), 30.0f, 25.0f);
  render::RenderTarget target(kWidth, kHeight);
  const render::RenderObject object{&vol, nullptr, model};
  ASSERT_TRUE(caster().render(target, camera, {&object, 1}, solid()).ok());
  auto lines = render::DebugLines::create();
  ASSERT_TRUE(lines.ok()) << lines.error().message;
  // Level 2 of a 32^3 sphere: 8^3 cells; every one that holds part of the sphere exists.
  const std::size_t boxes = render::add_octree_level(lines.value(), tree, 2, model);
  EXPECT_GT(boxes, 8u);
  EXPECT_LE(boxes, 64u);
  EXPECT_EQ(lines->line_count(), boxes * 12);
  lines->draw(target, camera);
  expect_matches_golden("solid_sphere_wireframe_level2", target.read_color());
}

// The tolerance means something: moving the object by one voxel breaks it.
TEST(GoldenTolerance, OneVoxelShiftExceedsIt) {
  gl();
  const auto m = make_sphere(16, 7.0f);
  const auto vol = render::GpuVolume::from_material(m);
  const auto camera = orbit_camera(m.indices.dims(), 30.0f, 25.0f);
  const auto base = render_gpu(vol, nullptr, {render::object_model(m.indices.dims(), glm::vec3(1))}, camera, solid());
  for (glm::vec3 shift : {glm::vec3(1, 0, 0), glm::vec3(0, 1, 0), glm::vec3(0, 0, 1)}) {
    const auto moved =
        render_gpu(vol, nullptr, {render::object_model(m.indices.dims(), glm::vec3(1), {}, shift)}, camera, solid());
    const double rmse = render::compare_images(base.image, moved.image).rmse;
    EXPECT_GT(rmse, 2.0 * kGoldenRmse) << "shift " << shift.x << "," << shift.y << "," << shift.z;
  }
}

}  // namespace
}  // namespace rubble::test
