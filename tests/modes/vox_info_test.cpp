// `rubble info FILE.vox --json` lists the scene as the import places it (issue 30): every
// instance in the scene walk's order with its name, model, hidden, voxels and the world cells
// (MagicaVoxel's axes) its voxels occupy; several files print one JSON array; and the hostile
// scene graphs of tests/fuzz/corpus/vox are refused naming the limit.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "run_rubble.hpp"
#include "test_support.hpp"

namespace rubble {
namespace {

std::string q(const std::filesystem::path& p) { return test::shell_quoted(p); }

std::filesystem::path source(const std::string& rel) { return std::filesystem::path(RUBBLE_SOURCE_DIR) / rel; }

TEST(VoxInfo, JsonListsEveryInstanceWithItsWorldCells) {
  const CommandRun r = run_rubble("info --json " + q(source("tests/data/vox/test_multiple_model_scene.vox")));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  const auto& instances = j.at("instances");
  ASSERT_EQ(instances.size(), 104u);
  std::uint64_t voxels = 0;
  for (const auto& i : instances) {
    for (const char* key : {"name", "model", "hidden", "voxels", "cells_min", "cells_max"}) ASSERT_TRUE(i.contains(key)) << key;
    const auto& model = j.at("models").at(i.at("model").get<std::size_t>());
    EXPECT_EQ(i.at("voxels"), model.at("voxels"));
    // The cells' box holds the voxels and, a rotation being a permutation of axes, has the
    // model's size axes in some order.
    std::vector<int> box, size;
    for (int k = 0; k < 3; ++k) {
      box.push_back(i["cells_max"][k].get<int>() - i["cells_min"][k].get<int>() + 1);
      size.push_back(model["size"][k].get<int>());
    }
    EXPECT_LE(static_cast<std::uint64_t>(box[0]) * box[1] * box[2], static_cast<std::uint64_t>(size[0]) * size[1] * size[2]);
    EXPECT_GE(static_cast<std::uint64_t>(box[0]) * box[1] * box[2], i.at("voxels").get<std::uint64_t>());
    voxels += i.at("voxels").get<std::uint64_t>();
  }
  EXPECT_GT(voxels, 10000u);
  // The first instance as ogt_vox.h itself places it (its reader, then
  // ogt_vox_sample_instance_transform_global and floor(M (v + 1/2 - floor(size / 2))): 176 voxels
  // in (50, 10, 6)..(57, 17, 13). tests/voxel/vox_scene_test.cpp checks every voxel of every instance.
  EXPECT_EQ(instances[0]["hidden"], false);
  EXPECT_EQ(instances[0]["voxels"], 176);
  EXPECT_EQ(instances[0]["cells_min"], nlohmann::json::array({50, 10, 6}));
  EXPECT_EQ(instances[0]["cells_max"], nlohmann::json::array({57, 17, 13}));
}

TEST(VoxInfo, SeveralFilesPrintOneJsonArrayInTheOrderGiven) {
  const auto deer = test::testdata_dir() / "vox" / "deer.vox";
  const auto glasses = source("tests/data/vox/vox_glasses.vox");
  const CommandRun r = run_rubble("info --json " + q(deer) + " " + q(glasses));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  ASSERT_TRUE(j.is_array());
  ASSERT_EQ(j.size(), 2u);
  EXPECT_EQ(j[0]["file"], deer.string());
  EXPECT_EQ(j[1]["file"], glasses.string());
  // A PACK animation without a scene graph is one instance: frame 0.
  ASSERT_EQ(j[0]["instances"].size(), 1u);
  EXPECT_EQ(j[0]["instances"][0]["model"], 0);
  EXPECT_EQ(j[0]["models"].size(), 4u);
  ASSERT_EQ(j[1]["instances"].size(), 1u);
  // vengi's golden volume of vox_glasses (tests/data/vox/vox_glasses.h.gz) spans vengi's
  // (-7, 48, -2)..(6, 51, 6), MagicaVoxel's (-7, -2, 48)..(6, 6, 51).
  EXPECT_EQ(j[1]["instances"][0]["cells_min"], nlohmann::json::array({-7, -2, 48}));
  EXPECT_EQ(j[1]["instances"][0]["cells_max"], nlohmann::json::array({6, 6, 51}));
  const CommandRun text = run_rubble("info " + q(glasses));
  EXPECT_TRUE(has(text, "instances:  1 (0 hidden)")) << text.output;
}

TEST(VoxInfo, HostileSceneGraphsAreRefusedNamingTheLimit) {
  const auto corpus = source("tests/fuzz/corpus/vox");
  const CommandRun dag = run_rubble("info " + q(corpus / "dag_262144_instances.vox"));
  EXPECT_EQ(dag.exit_code, 1) << dag.output;
  EXPECT_TRUE(has(dag, "places more than 16384 instances (the import limit")) << dag.output;
  const CommandRun play = run_rubble("play --no-render --frames 1 --scene " + q(corpus / "dag_262144_instances.vox"));
  EXPECT_EQ(play.exit_code, 1) << play.output;
  EXPECT_TRUE(has(play, "places more than 16384 instances")) << play.output;
  const CommandRun deep = run_rubble("info " + q(corpus / "deep_82_nodes.vox"));
  EXPECT_EQ(deep.exit_code, 1) << deep.output;
  EXPECT_TRUE(has(deep, "nests more than 64 nodes deep (the import limit)")) << deep.output;
  const CommandRun cycle = run_rubble("info " + q(corpus / "cycle.vox"));
  EXPECT_EQ(cycle.exit_code, 1) << cycle.output;
  EXPECT_TRUE(has(cycle, "contains itself")) << cycle.output;
  // Duplicate voxels are counted once (the last colour kept) and reported.
  const CommandRun dup = run_rubble("info --json " + q(corpus / "duplicate_voxels.vox"));
  ASSERT_EQ(dup.exit_code, 0) << dup.output;
  const auto j = nlohmann::json::parse(dup.output);
  EXPECT_EQ(j["models"][0]["voxels"], 2);
  EXPECT_EQ(j["models"][0]["duplicate_voxels"], 1);
  EXPECT_EQ(j["instances"][0]["voxels"], 2);
}

TEST(VoxInfo, EmptyModelsAndHiddenLayersAsOgtVoxReadsThem) {
  // Three instances: model 0 turned (_r 17) and moved, model 0 on a hidden layer, and an empty
  // model 1, which is dropped.
  const CommandRun r = run_rubble("info --json " + q(source("tests/fuzz/corpus/vox/rotated_hidden_empty.vox")));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  ASSERT_EQ(j["instances"].size(), 2u);
  EXPECT_EQ(j["instances"][0]["hidden"], false);
  EXPECT_EQ(j["instances"][1]["hidden"], true);
  // Model 0 is 3x2x1, voxels (0,0,0) and (2,1,0); pivot (1,1,0). _r 17 is rows (0,-1,0),
  // (1,0,0), (0,0,1); t = (1,2,3). (0,0,0): R (-0.5,-0.5,0.5) + t = (1.5, 1.5, 3.5) -> (1,1,3);
  // (2,1,0): R (1.5,0.5,0.5) + t = (0.5, 3.5, 3.5) -> (0,3,3).
  EXPECT_EQ(j["instances"][0]["cells_min"], nlohmann::json::array({0, 1, 3}));
  EXPECT_EQ(j["instances"][0]["cells_max"], nlohmann::json::array({1, 3, 3}));
}

}  // namespace
}  // namespace rubble
