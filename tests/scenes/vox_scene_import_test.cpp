// A MagicaVoxel file played as a scene (issue 30): a PACK animation is one object (frame 0),
// not its frames stacked; empty models set no bounds; a public scene's instances keep the
// places MagicaVoxel gives them relative to each other once turned into Rubble's axes.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "scenes/scene_file.hpp"
#include "test_support.hpp"
#include "vox_builder.hpp"
#include "rubble/core/file.hpp"
#include "rubble/voxel/vox_io.hpp"

namespace rubble::scenes {
namespace {

TEST(VoxSceneImport, APackAnimationPlaysAsOneObjectFromFrameZero) {
  const auto path = test::testdata_dir() / "vox" / "deer.vox";
  auto scene = make_scene(path.string(), test::testdata_dir());
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  ASSERT_EQ(scene.value().objects.size(), 1u);
  auto file = voxel::load_vox(path);
  ASSERT_TRUE(file.ok());
  EXPECT_EQ(scene.value().objects[0].volume.indices.data().size(), file.value().models[0].indices.data().size());
  EXPECT_TRUE(std::equal(scene.value().objects[0].volume.indices.data().begin(),
                         scene.value().objects[0].volume.indices.data().end(),
                         file.value().models[0].indices.data().begin()))
      << "frame 0, unturned";
}

TEST(VoxSceneImport, AnEmptyModelSetsNoBoundsOrCentring) {
  using test::VoxBuilder;
  auto trn = [](int id, int child, const std::string& t) {
    std::vector<std::uint8_t> c = VoxBuilder::ints({id, 0, child, -1, 0, 1, 1});
    VoxBuilder::append_string(c, "_t");
    VoxBuilder::append_string(c, t);
    return c;
  };
  // A 1x1x1 model at the origin, and an empty 64^3 model far away.
  const auto bytes = VoxBuilder()
                         .size(1, 1, 1).xyzi({{0, 0, 0, 1}})
                         .size(64, 64, 64).xyzi({})
                         .chunk("nTRN", trn(0, 1, "0 0 0"))
                         .chunk("nGRP", VoxBuilder::ints({1, 0, 2, 2, 4}))
                         .chunk("nTRN", trn(2, 3, "0 0 0"))
                         .chunk("nSHP", VoxBuilder::ints({3, 0, 1, 0, 0}))
                         .chunk("nTRN", trn(4, 5, "500 500 500"))
                         .chunk("nSHP", VoxBuilder::ints({5, 0, 1, 1, 0}))
                         .build(200);
  const auto dir = test::scratch_dir("vox-empty");
  ASSERT_TRUE(write_file_bytes(dir / "e.vox", bytes).ok());
  auto scene = make_scene((dir / "e.vox").string(), test::testdata_dir());
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  ASSERT_EQ(scene.value().objects.size(), 1u);
  const SceneObject& o = scene.value().objects[0];
  // Centred in x and z, on the ground: the one voxel's box is centred on the origin.
  EXPECT_NEAR(o.position.x + 0.5 * o.voxel_size, 0.0, 1e-9);
  EXPECT_NEAR(o.position.z + 0.5 * o.voxel_size, 0.0, 1e-9);
  EXPECT_NEAR(o.position.y, 0.0, 1e-9);
  // A graph that shows only the empty model shows nothing, and says so.
  const auto nothing = VoxBuilder()
                           .size(1, 1, 1).xyzi({{0, 0, 0, 1}})
                           .size(64, 64, 64).xyzi({})
                           .chunk("nTRN", trn(0, 1, "0 0 0"))
                           .chunk("nGRP", VoxBuilder::ints({1, 0, 1, 4}))
                           .chunk("nTRN", trn(4, 5, "500 500 500"))
                           .chunk("nSHP", VoxBuilder::ints({5, 0, 1, 1, 0}))
                           .build(200);
  ASSERT_TRUE(write_file_bytes(dir / "n.vox", nothing).ok());
  auto none = make_scene((dir / "n.vox").string(), test::testdata_dir());
  ASSERT_FALSE(none.ok());
  EXPECT_NE(none.error().message.find("shows no model (every instance hidden or of an empty model)"), std::string::npos)
      << none.error().message;
  std::filesystem::remove_all(dir);
}

TEST(VoxSceneImport, APublicSceneKeepsMagicaVoxelsPlacesInOurAxes) {
  const auto path = std::filesystem::path(RUBBLE_SOURCE_DIR) / "tests" / "data" / "vox" / "8ontop.vox";
  auto file = voxel::load_vox(path);
  ASSERT_TRUE(file.ok()) << file.error().message;
  auto scene = make_scene(path.string(), test::testdata_dir());
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  const auto shown = file.value().placed_models();
  ASSERT_EQ(scene.value().objects.size(), shown.size());
  // Each object's voxels, at its position, turned back into MagicaVoxel's cells (ours (x, y, z)
  // is .vox (x, -1 - z, y)), span the instance's cells_min..cells_max, all shifted alike (the
  // scene is centred once, as a whole).
  const double size = scene.value().objects[0].voxel_size;
  glm::ivec3 shift0(0);
  for (std::size_t i = 0; i < shown.size(); ++i) {
    SCOPED_TRACE(i);
    const SceneObject& o = scene.value().objects[i];
    // Relative to the first object: centring may put the whole scene half a voxel off the grid.
    const glm::dvec3 at = (o.position - scene.value().objects[0].position) / size;
    const glm::ivec3 corner(static_cast<int>(std::lround(at.x)), static_cast<int>(std::lround(at.y)),
                            static_cast<int>(std::lround(at.z)));
    ASSERT_LT(glm::length(at - glm::dvec3(corner)), 1e-6) << "on one voxel grid";
    glm::ivec3 lo(std::numeric_limits<int>::max()), hi(std::numeric_limits<int>::min());
    const glm::ivec3 d = o.volume.indices.dims();
    for (int z = 0; z < d.z; ++z)
      for (int y = 0; y < d.y; ++y)
        for (int x = 0; x < d.x; ++x)
          if (o.volume.indices.get(x, y, z) != 0) {
            const glm::ivec3 w = corner + glm::ivec3(x, y, z);
            const glm::ivec3 mv(w.x, -1 - w.z, w.y);
            lo = glm::min(lo, mv);
            hi = glm::max(hi, mv);
          }
    glm::ivec3 cells_min, cells_max;
    file.value().placed_cells(shown[i], cells_min, cells_max);
    if (i == 0) shift0 = lo - cells_min;
    EXPECT_EQ(lo - cells_min, shift0);
    EXPECT_EQ(hi - cells_max, shift0);
  }
}

}  // namespace
}  // namespace rubble::scenes
