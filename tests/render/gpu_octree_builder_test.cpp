// The octree generated on the GPU (render::GpuOctreeBuilder, compute shaders on llvmpipe here)
// is node for node, brick for brick the CPU's (octree::build_octree, exact rule): read back
// with glGetBufferSubData from the buffers the ray caster reads, on the inputs that can go wrong.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "render_support.hpp"
#include "rubble/core/rng.hpp"
#include "rubble/octree/full_build.hpp"
#include "rubble/render/gpu_octree_builder.hpp"
#include "rubble/voxel/edits.hpp"
#include "rubble/voxel/vox_io.hpp"
#include "test_support.hpp"

namespace rubble::test {
namespace {

render::GpuOctreeBuilder& builder() {
  gl();
  static render::GpuOctreeBuilder b = [] {
    auto r = render::GpuOctreeBuilder::create();
    if (!r) {
      ADD_FAILURE() << r.error().message;
      std::abort();
    }
    return std::move(r).value();
  }();
  return b;
}

void expect_same_tree(const octree::Octree& cpu, const octree::Octree& gpu, const std::string& what) {
  SCOPED_TRACE(what);
  EXPECT_EQ(gpu.dims, cpu.dims);
  EXPECT_EQ(gpu.max_level, cpu.max_level);
  EXPECT_EQ(gpu.depth, cpu.depth);
  EXPECT_EQ(gpu.node_levels, cpu.node_levels);
  EXPECT_EQ(gpu.uses_bricks(), cpu.uses_bricks());
  EXPECT_EQ(gpu.root_subdivided, cpu.root_subdivided);
  EXPECT_EQ(gpu.root_filled, cpu.root_filled);
  EXPECT_EQ(gpu.level_begin, cpu.level_begin);
  ASSERT_EQ(gpu.nodes.size(), cpu.nodes.size());
  ASSERT_EQ(gpu.bricks.size(), cpu.bricks.size());
  for (std::size_t i = 0; i < cpu.nodes.size(); ++i) {
    const octree::Node &a = cpu.nodes[i], &b = gpu.nodes[i];
    ASSERT_TRUE(a == b) << "node " << i << ": cpu {" << a.first_child << ", " << int(a.child_mask) << ", "
                        << int(a.leaf_mask) << ", " << a.average << "} gpu {" << b.first_child << ", "
                        << int(b.child_mask) << ", " << int(b.leaf_mask) << ", " << b.average << "}";
  }
  for (std::size_t i = 0; i < cpu.bricks.size(); ++i) ASSERT_EQ(gpu.bricks[i], cpu.bricks[i]) << "brick " << i;
}

// Builds on the GPU and the CPU at full depth and at the given cuts and compares.
template <class T>
void expect_gpu_matches_cpu(const voxel::DenseVolume<T>& volume, const render::GpuVolume& gpu_volume,
                            const octree::AlphaLut& alpha, const std::string& what,
                            std::initializer_list<int> depths = {-1}, float threshold = 0.0f) {
  for (const int depth : depths) {
    const octree::BuildSettings settings{.depth = depth, .threshold = threshold};
    const octree::Octree cpu = octree::build_octree(volume, alpha, settings);
    render::GpuOctree tree;
    auto info = builder().build(gpu_volume, alpha, settings, tree);
    ASSERT_TRUE(info.ok()) << info.error().message;
    expect_same_tree(cpu, render::GpuOctreeBuilder::download(tree, info.value()),
                     what + " depth " + std::to_string(depth) + " threshold " + std::to_string(threshold));
    EXPECT_EQ(tree.root_subdivided(), cpu.root_subdivided);
    EXPECT_EQ(tree.root_filled(), cpu.root_filled);
    EXPECT_EQ(tree.uses_bricks(), cpu.uses_bricks());
  }
}

void expect_material(const voxel::MaterialVolume& m, const std::string& what, std::initializer_list<int> depths = {-1}) {
  const auto gv = render::GpuVolume::from_material(m);
  expect_gpu_matches_cpu(m.indices, gv, octree::AlphaLut::solid8(), what, depths);
}

TEST(GpuOctreeBuilder, SolidSphereCentredInACube) {
  builder();  // the context first: GpuVolume needs it
  // Symmetric about the centre: under the study's rule this collapsed into its root.
  expect_material(make_sphere(32, 13.0f), "sphere32", {-1, 0, 1, 2, 3, 4});
  expect_material(make_sphere(33, 14.0f), "sphere33");
}

TEST(GpuOctreeBuilder, NonPowerOfTwoDims) {
  builder();  // the context first: GpuVolume needs it
  Rng rng(15);
  for (const glm::ivec3 dims : {glm::ivec3(37, 41, 3), glm::ivec3(13, 7, 9), glm::ivec3(1, 1, 70), glm::ivec3(5, 3, 2)}) {
    // Blobs and random voxels: uniform bricks, mixed bricks and partial bricks at the edges.
    auto m = make_material(dims, [&](int x, int y, int z) {
      const bool blob = (x / 4 + y / 3 + z / 2) % 3 == 0;
      return blob || rng.uniform_int(0, 9) == 0;
    });
    const std::string name = std::to_string(dims.x) + "x" + std::to_string(dims.y) + "x" + std::to_string(dims.z);
    expect_material(m, name, {-1, 0, 1, octree::max_level_for(dims) - 1});
  }
}

TEST(GpuOctreeBuilder, TinyVolumes) {
  builder();  // the context first: GpuVolume needs it
  for (const glm::ivec3 dims : {glm::ivec3(1), glm::ivec3(2), glm::ivec3(2, 1, 2), glm::ivec3(3, 2, 1), glm::ivec3(4)}) {
    for (int pattern = 0; pattern < 3; ++pattern) {
      auto m = make_material(dims, [&](int x, int y, int z) {
        return pattern == 0 ? true : pattern == 1 ? ((x + y + z) & 1) == 0 : (x == 0 && y == 0 && z == 0);
      });
      expect_material(m, "tiny " + std::to_string(dims.x) + "x" + std::to_string(dims.y) + "x" + std::to_string(dims.z) +
                             " pattern " + std::to_string(pattern),
                      {-1, 0, 1});
    }
  }
}

TEST(GpuOctreeBuilder, EmptyAndFullVolumes) {
  builder();  // the context first: GpuVolume needs it
  for (const glm::ivec3 dims : {glm::ivec3(16), glm::ivec3(20, 17, 9)}) {
    expect_material(make_material(dims, [](int, int, int) { return false; }), "empty", {-1, 0, 2});
    expect_material(make_material(dims, [](int, int, int) { return true; }), "full", {-1, 0, 2});
  }
}

TEST(GpuOctreeBuilder, RandomVoxelsNeedEveryLevelOfTheScan) {
  builder();  // the context first: GpuVolume needs it
  // Independent random voxels: every brick mixed, 42^3 = 74088 bricks at the brick level, so
  // the scan recurses twice (blocks of 256: 74089 -> 290 -> 2 -> 1).
  Rng rng(3);
  expect_material(make_material(glm::ivec3(168), [&](int, int, int) { return rng.uniform_int(0, 1) == 0; }),
                  "random 168^3");
}

TEST(GpuOctreeBuilder, SumsBeyond32Bits) {
  builder();  // the context first: GpuVolume needs it
  // 257^3 voxels of alpha 255: the root's sum (4.3e9) needs the shaders' 64-bit pieces, and its
  // cell (512^3 voxels) the average's shift by 27.
  expect_material(make_material(glm::ivec3(257), [](int, int, int) { return true; }), "full 257^3", {-1, 3});
}

TEST(GpuOctreeBuilder, ScalarThroughAWindowedTransferFunction) {
  builder();  // the context first: GpuVolume needs it
  // 16-bit data through a window, with a two-value step and a transparent notch.
  auto tf = voxel::TransferFunction::from_points(
      {{0.0f, {1, 1, 1, 0.0f}}, {90.0f, {1, 1, 1, 0.0f}}, {100.0f, {1, 1, 1, 0.6f}}, {150.0f, {1, 1, 1, 0.6f}},
       {160.0f, {1, 1, 1, 0.0f}}, {170.0f, {1, 1, 1, 0.0f}}, {200.0f, {1, 1, 1, 1.0f}}, {255.0f, {1, 1, 1, 1.0f}}},
      {10000.0f, 50000.0f});
  ASSERT_TRUE(tf.ok()) << tf.error().message;
  auto v16 = voxel::Volume16::create({29, 24, 19});
  ASSERT_TRUE(v16.ok());
  Rng rng(7);
  for (int z = 0; z < 19; ++z)
    for (int y = 0; y < 24; ++y)
      for (int x = 0; x < 29; ++x) {
        const float r = std::sqrt(float((x - 14) * (x - 14) + (y - 12) * (y - 12) + (z - 9) * (z - 9)));
        const int v = static_cast<int>(60000.0f - r * 3500.0f) + static_cast<int>(rng.uniform_int(-300, 300));
        v16->set(x, y, z, static_cast<std::uint16_t>(std::clamp(v, 0, 65535)));
      }
  const voxel::ScalarVolume scalar = v16.value();
  const auto gv = render::GpuVolume::from_scalar(scalar, tf.value());
  const auto lut = octree::AlphaLut::from_transfer_function16(tf.value());
  for (const float threshold : {0.0f, 0.3f, 0.39f})
    expect_gpu_matches_cpu(v16.value(), gv, lut, "scalar16", {-1, 2, 3}, threshold);

  // And 8-bit data through the ramp.
  auto v8 = voxel::Volume8::create({21, 18, 16});
  ASSERT_TRUE(v8.ok());
  for (int z = 0; z < 16; ++z)
    for (int y = 0; y < 18; ++y)
      for (int x = 0; x < 21; ++x) v8->set(x, y, z, static_cast<std::uint8_t>(x < 10 ? 0 : (x * 11 + y * 3 + z) % 256));
  const voxel::ScalarVolume scalar8 = v8.value();
  const auto tf8 = voxel::TransferFunction::ramp();
  const auto gv8 = render::GpuVolume::from_scalar(scalar8, tf8);
  expect_gpu_matches_cpu(v8.value(), gv8, octree::AlphaLut::from_transfer_function8(tf8), "scalar8", {-1, 2}, 0.2f);
}

TEST(GpuOctreeBuilder, MagicaVoxelModel) {
  builder();  // the context first: GpuVolume needs it
  auto file = voxel::load_vox(testdata_dir() / "vox" / "chr_knight.vox");
  ASSERT_TRUE(file.ok()) << file.error().message;
  expect_material(file->material(0, "chr_knight.vox"), "chr_knight.vox", {-1, 3});
}

TEST(GpuOctreeBuilder, EditedBoxMatchesACpuRebuild) {
  builder();  // the context first: GpuVolume needs it
  auto m = make_sphere(48, 20.0f);
  auto gv = render::GpuVolume::from_material(m);
  const auto alpha = octree::AlphaLut::solid8();
  render::GpuOctree tree;
  auto first = builder().build(gv, alpha, {}, tree);
  ASSERT_TRUE(first.ok()) << first.error().message;
  const glm::vec3 centres[] = {{30.0f, 26.0f, 33.0f}, {10.0f, 24.0f, 24.0f}, {24.0f, 24.0f, 24.0f}};
  for (const glm::vec3 c : centres) {
    const voxel::DirtyBox box = voxel::carve_sphere(m.indices, c, 6.0f);
    ASSERT_FALSE(box.empty());
    gv.update_region(m.indices, box);
    auto info = builder().update(gv, box, tree);
    ASSERT_TRUE(info.ok()) << info.error().message;
    expect_same_tree(octree::build_octree(m.indices, alpha, {}), render::GpuOctreeBuilder::download(tree, info.value()),
                     "after a carve");
  }
  // A fill as well (the tree grows).
  const voxel::DirtyBox box = voxel::set_box<std::uint8_t>(m.indices, {{2, 3, 5}, {11, 9, 40}}, 3);
  gv.update_region(m.indices, box);
  auto info = builder().update(gv, box, tree);
  ASSERT_TRUE(info.ok()) << info.error().message;
  expect_same_tree(octree::build_octree(m.indices, alpha, {}), render::GpuOctreeBuilder::download(tree, info.value()),
                   "after a fill");
}

TEST(GpuOctreeBuilder, DrawsAsTheCpuTreeDoes) {
  builder();  // the context first: GpuVolume needs it
  // The ray caster reads the GPU-built buffers as they are.
  const auto m = make_sphere(32, 13.0f);
  const auto gv = render::GpuVolume::from_material(m);
  render::GpuOctree gpu_tree;
  ASSERT_TRUE(builder().build(gv, octree::AlphaLut::solid8(), {}, gpu_tree).ok());
  const render::GpuOctree cpu_tree(solid_octree(m));
  const glm::mat4 model = render::object_model(m.indices.dims(), glm::vec3(1));
  const auto camera = orbit_camera(m.indices.dims(), 40.0f, 30.0f);
  render::RenderSettings s;
  s.traversal = render::Traversal::Octree;
  const auto a = render_gpu(gv, &gpu_tree, {model}, camera, s);
  const auto b = render_gpu(gv, &cpu_tree, {model}, camera, s);
  EXPECT_EQ(render::compare_images(a.image, b.image).rmse, 0.0);
  EXPECT_GT(covered_pixels(a.image, s), 100u);
}

TEST(GpuOctreeBuilder, StudyRuleIsRefused) {
  builder();  // the context first: GpuVolume needs it
  const auto m = make_sphere(8, 3.0f);
  const auto gv = render::GpuVolume::from_material(m);
  render::GpuOctree tree;
  auto r = builder().build(gv, octree::AlphaLut::solid8(), {.rule = octree::SubdivisionRule::Study}, tree);
  EXPECT_FALSE(r.ok());
}

}  // namespace
}  // namespace rubble::test
