// The level grid (rubble/render/level_grid.hpp) against the CPU lookup: each cell holds the
// node of its level there, or the empty or whole cell above it, for complete, progressive and
// shallow trees; the brick mask grid holds the voxels of each 4^3 cell; and the grids on the GPU
// are the ones taken from the tree, after edits as well.

#include <algorithm>
#include <bit>
#include <cstring>
#include <functional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "render_support.hpp"
#include "rubble/octree/alpha_lut.hpp"
#include "rubble/octree/full_build.hpp"
#include "rubble/octree/pyramid_builder.hpp"
#include "rubble/render/level_grid.hpp"
#include "rubble/render/gpu_volume.hpp"
#include "rubble/render/octree_lookup.hpp"
#include "rubble/render/ray_caster.hpp"
#include "rubble/render/render_target.hpp"

namespace rubble::test {
namespace {

// The node of `level` whose cell holds `voxel`, by a descent from the root; nullptr where a
// missing child or a leaf above that level holds it.
const octree::Node* node_at(const octree::Octree& tree, glm::ivec3 voxel, int level) {
  const octree::Node* n = &tree.nodes[0];
  for (int l = 0; l < level; ++l) {
    const int cs = tree.max_level - l - 1;
    const int bit = ((voxel.x >> cs) & 1) | ((voxel.y >> cs) & 1) << 1 | ((voxel.z >> cs) & 1) << 2;
    if ((n->child_mask >> bit & 1) == 0 || (n->leaf_mask >> bit & 1) != 0) return nullptr;
    n = &tree.nodes[n->first_child + static_cast<std::uint32_t>(std::popcount(n->child_mask & ((1u << bit) - 1u)))];
  }
  return n;
}

// Every cell of `tree`'s grid at every level it may have, against lookup_octree_cell for the
// voxels of the cell that are in the volume (a cell with none must be empty).
void expect_grid_matches_lookup(const octree::Octree& tree, const std::string& what) {
  const int deepest = render::level_grid_level(tree, 16);
  ASSERT_GE(deepest, 1) << what;
  const int L = tree.max_level;
  // Published down to a level (a progressive build), the lookup stops there, as the caster does.
  const int draw_level = tree.complete ? 1 << 20 : tree.ready_level;
  for (int g = 1; g <= deepest; ++g) {
    SCOPED_TRACE(what + ", grid level " + std::to_string(g));
    const std::vector<glm::uvec2> cells = render::level_grid(tree, g);
    const int side = 1 << g, cell_log2 = L - g;
    ASSERT_EQ(cells.size(), std::size_t(side) * side * side);
    int nodes = 0, empty = 0, whole = 0, failures = 0;
    for (int cz = 0; cz < side; ++cz)
      for (int cy = 0; cy < side; ++cy)
        for (int cx = 0; cx < side; ++cx) {
          const glm::uvec2 cell = cells[(std::size_t(cz) * side + cy) * side + cx];
          const glm::ivec3 min = glm::ivec3(cx, cy, cz) << cell_log2;
          const bool is_node = (cell.y & 0xffu) != 0u;
          const int level = int(cell.x & 0xffu);
          const auto kind = static_cast<render::LevelGridCell>(cell.x >> 8);
          if (is_node) {
            ++nodes;
            const octree::Node* n = node_at(tree, min, g);
            ASSERT_NE(n, nullptr) << "cell " << cx << "," << cy << "," << cz;
            glm::uvec2 words;
            std::memcpy(&words, n, sizeof(words));
            EXPECT_EQ(cell, words) << "cell " << cx << "," << cy << "," << cz;
          } else {
            ASSERT_TRUE(kind == render::LevelGridCell::Empty || kind == render::LevelGridCell::Whole);
            ASSERT_TRUE(level >= 1 && level <= g) << "level " << level;
            ++(kind == render::LevelGridCell::Empty ? empty : whole);
          }
          for (int z = min.z; z < std::min(min.z + (1 << cell_log2), tree.dims.z); ++z)
            for (int y = min.y; y < std::min(min.y + (1 << cell_log2), tree.dims.y); ++y)
              for (int x = min.x; x < std::min(min.x + (1 << cell_log2), tree.dims.x); ++x) {
                const render::OctreeCell c = render::lookup_octree_cell(tree, {x, y, z}, draw_level);
                const bool ok = is_node ? c.size_log2 < cell_log2
                                        : c.filled == (kind == render::LevelGridCell::Whole) && c.size_log2 == L - level;
                if (!ok && ++failures <= 5)
                  ADD_FAILURE() << "voxel " << x << "," << y << "," << z << ": lookup filled " << c.filled << " size 2^"
                                << c.size_log2 << ", grid " << (is_node ? "node" : "cell of level " + std::to_string(level));
              }
        }
    EXPECT_EQ(failures, 0);
    EXPECT_EQ(nodes + empty + whole, side * side * side);
  }
}

TEST(LevelGrid, CellsAreWhatTheLookupFindsThere) {
  const glm::ivec3 dims(50, 37, 61);
  const std::vector<std::pair<const char*, std::function<bool(int, int, int)>>> shapes = {
      {"off-centre ball", [](int x, int y, int z) { return glm::length(glm::vec3(x - 31, y - 12, z - 40)) < 9.5f; }},
      // Whole cells above the grid's level, and empty ones beside them.
      {"solid block", [](int x, int y, int z) { return x < 32 && y < 32 && z >= 32 && z < 64; }},
      {"ball with a block", [](int x, int y, int z) {
         return glm::length(glm::vec3(x - 12, y - 12, z - 12)) < 10.5f || (x >= 32 && y >= 16 && y < 32 && z >= 32);
       }},
      {"plate", [](int, int y, int z) { return y == 17 && z >= 3 && z < 58; }},
      {"far corner voxel", [&](int x, int y, int z) { return glm::ivec3(x, y, z) == dims - 1; }},
      {"full", [](int, int, int) { return true; }}};
  for (const auto& [name, inside] : shapes) {
    const voxel::MaterialVolume m = make_material(dims, inside);
    octree::Octree tree = solid_octree(m);
    ASSERT_TRUE(tree.complete);
    expect_grid_matches_lookup(tree, name);
    // The deepest grid is at the brick level L-2, or for a progressive build one above its
    // ready level (whose nodes have no child masks yet).
    EXPECT_EQ(render::level_grid_level(tree, 16), tree.max_level - 2) << name;
    EXPECT_EQ(render::level_grid_level(tree, 3), 3) << name;
    for (int k = 2; k < tree.max_level; ++k) {
      tree.complete = false;
      tree.ready_level = k;
      EXPECT_EQ(render::level_grid_level(tree, 16), std::min(k - 1, tree.max_level - 2)) << name << " level " << k;
      expect_grid_matches_lookup(tree, std::string(name) + " published to level " + std::to_string(k));
    }
    // A tree cut at depth d: its leaves at level d.
    for (int d = 2; d < tree.max_level - 1; ++d) {
      const octree::Octree shallow = octree::build_octree(m.indices, octree::AlphaLut::solid8(), {.depth = d});
      EXPECT_EQ(render::level_grid_level(shallow, 16), d - 1) << name << " depth " << d;
      expect_grid_matches_lookup(shallow, std::string(name) + " depth " + std::to_string(d));
    }
  }
  // A root that is one leaf (or nothing) has no grid: the lookup answers from the header.
  const octree::Octree empty = solid_octree(make_material(dims, [](int, int, int) { return false; }));
  EXPECT_EQ(render::level_grid_level(empty, 16), 0);
}

// Each 4^3 cell of the brick mask grid holds the voxels there as a 64-bit mask, or the empty or
// whole cell above that the lookup finds, for the shapes above; trees that do not reach their
// voxels (published to a level, cut shallower) have none.
TEST(LevelGrid, BrickMaskGridIsTheVoxels) {
  const glm::ivec3 dims(50, 37, 61);
  const std::vector<std::pair<const char*, std::function<bool(int, int, int)>>> shapes = {
      {"off-centre ball", [](int x, int y, int z) { return glm::length(glm::vec3(x - 31, y - 12, z - 40)) < 9.5f; }},
      {"solid block", [](int x, int y, int z) { return x < 32 && y < 32 && z >= 32 && z < 64; }},
      {"checkerboard corner", [](int x, int y, int z) { return x < 20 && y < 20 && z < 20 && (x + y + z) % 2 == 0; }},
      {"plate", [](int, int y, int z) { return y == 17 && z >= 3 && z < 58; }},
      {"far corner voxel", [&](int x, int y, int z) { return glm::ivec3(x, y, z) == dims - 1; }},
      {"full", [](int, int, int) { return true; }}};
  for (const auto& [name, inside] : shapes) {
    SCOPED_TRACE(name);
    octree::Octree tree = solid_octree(make_material(dims, inside));
    ASSERT_TRUE(render::has_brick_mask_grid(tree));
    const int L = tree.max_level, side = 1 << (L - 2);
    const std::vector<glm::uvec4> cells = render::brick_mask_grid(tree);
    ASSERT_EQ(cells.size(), std::size_t(side) * side * side);
    int masks = 0, above = 0, failures = 0;
    for (int cz = 0; cz < side; ++cz)
      for (int cy = 0; cy < side; ++cy)
        for (int cx = 0; cx < side; ++cx) {
          const glm::uvec4 c = cells[(std::size_t(cz) * side + cy) * side + cx];
          const bool is_mask = c.z == 0u;
          const int level = int(c.z & 0xffu);
          const bool whole = (c.z >> 8) == static_cast<std::uint32_t>(render::LevelGridCell::Whole);
          if (is_mask) {
            ++masks;
            EXPECT_NE(glm::uvec2(c.x, c.y), glm::uvec2(0u)) << "a node of level L-2 holds a voxel";
          } else {
            ++above;
            ASSERT_TRUE(level >= 1 && level <= L - 2) << "level " << level;
            ASSERT_EQ(glm::uvec2(c.x, c.y), glm::uvec2(0u));
          }
          const std::uint64_t mask = std::uint64_t{c.x} | std::uint64_t{c.y} << 32;
          for (int z = 0; z < 4; ++z)
            for (int y = 0; y < 4; ++y)
              for (int x = 0; x < 4; ++x) {
                const glm::ivec3 v = glm::ivec3(cx, cy, cz) * 4 + glm::ivec3(x, y, z);
                const bool set = glm::all(glm::lessThan(v, dims)) && inside(v.x, v.y, v.z);
                bool ok = true;
                if (is_mask) {
                  ok = ((mask >> (x | y << 2 | z << 4)) & 1u) == (set ? 1u : 0u);
                } else if (glm::all(glm::lessThan(v, dims))) {
                  const render::OctreeCell lc = render::lookup_octree_cell(tree, v, 1 << 20);
                  ok = set == whole && lc.filled == whole && lc.size_log2 == L - level;
                }
                if (!ok && ++failures <= 5)
                  ADD_FAILURE() << "voxel " << v.x << "," << v.y << "," << v.z << " set " << set << ", cell "
                                << (is_mask ? "mask" : "of level " + std::to_string(level));
              }
        }
    EXPECT_EQ(failures, 0);
    EXPECT_GT(masks, 0) << "every shape has a 4^3 cell that is neither empty nor whole";
    EXPECT_GT(above, 0) << "every shape has empty cells (the cube is larger than the volume)";
  }
  octree::Octree ball = solid_octree(make_material(dims, [](int x, int y, int z) {
    return glm::length(glm::vec3(x - 25, y - 18, z - 30)) < 16.5f;
  }));
  ball.complete = false;
  ball.ready_level = ball.max_level - 1;
  EXPECT_FALSE(render::has_brick_mask_grid(ball)) << "published above its voxels";
  const octree::Octree shallow = octree::build_octree(
      make_material(dims, [](int x, int, int) { return x < 20; }).indices, octree::AlphaLut::solid8(), {.depth = 3});
  EXPECT_FALSE(render::has_brick_mask_grid(shallow)) << "cut at depth 3";
  const octree::Octree tiny = solid_octree(make_material(glm::ivec3(3, 4, 2), [](int x, int, int) { return x != 1; }));
  EXPECT_FALSE(render::has_brick_mask_grid(tiny)) << "one 4^3 cell";
}

// The casters take the brick mask grid where it holds what they draw: a tree drawn to its
// voxels gets the BRICK_GRID variant, one drawn at a coarser level the descent; a tree over
// 256^3 has no grid on the GPU, and an unchanged grid is not sent again.
TEST(LevelGrid, BrickGridVariantIsDrawnWhereItHolds) {
  gl();
  const voxel::MaterialVolume m = make_material(glm::ivec3(40, 30, 20), [](int x, int y, int z) {
    return glm::length(glm::vec3(x - 20, y - 15, z - 10)) < 9.5f;
  });
  const octree::Octree tree = solid_octree(m);
  render::GpuOctree gpu_tree(tree);
  ASSERT_TRUE(gpu_tree.has_brick_grid());
  const std::uint64_t sent = gpu_tree.brick_grid_uploaded_bytes();
  EXPECT_EQ(sent, gpu_tree.download_brick_grid().size() * sizeof(glm::uvec4));
  gpu_tree.upload(tree);
  EXPECT_EQ(gpu_tree.brick_grid_uploaded_bytes(), sent) << "an unchanged brick grid is not sent again";
  const auto vol = render::GpuVolume::from_material(m);
  const glm::mat4 model = render::object_model(m.indices.dims(), glm::vec3(1));
  const auto camera = orbit_camera(m.indices.dims(), 30.0f, 20.0f);
  const render::RenderObject object{&vol, &gpu_tree, model};
  auto variants = [&](int draw_level) {
    auto created = render::RayCaster::create();
    EXPECT_TRUE(created.ok());
    render::RayCaster& caster = created.value();
    render::RenderTarget target(64, 48);
    render::RenderSettings s;
    s.traversal = render::Traversal::Octree;
    s.draw_level = draw_level;
    EXPECT_TRUE(caster.render(target, camera, std::span(&object, 1), s).ok());
    return caster.program_names();
  };
  // A ball: the variant that clips to the diagonal slabs too (the plain one is built with every
  // frame, for objects that need neither).
  const std::vector<std::string> full = variants(1 << 20);
  EXPECT_EQ(full, (std::vector<std::string>{"solid/octree", "solid/octree+slabs+brickgrid"}));
  const std::vector<std::string> coarse = variants(tree.depth - 1);
  EXPECT_EQ(coarse, (std::vector<std::string>{"solid/octree", "solid/octree+slabs"}));
  // 260 voxels long: a 512^3 cube, whose 128^3 cells of 16 bytes the grid does not keep.
  const octree::Octree long_tree = solid_octree(make_material(glm::ivec3(260, 4, 4), [](int x, int, int) {
    return x % 3 != 0;
  }));
  ASSERT_TRUE(render::has_brick_mask_grid(long_tree));
  ASSERT_GT(long_tree.max_level - 2, render::GpuOctree::kBrickGridMaxLevel);
  EXPECT_FALSE(render::GpuOctree(long_tree).has_brick_grid());
}

// The grid on the GPU is the tree's: after an upload, as a progressive build publishes level
// after level (the grid's level, and with it the texture's size, changes), when an unchanged
// tree is sent again (no grid bytes), and in a GpuOctree that was moved from and is uploaded
// again. Upload.EditRangesReproduceAWholeUpload checks it after in-place edits. A tree
// generated on the GPU has none.
TEST(LevelGrid, GpuGridIsTheTrees) {
  gl();
  const glm::ivec3 dims(50, 37, 61);
  const voxel::MaterialVolume m =
      make_material(dims, [](int x, int y, int z) { return glm::length(glm::vec3(x - 25, y - 18, z - 30)) < 16.5f; });
  octree::Octree tree = solid_octree(m);
  const octree::Octree complete = tree;
  render::GpuOctree gpu_tree(tree);
  ASSERT_EQ(gpu_tree.grid_level(), std::min(render::GpuOctree::kLevelGridCap, tree.max_level - 2));
  EXPECT_TRUE(gpu_tree.download_grid() == render::level_grid(tree, gpu_tree.grid_level()));
  ASSERT_TRUE(gpu_tree.has_brick_grid());
  EXPECT_TRUE(gpu_tree.download_brick_grid() == render::brick_mask_grid(tree));
  const std::uint64_t full_bytes = gpu_tree.grid_uploaded_bytes();
  EXPECT_EQ(full_bytes, gpu_tree.download_grid().size() * sizeof(glm::uvec2));
  gpu_tree.upload(tree);
  EXPECT_EQ(gpu_tree.grid_uploaded_bytes(), full_bytes) << "an unchanged grid is not sent again";
  for (int k = 1; k <= tree.max_level; ++k) {
    tree.complete = k == tree.max_level;
    tree.ready_level = tree.complete ? complete.ready_level : k;
    gpu_tree.update_range(tree, 0, 0);
    const int expected_level = render::level_grid_level(tree, render::GpuOctree::kLevelGridCap);
    EXPECT_EQ(gpu_tree.grid_level(), expected_level) << "published to level " << k;
    if (expected_level > 0) {
      EXPECT_TRUE(gpu_tree.download_grid() == render::level_grid(tree, expected_level)) << "published to level " << k;
    }
    EXPECT_EQ(gpu_tree.has_brick_grid(), tree.complete) << "published to level " << k;
  }
  EXPECT_TRUE(gpu_tree.download_brick_grid() == render::brick_mask_grid(tree));
  render::GpuOctree moved_to(std::move(gpu_tree));
  EXPECT_TRUE(moved_to.download_grid() == render::level_grid(tree, moved_to.grid_level()));
  EXPECT_TRUE(moved_to.download_brick_grid() == render::brick_mask_grid(tree));
  gpu_tree.upload(tree);  // NOLINT(bugprone-use-after-move): a moved-from GpuOctree may be uploaded again
  EXPECT_TRUE(gpu_tree.download_grid() == render::level_grid(tree, gpu_tree.grid_level()));
  EXPECT_TRUE(gpu_tree.download_brick_grid() == render::brick_mask_grid(tree));
  render::GpuOctree generated;
  generated.reserve(16, 16);
  generated.set_gpu_header(dims, 6, 6, true, false);
  EXPECT_EQ(generated.grid_level(), 0);
  EXPECT_TRUE(generated.download_grid().empty());
  EXPECT_FALSE(generated.has_brick_grid());
}

// A real progressive build, published level by level as the game publishes it (its nodes of
// the ready level have no child masks yet, so its grid is at most one level above): each
// snapshot's grid matches the lookup, and on the GPU it draws what the complete tree draws
// at that level, where the complete tree's grid is not used (the draw level is not deeper than
// its level).
TEST(LevelGrid, ProgressiveBuildDrawsAsTheCompleteTreeAtItsLevel) {
  gl();
  const voxel::MaterialVolume m = make_material(glm::ivec3(50, 37, 61), [](int x, int y, int z) {
    return glm::length(glm::vec3(x - 28, y - 17, z - 33)) < 15.5f || (x < 12 && y < 9 && z > 40);
  });
  const octree::AlphaLut lut = octree::AlphaLut::solid8();
  octree::OctreeBuilder builder(m.indices.dims(), {});
  const octree::VolumeAlphaReader<std::uint8_t> reader(m.indices, lut);
  builder.compute_all(reader);
  const octree::Octree complete = builder.emit(reader);
  const render::GpuOctree complete_gpu(complete);
  const auto vol = render::GpuVolume::from_material(m);
  const glm::mat4 model = render::object_model(m.indices.dims(), glm::vec3(1), {20.0f, 30.0f, 0.0f});
  const auto camera = orbit_camera(m.indices.dims(), 35.0f, 20.0f);
  render::RenderSettings s;
  s.traversal = render::Traversal::Octree;
  octree::OctreeEmission emission;
  builder.begin_emit(emission, 0);
  render::GpuOctree published(emission.octree);
  int grids = 0;
  while (builder.emit_next_level(emission, reader)) {
    const octree::Octree& tree = emission.octree;
    const int k = tree.ready_level;
    SCOPED_TRACE("published to level " + std::to_string(k));
    published.upload(tree);
    ASSERT_EQ(published.grid_level(), render::level_grid_level(tree, render::GpuOctree::kLevelGridCap));
    if (published.grid_level() == 0) continue;
    ++grids;
    EXPECT_LE(published.grid_level(), k - 1);
    expect_grid_matches_lookup(tree, "published to level " + std::to_string(k));
    EXPECT_TRUE(published.download_grid() == render::level_grid(tree, published.grid_level()));
    s.draw_level = k;
    const auto drawn = render_gpu(vol, &published, {model}, camera, s);
    const auto reference = render_gpu(vol, &complete_gpu, {model}, camera, s);
    EXPECT_EQ(render::compare_images(drawn.image, reference.image).rmse, 0.0);
  }
  EXPECT_GE(grids, 2);
}

}  // namespace
}  // namespace rubble::test
