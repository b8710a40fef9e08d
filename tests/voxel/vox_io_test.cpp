#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "rubble/voxel/volume_stats.hpp"
#include "rubble/voxel/vox_io.hpp"
#include "test_support.hpp"
#include "vox_builder.hpp"

namespace rubble::voxel {
namespace {

using test::VoxBuilder;

std::string parse_error(const std::vector<std::uint8_t>& bytes) {
  auto r = parse_vox(bytes, "bad.vox");
  return r ? std::string("(parsed fine)") : r.error().message;
}

TEST(VoxTestData, EveryFileAgreesWithTheManifest) {
  const auto dir = test::testdata_dir() / "vox";
  std::ifstream in(dir / "MANIFEST.json");
  ASSERT_TRUE(in) << "missing shared test data: " << dir;
  const auto manifest = nlohmann::json::parse(in);
  int checked = 0;
  for (const auto& [name, expect] : manifest.items()) {
    SCOPED_TRACE(name);
    auto file = load_vox(dir / name);
    ASSERT_TRUE(file) << file.error().message;
    EXPECT_EQ(file->version, expect["version"].get<int>());
    EXPECT_EQ(file->has_palette, expect["has_palette"].get<bool>());
    const auto& models = expect["models"];
    ASSERT_EQ(file->models.size(), models.size());
    for (std::size_t i = 0; i < models.size(); ++i) {
      const VoxModel& m = file->models[i];
      const auto size = models[i]["size"];
      EXPECT_EQ(m.vox_size, glm::ivec3(size[0].get<int>(), size[1].get<int>(), size[2].get<int>()));
      // Our axes: y up, so dims are (sx, sz, sy).
      EXPECT_EQ(m.indices.dims(), glm::ivec3(m.vox_size.x, m.vox_size.z, m.vox_size.y));
      const VolumeStats s = compute_stats(m.indices);
      if (models[i].contains("voxels")) {
        EXPECT_EQ(m.voxel_count, models[i]["voxels"].get<std::uint64_t>());
        EXPECT_EQ(s.nonzero, m.voxel_count);  // no voxel written twice, none lost
      }
      if (models[i].contains("distinct_colour_indices")) {
        EXPECT_EQ(s.distinct_nonzero, models[i]["distinct_colour_indices"].get<std::uint32_t>());
      }
    }
    if (expect.contains("chunks")) {
      for (const auto& [id, count] : expect["chunks"].items())
        EXPECT_EQ(file->chunk_counts[id], count.get<int>()) << id;
    }
    ++checked;
  }
  EXPECT_GE(checked, 6);
}

TEST(VoxTestData, EveryVoxFileLoads) {
  int loaded = 0;
  for (const auto& entry : std::filesystem::directory_iterator(test::testdata_dir() / "vox")) {
    if (entry.path().extension() != ".vox") continue;
    auto file = load_vox(entry.path());
    ASSERT_TRUE(file) << file.error().message;
    for (std::size_t i = 0; i < file->models.size(); ++i)
      EXPECT_TRUE(file->material(i, entry.path().filename().string()).validate());
    ++loaded;
  }
  EXPECT_EQ(loaded, 8);
}

TEST(VoxTestData, DeerIsAFourFrameAnimation) {
  auto file = load_vox(test::testdata_dir() / "vox" / "deer.vox");
  ASSERT_TRUE(file) << file.error().message;
  EXPECT_EQ(file->pack_models, 4);
  EXPECT_EQ(file->models.size(), 4u);
  EXPECT_EQ(file->chunk_counts["PACK"], 1);
  EXPECT_GE(file->chunk_counts["MATT"], 1);  // skipped, but counted
}

TEST(VoxTestData, MengerUsesTheDefaultPalette) {
  auto file = load_vox(test::testdata_dir() / "vox" / "menger.vox");
  ASSERT_TRUE(file) << file.error().message;
  EXPECT_FALSE(file->has_palette);
  EXPECT_EQ(file->palette.colours, Palette::magicavoxel_default().colours);
}

TEST(Vox, AxesMapZUpToYUp) {
  // One voxel at .vox (1, 0, 2) in a 2x3x4 model: ours (x, z, sy - 1 - y) = (1, 2, 2).
  auto file = parse_vox(VoxBuilder().size(2, 3, 4).xyzi({{1, 0, 2, 9}}).build(), "axes.vox");
  ASSERT_TRUE(file) << file.error().message;
  const Volume8& v = file->models[0].indices;
  EXPECT_EQ(v.dims(), glm::ivec3(2, 4, 3));
  EXPECT_EQ(v.get(1, 2, 2), 9);
  EXPECT_EQ(compute_stats(v).nonzero, 1u);
}

TEST(Vox, PaletteEntryIMeansIndexIPlusOne) {
  auto file = parse_vox(VoxBuilder().size(1, 1, 1).xyzi({{0, 0, 0, 1}}).rgba(10).build(), "p.vox");
  ASSERT_TRUE(file);
  EXPECT_TRUE(file->has_palette);
  EXPECT_EQ(file->palette.colours[1], (Rgba8{10, 11, 12, 13}));
  EXPECT_EQ(file->palette.colours[0], (Rgba8{}));
}

TEST(Vox, SeveralModelsUnknownChunksAndVersion200Scene) {
  std::vector<std::uint8_t> trn = VoxBuilder::ints({0});  // node 0
  VoxBuilder::append_int(trn, 1);                         // dict: 1 pair
  VoxBuilder::append_string(trn, "_name");
  VoxBuilder::append_string(trn, "root");
  for (int v : {1, -1, 0, 1}) VoxBuilder::append_int(trn, v);  // child, reserved, layer, frames
  VoxBuilder::append_int(trn, 1);
  VoxBuilder::append_string(trn, "_t");
  VoxBuilder::append_string(trn, "4 -5 6");
  std::vector<std::uint8_t> grp = VoxBuilder::ints({1, 0, 1, 2});  // node 1, no attrs, child 2
  std::vector<std::uint8_t> shp = VoxBuilder::ints({2, 0, 1, 1, 0});  // node 2 -> model 1
  std::vector<std::uint8_t> layr = VoxBuilder::ints({0, 0, -1});
  auto bytes = VoxBuilder()
                   .size(2, 2, 2).xyzi({{0, 0, 0, 1}})
                   .chunk("MATL", VoxBuilder::ints({1, 0}))
                   .size(3, 3, 3).xyzi({{2, 2, 2, 7}, {1, 1, 1, 7}})
                   .chunk("nTRN", trn).chunk("nGRP", grp).chunk("nSHP", shp).chunk("LAYR", layr)
                   .chunk("ZZZZ", {1, 2, 3})
                   .build(200);
  auto file = parse_vox(bytes, "scene.vox");
  ASSERT_TRUE(file) << file.error().message;
  EXPECT_EQ(file->version, 200);
  ASSERT_EQ(file->models.size(), 2u);
  EXPECT_EQ(file->models[1].voxel_count, 2u);
  ASSERT_EQ(file->scene.size(), 3u);
  EXPECT_EQ(file->scene[0].name, "root");
  EXPECT_EQ(file->scene[0].translation, glm::ivec3(4, -5, 6));
  EXPECT_EQ(file->scene[1].children, std::vector<int>{2});
  EXPECT_EQ(file->scene[2].model_ids, std::vector<int>{1});
  EXPECT_EQ(file->layer_count, 1);
  EXPECT_EQ(file->chunk_counts["ZZZZ"], 1);
}

TEST(Vox, BadFilesGiveClearErrors) {
  const std::vector<std::uint8_t> good = VoxBuilder().size(2, 2, 2).xyzi({{0, 0, 0, 1}}).build();
  ASSERT_TRUE(parse_vox(good, "good.vox"));

  EXPECT_NE(parse_error({'P', 'N', 'G', ' ', 0, 0, 0, 0}).find("not a MagicaVoxel file"), std::string::npos);
  EXPECT_NE(parse_error({}).find("not a MagicaVoxel file"), std::string::npos);

  auto version = good;
  version[4] = 99;
  EXPECT_NE(parse_error(version).find("version 99"), std::string::npos);

  // Every truncation of a good file is an error naming the file, never a crash.
  for (std::size_t n = 0; n < good.size(); ++n) {
    std::vector<std::uint8_t> cut(good.begin(), good.begin() + static_cast<long>(n));
    const std::string e = parse_error(cut);
    EXPECT_NE(e.find("bad.vox"), std::string::npos) << "cut at " << n << ": " << e;
  }

  // A chunk whose length points past the end.
  auto longer = VoxBuilder().size(2, 2, 2).build();
  longer[8 + 12 + 4] = 0xff;  // SIZE's content length
  EXPECT_NE(parse_error(longer).find("chunk 'SIZE' at byte 20 says it holds"), std::string::npos)
      << parse_error(longer);

  EXPECT_NE(parse_error(VoxBuilder().size(2, 2, 2).xyzi({{2, 0, 0, 1}}).build()).find("outside the model size"),
            std::string::npos);
  EXPECT_NE(parse_error(VoxBuilder().size(2, 2, 2).xyzi({{0, 0, 0, 0}}).build()).find("palette index 0"),
            std::string::npos);
  EXPECT_NE(parse_error(VoxBuilder().size(0, 2, 2).xyzi({}).build()).find("each axis must be"),
            std::string::npos);
  EXPECT_NE(parse_error(VoxBuilder().size(5000, 5000, 5000).xyzi({}).build()).find("each axis must be"),
            std::string::npos);
  EXPECT_NE(parse_error(VoxBuilder().xyzi({{0, 0, 0, 1}}).build()).find("no SIZE before"), std::string::npos);
  EXPECT_NE(parse_error(VoxBuilder().size(2, 2, 2).build()).find("no XYZI after"), std::string::npos);
  EXPECT_NE(parse_error(VoxBuilder().build()).find("no model"), std::string::npos);
  EXPECT_NE(parse_error(VoxBuilder().pack(3).size(1, 1, 1).xyzi({}).build()).find("PACK declares 3"),
            std::string::npos);
  EXPECT_NE(parse_error(VoxBuilder().size(1, 1, 1).xyzi({}).chunk("RGBA", {1, 2, 3}).build()).find("1024 needed"),
            std::string::npos);
  // An XYZI that claims more voxels than it holds.
  EXPECT_NE(parse_error(VoxBuilder().size(2, 2, 2).chunk("XYZI", VoxBuilder::ints({1000000})).build())
                .find("declares 1000000 voxels"),
            std::string::npos);
  // A shape that points at a model that does not exist.
  EXPECT_NE(parse_error(VoxBuilder().size(1, 1, 1).xyzi({}).chunk("nSHP", VoxBuilder::ints({0, 0, 1, 5, 0})).build())
                .find("refers to model 5"),
            std::string::npos);
  // Many big models together exceed the import limit.
  VoxLimits small;
  small.max_total_voxels = 1000;
  auto many = VoxBuilder().size(10, 10, 10).xyzi({}).size(10, 10, 10).xyzi({}).build();
  auto r = parse_vox(many, "many.vox", small);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("import limit"), std::string::npos);
}

}  // namespace
}  // namespace rubble::voxel
