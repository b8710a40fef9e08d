// After an edit only the dirty box goes to the GPU, and the picture is the one a full upload
// gives.

#include <algorithm>
#include <array>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "render_support.hpp"
#include "rubble/octree/alpha_lut.hpp"
#include "rubble/octree/full_build.hpp"
#include "rubble/octree/pyramid_builder.hpp"
#include "rubble/render/level_grid.hpp"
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

// A GpuOctree moves with its GL objects (gl_handle.hpp): the moved-to tree draws what the
// original drew, the moved-from one holds none, and one assigned over takes them.
TEST(Upload, AMovedOctreeKeepsItsBuffersAndDrawsTheSame) {
  gl();
  const auto m = make_sphere(32, 13.0f);
  const auto vol = render::GpuVolume::from_material(m);
  const auto tree = solid_octree(m);
  render::GpuOctree original(tree);
  const std::uint32_t nodes = original.node_buffer(), texture = original.node_texture();
  ASSERT_NE(nodes, 0u);
  ASSERT_NE(texture, 0u);
  const glm::mat4 model = render::object_model(m.indices.dims(), glm::vec3(1));
  const auto camera = orbit_camera(m.indices.dims(), 40.0f, 30.0f);
  render::RenderSettings s;
  s.traversal = render::Traversal::Octree;
  const auto before = render_gpu(vol, &original, {model}, camera, s);

  render::GpuOctree moved(std::move(original));
  EXPECT_EQ(moved.node_buffer(), nodes);
  EXPECT_EQ(moved.node_texture(), texture);
  EXPECT_EQ(original.node_buffer(), 0u);  // NOLINT(bugprone-use-after-move): what a move leaves is the point
  EXPECT_EQ(original.node_texture(), 0u);
  EXPECT_EQ(moved.download_nodes(tree.nodes.size()), tree.nodes);
  EXPECT_EQ(render::compare_images(render_gpu(vol, &moved, {model}, camera, s).image, before.image).rmse, 0.0);

  render::GpuOctree other(solid_octree(make_sphere(16, 6.0f)));
  other = std::move(moved);
  EXPECT_EQ(other.node_buffer(), nodes);
  EXPECT_EQ(render::compare_images(render_gpu(vol, &other, {model}, camera, s).image, before.image).rmse, 0.0);
}

