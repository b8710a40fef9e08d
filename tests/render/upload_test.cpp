// After an edit only the dirty box goes to the GPU, and the picture is the one a full upload
// gives.

#include <gtest/gtest.h>

#include "render_support.hpp"
#include "rubble/voxel/edits.hpp"

namespace rubble::test {
namespace {

TEST(Upload, DirtyBoxUploadMatchesAFreshUpload) {
  gl();
  auto m = make_sphere(32, 13.0f);
  auto vol = render::GpuVolume::from_material(m);
  const std::uint64_t initial = vol.uploaded_bytes();
  EXPECT_EQ(initial, 32u * 32u * 32u);
  const voxel::DirtyBox box = voxel::carve_sphere(m.indices, glm::vec3(24.0f, 20.0f, 26.0f), 5.0f);
  ASSERT_FALSE(box.empty());
  const std::size_t sent = vol.update_region(m.indices, box);
  EXPECT_EQ(sent, static_cast<std::size_t>(box.voxel_count()));
  EXPECT_LT(sent, 32u * 32u * 32u / 8u) << "a crater must not re-send the object";

  const auto fresh = render::GpuVolume::from_material(m);
  const auto tree = solid_octree(m);
  // The octree of the edited volume replaces the old one's nodes in place when it fits, else it
  // is uploaded anew.
  render::GpuOctree gpu_tree(solid_octree(make_sphere(32, 13.0f)));
  const std::uint64_t before = gpu_tree.uploaded_bytes();
  const auto old_tree = solid_octree(make_sphere(32, 13.0f));
  if (tree.nodes.size() <= old_tree.nodes.size() && tree.bricks.size() <= old_tree.bricks.size()) {
    gpu_tree.update_range(tree, 0, tree.nodes.size(), 0, tree.bricks.size());
  } else {
    gpu_tree.upload(tree);
  }
  EXPECT_GT(gpu_tree.uploaded_bytes(), before);
  const glm::mat4 model = render::object_model(m.indices.dims(), glm::vec3(1));
  const auto camera = orbit_camera(m.indices.dims(), 40.0f, 30.0f);
  render::RenderSettings s;
  const auto edited = render_gpu(vol, nullptr, {model}, camera, s);
  const auto reference = render_gpu(fresh, nullptr, {model}, camera, s);
  EXPECT_EQ(render::compare_images(edited.image, reference.image).rmse, 0.0);
  s.traversal = render::Traversal::Octree;
  const auto octree_image = render_gpu(vol, &gpu_tree, {model}, camera, s);
  EXPECT_LE(render::compare_images(octree_image.image, reference.image).rmse, kGoldenRmse);
}

TEST(Upload, ModeThatTheVolumeCannotShowIsAnError) {
  gl();
  const auto m = make_sphere(8, 3.0f);
  const auto vol = render::GpuVolume::from_material(m);
  render::RenderTarget target(16, 16);
  render::RenderSettings s;
  s.mode = render::RenderMode::Volume;
  const render::RenderObject object{&vol, nullptr, glm::mat4(1.0f)};
  auto r = caster().render(target, render::Camera{}, {&object, 1}, s);
  EXPECT_FALSE(r.ok());
  s.mode = render::RenderMode::Solid;
  s.traversal = render::Traversal::Octree;
  EXPECT_FALSE(caster().render(target, render::Camera{}, {&object, 1}, s).ok());
}

}  // namespace
}  // namespace rubble::test