// In-place octree edits send only the ranges they wrote; read back, the GPU buffers hold
// exactly what a whole upload of the edited tree gives, over a series of edits (group moves,
// freed slots reused), and the octree caster draws the same picture from both.
TEST(Upload, EditRangesReproduceAWholeUpload) {
  gl();
  auto m = make_sphere(48, 19.0f);
  const octree::AlphaLut lut = octree::AlphaLut::solid8();
  octree::OctreeBuilder builder(m.indices.dims(), {});
  const octree::VolumeAlphaReader<std::uint8_t> reader(m.indices, lut);
  builder.compute_all(reader);
  octree::Octree tree = builder.emit(reader);
  render::GpuOctree gpu_tree(tree);
  const glm::vec3 centres[] = {{24, 8, 24}, {40, 24, 30}, {24, 8, 24}, {10, 30, 20}, {30, 40, 12}, {24, 24, 44}};
  for (int step = 0; step < 6; ++step) {
    SCOPED_TRACE(testing::Message() << "step " << step);
    const voxel::DirtyBox box = step == 2 ? voxel::set_sphere(m.indices, centres[step], 6.0f, std::uint8_t{1})
                                          : voxel::carve_sphere(m.indices, centres[step], 6.0f);
    builder.update(reader, box);
    const octree::OctreeEdit& edit = builder.edit(tree, reader, box);
    ASSERT_FALSE(edit.compacted);
    ASSERT_TRUE(gpu_tree.fits(tree));
    const std::uint64_t before = gpu_tree.uploaded_bytes();
    const std::uint64_t grid_before = gpu_tree.grid_uploaded_bytes();
    const std::uint64_t brick_grid_before = gpu_tree.brick_grid_uploaded_bytes();
    gpu_tree.update_ranges(tree, edit.node_ranges, edit.brick_ranges);
    const std::uint64_t sent = gpu_tree.uploaded_bytes() - before;
    // The edit's ranges, and the boxes of the level grid's and the brick mask grid's cells that
    // changed with the edit.
    const std::uint64_t grid_sent = gpu_tree.grid_uploaded_bytes() - grid_before;
    const std::uint64_t brick_grid_sent = gpu_tree.brick_grid_uploaded_bytes() - brick_grid_before;
    EXPECT_EQ(sent, edit.upload_bytes() + grid_sent + brick_grid_sent);
    EXPECT_GT(brick_grid_sent, 0u);
    EXPECT_LE(brick_grid_sent, gpu_tree.download_brick_grid().size() * sizeof(glm::uvec4) / 8);
    EXPECT_GT(grid_sent, 0u);
    EXPECT_LE(grid_sent, gpu_tree.download_grid().size() * sizeof(glm::uvec2) / 8);
    EXPECT_LT(edit.upload_bytes(), (tree.nodes.size() * sizeof(octree::Node) + tree.bricks.size() * 8) / 2);
    const render::GpuOctree whole(tree);
    EXPECT_TRUE(gpu_tree.download_nodes(tree.nodes.size()) == whole.download_nodes(tree.nodes.size()));
    EXPECT_TRUE(gpu_tree.download_bricks(tree.bricks.size()) == whole.download_bricks(tree.bricks.size()));
    EXPECT_TRUE(gpu_tree.download_nodes(tree.nodes.size()) == tree.nodes);
    // The box follows the edits, step 2's sphere reaching outside the ball included.
    EXPECT_EQ(gpu_tree.occupied_min(), whole.occupied_min());
    EXPECT_EQ(gpu_tree.occupied_max(), whole.occupied_max());
    for (std::size_t i = 0; i < whole.diagonal_slabs().size(); ++i)
      EXPECT_EQ(gpu_tree.diagonal_slabs()[i], whole.diagonal_slabs()[i]) << "diagonal " << i;
    EXPECT_EQ(gpu_tree.diagonal_slabs_pay(), whole.diagonal_slabs_pay());
    // And so does the level grid.
    EXPECT_EQ(gpu_tree.grid_level(), whole.grid_level());
    EXPECT_TRUE(gpu_tree.download_grid() == render::level_grid(tree, gpu_tree.grid_level()));
    EXPECT_TRUE(gpu_tree.download_brick_grid() == render::brick_mask_grid(tree));
    // The edited tree's masks are the voxels', as a fresh build's are.
    EXPECT_TRUE(render::brick_mask_grid(tree) == render::brick_mask_grid(octree::build_octree(m.indices, lut, {})));
  }
  EXPECT_FALSE(tree.breadth_first);
  const auto vol = render::GpuVolume::from_material(m);
  const render::GpuOctree whole(tree);
  const glm::mat4 model = render::object_model(m.indices.dims(), glm::vec3(1));
  const auto camera = orbit_camera(m.indices.dims(), 40.0f, 30.0f);
  render::RenderSettings s;
  s.traversal = render::Traversal::Octree;
  const auto ranged = render_gpu(vol, &gpu_tree, {model}, camera, s);
  const auto reference = render_gpu(vol, &whole, {model}, camera, s);
  EXPECT_EQ(render::compare_images(ranged.image, reference.image).rmse, 0.0);
  // Drawn to its voxels the edited tree is read through its brick mask grid; the descent through
  // the edited nodes and bricks draws it from surface boxes. Both against the study's marcher.
  render::RenderSettings brute = s;
  brute.traversal = render::Traversal::BruteForce;
  const auto marched = render_gpu(vol, nullptr, {model}, camera, brute);
  EXPECT_EQ(render::compare_images(ranged.image, marched.image).rmse, 0.0);
  s.surface_boxes = true;
  const auto descended = render_gpu(vol, &gpu_tree, {model}, camera, s);
  EXPECT_LE(render::compare_images(descended.image, marched.image).rmse, 0.5);
}

// A tree with nothing drawn, or only on the GPU: the slabs of the volume's whole box, which cut
// nothing off it and do not pay.
void expect_volume_slabs(const render::GpuOctree& t, const std::string& what) {
  EXPECT_FALSE(t.diagonal_slabs_pay()) << what;
  for (std::size_t i = 0; i < t.diagonal_slabs().size(); ++i) {
    glm::ivec2 expected(0);
    for (int a = 0; a < 3; ++a) {
      const int reach = render::GpuOctree::kDiagonals[i][a] * t.dims()[a];
      expected += glm::ivec2(std::min(0, reach), std::max(0, reach));
    }
    EXPECT_EQ(t.diagonal_slabs()[i], expected) << what << ", diagonal " << i;
  }
}

// The box the octree casters rasterise (GpuOctree::occupied_min/max) and the diagonal slabs
// they clip rays to are those of the drawn cells: for a complete tree the 2-voxel cells that
// hold a voxel, for a tree published down to level k its cells of that level, clipped to the
// volume; the whole volume when nothing is drawn. Shapes off-centre in an odd-sized volume,
// lone voxels at its corners, a plate.
TEST(Upload, OccupiedBoxAndSlabsAreThoseOfTheDrawnCells) {
  gl();
  const glm::ivec3 dims(50, 37, 61);
  const glm::ivec3 far_corner = dims - 1;
  const std::vector<std::pair<const char*, std::function<bool(int, int, int)>>> shapes = {
      {"off-centre ball", [](int x, int y, int z) { return glm::length(glm::vec3(x - 31, y - 12, z - 40)) < 9.5f; }},
      {"far corner voxel", [&](int x, int y, int z) { return glm::ivec3(x, y, z) == far_corner; }},
      {"two corner voxels", [&](int x, int y, int z) { return glm::ivec3(x, y, z) == far_corner || x + y + z == 0; }},
      {"plate", [](int, int y, int z) { return y == 17 && z >= 3 && z < 58; }},
      {"full", [](int, int, int) { return true; }},
      {"empty", [](int, int, int) { return false; }}};
  for (const auto& shape : shapes) {
    const char* name = shape.first;
    const auto& inside = shape.second;  // not a structured binding: lambdas below capture it
    const voxel::MaterialVolume m = make_material(dims, inside);
    octree::Octree tree = solid_octree(m);
    ASSERT_TRUE(tree.complete);
    // The box of the cells of side 2^cell_log2 that hold a voxel, clipped to the volume, and
    // the range of n . x over their corners for each diagonal direction n.
    std::array<glm::ivec2, render::GpuOctree::kDiagonals.size()> slabs;
    auto expected = [&](int cell_log2) {
      glm::ivec3 lo = dims, hi(0);
      slabs.fill(glm::ivec2(1 << 30, -(1 << 30)));
      for (int z = 0; z < dims.z; ++z)
        for (int y = 0; y < dims.y; ++y)
          for (int x = 0; x < dims.x; ++x) {
            if (!inside(x, y, z)) continue;
            const glm::ivec3 c = (glm::ivec3(x, y, z) >> cell_log2) << cell_log2;
            const glm::ivec3 c_max = glm::min(c + (1 << cell_log2), dims);
            lo = glm::min(lo, c);
            hi = glm::max(hi, c_max);
            for (std::size_t i = 0; i < slabs.size(); ++i)
              for (int corner = 0; corner < 8; ++corner) {
                const glm::ivec3 p((corner & 1) ? c_max.x : c.x, (corner & 2) ? c_max.y : c.y,
                                   (corner & 4) ? c_max.z : c.z);
                const glm::ivec3 np = render::GpuOctree::kDiagonals[i] * p;
                const int d = np.x + np.y + np.z;
                slabs[i] = glm::ivec2(std::min(slabs[i].x, d), std::max(slabs[i].y, d));
              }
          }
      return std::make_pair(lo, hi);
    };
    auto expect_slabs = [&](const render::GpuOctree& t, const std::string& what) {
      for (std::size_t i = 0; i < slabs.size(); ++i)
        EXPECT_EQ(t.diagonal_slabs()[i], slabs[i]) << what << ", diagonal " << i;
    };
    const render::GpuOctree complete(tree);
    const auto [lo, hi] = expected(1);
    if (std::string(name) == "empty") {
      EXPECT_EQ(complete.occupied_min(), glm::ivec3(0)) << name;
      EXPECT_EQ(complete.occupied_max(), dims) << name;
      EXPECT_EQ(complete.occupied_level(), 0) << name;
      expect_volume_slabs(complete, name);
      continue;
    }
    EXPECT_EQ(complete.occupied_level(), tree.max_level - 1) << name;
    EXPECT_EQ(complete.occupied_min(), lo) << name;
    EXPECT_EQ(complete.occupied_max(), hi) << name;
    expect_slabs(complete, name);
    // The slabs pay for their test where they cut corners off: the ball's and the two
    // opposite voxels' box, not a cuboid's.
    const std::string n(name);
    EXPECT_EQ(complete.diagonal_slabs_pay(), n == "off-centre ball" || n == "two corner voxels") << name;
    // Published down to level k: cells of that level (the full tree's nodes stand for them).
    for (int k = 1; k < tree.max_level; ++k) {
      tree.complete = false;
      tree.ready_level = k;
      const render::GpuOctree partial(tree);
      const auto [plo, phi] = expected(tree.max_level - k);
      EXPECT_EQ(partial.occupied_level(), k) << name << " level " << k;
      EXPECT_EQ(partial.occupied_min(), plo) << name << " level " << k;
      EXPECT_EQ(partial.occupied_max(), phi) << name << " level " << k;
      expect_slabs(partial, n + " level " + std::to_string(k));
    }
    // A tree cut at depth d (no bricks below L-1): its leaves at level d are the cells.
    for (int d = 1; d < tree.max_level - 1; ++d) {
      const render::GpuOctree shallow(octree::build_octree(m.indices, octree::AlphaLut::solid8(), {.depth = d}));
      const auto [dlo, dhi] = expected(tree.max_level - d);
      EXPECT_EQ(shallow.occupied_level(), d) << name << " depth " << d;
      EXPECT_EQ(shallow.occupied_min(), dlo) << name << " depth " << d;
      EXPECT_EQ(shallow.occupied_max(), dhi) << name << " depth " << d;
      expect_slabs(shallow, n + " depth " + std::to_string(d));
    }
  }
  // A tree generated on the GPU has only its header on the CPU: the whole volume.
  render::GpuOctree generated;
  generated.reserve(16, 16);
  generated.set_gpu_header(dims, 6, 6, true, false);
  EXPECT_EQ(generated.occupied_min(), glm::ivec3(0));
  EXPECT_EQ(generated.occupied_max(), dims);
  EXPECT_EQ(generated.occupied_level(), 0);
  expect_volume_slabs(generated, "generated on the GPU");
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
