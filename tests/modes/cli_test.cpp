// Runs the real `rubble` binary the way a user would and checks what it prints and returns.

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "rubble/core/file.hpp"
#include "run_rubble.hpp"
#include "test_support.hpp"

namespace rubble {
namespace {

TEST(Cli, HelpListsTheModes) {
  const CommandRun r = run_rubble("--help");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("info"), std::string::npos) << r.output;
}

TEST(Cli, UnknownOptionsAndModesFailClearly) {
  const CommandRun opt = run_rubble("--frobnicate");
  EXPECT_NE(opt.exit_code, 0);
  EXPECT_NE(opt.output.find("--frobnicate"), std::string::npos) << opt.output;
  const CommandRun mode = run_rubble("info --dims 1 2");
  EXPECT_NE(mode.exit_code, 0) << mode.output;
}

TEST(Cli, InfoOnEveryVoxFileMatchesTheManifest) {
  const auto dir = test::testdata_dir() / "vox";
  std::ifstream in(dir / "MANIFEST.json");
  ASSERT_TRUE(in);
  const auto manifest = nlohmann::json::parse(in);
  for (const auto& [name, expect] : manifest.items()) {
    SCOPED_TRACE(name);
    const CommandRun r = run_rubble("info --json '" + (dir / name).string() + "'");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const auto j = nlohmann::json::parse(r.output);
    EXPECT_EQ(j["version"], expect["version"]);
    EXPECT_EQ(j["has_palette"], expect["has_palette"]);
    ASSERT_EQ(j["models"].size(), expect["models"].size());
    if (expect["models"].size() == 1 && expect["models"][0].contains("distinct_colour_indices")) {
      EXPECT_EQ(j["palette_used"].size(), expect["models"][0]["distinct_colour_indices"]);
    }
    for (std::size_t i = 0; i < j["models"].size(); ++i) {
      EXPECT_EQ(j["models"][i]["size"], expect["models"][i]["size"]);
      if (expect["models"][i].contains("voxels")) {
        EXPECT_EQ(j["models"][i]["voxels"], expect["models"][i]["voxels"]);
      }
      if (expect["models"][i].contains("distinct_colour_indices")) {
        EXPECT_EQ(j["models"][i]["distinct_colour_indices"], expect["models"][i]["distinct_colour_indices"]);
      }
    }
  }
}

TEST(Cli, InfoOnTheBrainVolumeAndAsText) {
  const auto brain = test::testdata_dir() / "raw" / "mni152_gm_197x233x189_u8.raw.gz";
  const CommandRun j = run_rubble("info --json '" + brain.string() + "'");
  ASSERT_EQ(j.exit_code, 0) << j.output;
  const auto info = nlohmann::json::parse(j.output);
  EXPECT_EQ(info["dims"], nlohmann::json::array({197, 233, 189}));
  EXPECT_EQ(info["bits"], 8);
  EXPECT_EQ(info["gzip"], true);
  EXPECT_EQ(info["value_range"], nlohmann::json::array({0, 255}));
  const CommandRun text = run_rubble("info '" + brain.string() + "' '" + (test::testdata_dir() / "vox" / "deer.vox").string() + "'");
  ASSERT_EQ(text.exit_code, 0) << text.output;
  EXPECT_NE(text.output.find("dimensions: 197x233x189"), std::string::npos) << text.output;
  EXPECT_NE(text.output.find("models:     4 (PACK: animation frames)"), std::string::npos) << text.output;
}

TEST(Cli, BadFilesGiveAnErrorNamingTheFile) {
  const auto dir = test::scratch_dir("cli");
  // A MAIN chunk that claims 65535 bytes of children in a 20-byte file.
  const std::vector<std::uint8_t> broken = {'V', 'O', 'X', ' ', 150, 0, 0, 0, 'M', 'A',
                                            'I', 'N', 0,   0,   0,   0, 0xff, 0xff, 0, 0};
  ASSERT_TRUE(write_file_bytes(dir / "broken.vox", broken));
  const CommandRun vox = run_rubble("info '" + (dir / "broken.vox").string() + "'");
  EXPECT_EQ(vox.exit_code, 1);
  EXPECT_NE(vox.output.find("broken.vox: chunk 'MAIN'"), std::string::npos) << vox.output;
  ASSERT_TRUE(write_file_text(dir / "plain.raw", std::string(100, 'x')));
  const CommandRun nodims = run_rubble("info '" + (dir / "plain.raw").string() + "'");
  EXPECT_EQ(nodims.exit_code, 1);
  EXPECT_NE(nodims.output.find("--dims"), std::string::npos) << nodims.output;
  const CommandRun wrong = run_rubble("info '" + (dir / "plain.raw").string() + "' --dims 10 10 2");
  EXPECT_EQ(wrong.exit_code, 1);
  EXPECT_NE(wrong.output.find("truncated: 100 bytes, 200 expected"), std::string::npos) << wrong.output;
  const CommandRun right = run_rubble("info '" + (dir / "plain.raw").string() + "' --dims 10 5 2 --json");
  EXPECT_EQ(right.exit_code, 0) << right.output;
  const CommandRun missing = run_rubble("info /nonexistent.vox");
  EXPECT_NE(missing.exit_code, 0);
  std::filesystem::remove_all(dir);
}

TEST(Cli, PlayHeadlessWritesAScreenshotAndACostReport) {
  const auto dir = test::scratch_dir("play");
  const CommandRun r = run_headless("play --frames 40 --size 64x48 --out '" + dir.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("CPU frame"), std::string::npos) << r.output;
  EXPECT_GT(std::filesystem::file_size(dir / "screenshot.png"), 100u);
  EXPECT_TRUE(std::filesystem::exists(dir / "cost.txt"));
  auto text = read_file_text(dir / "cost.json", 1 << 24);
  ASSERT_TRUE(text.ok()) << text.error().message;
  const auto j = nlohmann::json::parse(text.value());
  EXPECT_EQ(j["scene"], "demo");
  EXPECT_EQ(j["frames"], 40);
  EXPECT_TRUE(j["physics"].get<bool>());
  EXPECT_TRUE(j["renderer"].is_string());
  std::set<std::string> phases;
  for (const auto& p : j["costs"]["phases"]) phases.insert(p["name"].get<std::string>());
  for (const char* name : {"input", "simulation", "sim.physics", "octree.schedule", "octree.collect", "gpu.upload",
                           "render", "render.submit", "render.gpu"})
    EXPECT_TRUE(phases.count(name)) << name;
  EXPECT_DOUBLE_EQ(j["costs"]["budget_ms"].get<double>(), 1000.0 / 60.0);
  std::filesystem::remove_all(dir);
}

TEST(Cli, PlayWithoutARendererOrOnABadSceneSaysSo) {
  const auto dir = test::scratch_dir("play-norender");
  const CommandRun r = run_headless("play --no-render --frames 20 --out '" + dir.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "screenshot.png"));
  auto text = read_file_text(dir / "cost.json", 1 << 24);
  ASSERT_TRUE(text.ok()) << text.error().message;
  EXPECT_TRUE(nlohmann::json::parse(text.value())["renderer"].is_null());
  const CommandRun gallery = run_headless("play --scene gallery --no-render --frames 5 --out '" + dir.string() + "'");
  ASSERT_EQ(gallery.exit_code, 0) << gallery.output;
  EXPECT_NE(gallery.output.find("no physics"), std::string::npos) << gallery.output;
  const CommandRun bad = run_headless("play --scene castle");
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_NE(bad.output.find("unknown scene 'castle'"), std::string::npos) << bad.output;
  const CommandRun list = run_headless("play --list-scenes");
  EXPECT_EQ(list.exit_code, 0);
  EXPECT_NE(list.output.find("gallery"), std::string::npos) << list.output;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace rubble

namespace rubble {
namespace {

TEST(Cli, BenchOctreeWritesTheDocumentedJson) {
  const auto dir = test::scratch_dir("bench-octree");
  const std::string out = (dir / "octree.json").string();
  const CommandRun r = run_rubble("bench octree --only nucleon --quick --repeats 1 --json '" + out + "'", RUBBLE_SOURCE_DIR);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("seed-bfs-recursive"), std::string::npos) << r.output;
  std::ifstream in(out);
  const auto j = nlohmann::json::parse(in);
  ASSERT_EQ(j["volumes"].size(), 1u);
  const auto& v = j["volumes"][0];
  EXPECT_EQ(v["name"], "nucleon");
  EXPECT_EQ(v["dims"], nlohmann::json::array({41, 41, 41}));
  for (const char* key : {"builders", "per_depth", "crater", "progressive", "rotation"}) EXPECT_FALSE(v[key].empty()) << key;
  std::set<std::string> names;
  for (const auto& b : v["builders"]) {
    names.insert(b["name"].get<std::string>());
    for (const char* key : {"threads", "depth", "median_ms", "nodes", "bytes", "bandwidth_fraction"})
      EXPECT_TRUE(b.contains(key)) << key;
    if (b["name"] == "rubble") {
      EXPECT_TRUE(b.contains("cold_median_ms"));
    }
  }
  // The read pass over a buffer of the volume's size, measured in the same run.
  EXPECT_EQ(v["volume_bytes"].get<std::size_t>(), 41u * 41u * 41u);
  EXPECT_GT(v["bandwidth_gbs"].get<double>(), 0.0);
  EXPECT_GT(v["read_pass_ms"].get<double>(), 0.0);
  for (const char* n : {"seed-bfs-recursive", "seed-bfs-queue", "seed-dfs", "seed-octants", "rubble",
                        "nanovdb-gridbuilder", "openvdb-copyfromdense"})
    EXPECT_TRUE(names.count(n)) << n;
  EXPECT_EQ(v["per_depth"].size(), 7u);  // depths 0..6 for a 64^3 cube
  for (const auto& c : v["crater"]) {
    EXPECT_TRUE(c["identical"].get<bool>());
    EXPECT_GT(c["nodes_written"].get<std::size_t>(), 0u);
    EXPECT_TRUE(c.contains("upload_bytes"));
  }
  EXPECT_NEAR(v["per_depth"].back()["alpha_mae"].get<double>(), 0.0, 1e-9);
  EXPECT_EQ(v["per_depth"].back()["misclassified_fraction"].get<double>(), 0.0);
  EXPECT_EQ(j["rule"], "exact");
  ASSERT_EQ(v["rules"].size(), 2u);
  EXPECT_EQ(v["rules"][0]["rule"], "exact");
  EXPECT_EQ(v["rules"][0]["misclassified_voxels"].get<std::uint64_t>(), 0u);
  EXPECT_EQ(v["rules"][1]["rule"], "study");
  EXPECT_GT(v["exact_over_study_ms"].get<double>(), 0.0);
  EXPECT_NE(r.output.find("exactness costs"), std::string::npos) << r.output;
  std::filesystem::remove_all(dir);
}

TEST(Cli, BenchPhysicsWritesTheDocumentedJson) {
  // The keys docs/physics.md lists; the scenarios one with a resting structure and one without.
  const auto dir = test::scratch_dir("bench-physics");
  const std::string out = (dir / "physics.json").string();
  const CommandRun r = run_rubble("bench physics --quick --seconds 0.1 --scenarios crate_stack blast --json '" + out + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("Peer anchors"), std::string::npos) << r.output;
  std::ifstream in(out);
  const auto j = nlohmann::json::parse(in);
  for (const char* key : {"seconds_per_scenario", "seed", "bullet", "settings", "target_200_bodies_120hz",
                          "shape_build_4096_ms", "fracture", "fracture_local", "peers"})
    EXPECT_TRUE(j.contains(key)) << key;
  ASSERT_EQ(j["settings"].size(), 4u);  // 60 and 240 Hz x 10 iterations x 2 scenarios
  for (const auto& s : j["settings"])
    for (const char* key : {"hz", "iterations", "scenario", "bodies", "step_ms_median", "step_ms_p99",
                            "max_penetration_m", "stack_drift_m", "energy_gain", "tunnels"})
      EXPECT_TRUE(s.contains(key)) << key;
  EXPECT_TRUE(j["settings"][0]["stack_drift_m"].is_number());
  EXPECT_TRUE(j["settings"][1]["stack_drift_m"].is_null());  // the blast
  for (const char* key : {"step_ms_median", "step_ms_p99", "target_ms_p99"})
    EXPECT_TRUE(j["target_200_bodies_120hz"].contains(key)) << key;
  ASSERT_EQ(j["fracture"].size(), 4u);
  for (const char* key : {"voxels", "dims", "shape_boxes", "voxels_removed", "pieces", "connectivity_ms",
                          "shape_rebuild_ms", "carve_ms"})
    EXPECT_TRUE(j["fracture"][0].contains(key)) << key;
  ASSERT_EQ(j["fracture_local"].size(), 5u);
  const auto& local = j["fracture_local"][0];
  for (const char* key : {"case", "kind", "dims", "voxels", "shape_boxes", "voxels_removed", "pieces", "debris_voxels",
                          "find_islands_ms", "find_detached_islands_ms", "detached_seeds", "detached_visited"})
    EXPECT_TRUE(local.contains(key)) << key;
  for (const char* pass : {"local", "whole"})
    for (const char* key : {"connectivity_ms", "shape_rebuild_ms", "shape_boxes_after"})
      EXPECT_TRUE(local[pass].contains(key)) << pass << "." << key;
  ASSERT_EQ(j["peers"].size(), 4u);
  for (const char* key : {"scene", "bodies", "hz", "iterations", "step_ms_median", "step_ms_p99"})
    EXPECT_TRUE(j["peers"][0].contains(key)) << key;
  // --table-only: the table and nothing after it, in the run and in the file.
  const CommandRun t = run_rubble("bench physics --table-only --seconds 0.1 --rates 60 --iterations 5 "
                                  "--scenarios crate_stack --json '" + out + "'");
  ASSERT_EQ(t.exit_code, 0) << t.output;
  std::ifstream in2(out);
  const auto k = nlohmann::json::parse(in2);
  EXPECT_EQ(k["settings"].size(), 1u);
  for (const char* key : {"target_200_bodies_120hz", "shape_build_4096_ms", "fracture", "fracture_local", "peers"})
    EXPECT_FALSE(k.contains(key)) << key;
  std::filesystem::remove_all(dir);
}

TEST(Cli, AScenePaysOnlyForWhatItNeeds) {
  // The viewer (one scalar volume, nothing moves): no physics world, the octree workers asked
  // for and no more, no GL program without a renderer. The run says so first, and cost.json too.
  const auto dir = test::scratch_dir("created");
  const CommandRun viewer = run_rubble("play --scene viewer --no-render --frames 5 --threads 1 --out '" + dir.string() + "'");
  ASSERT_EQ(viewer.exit_code, 0) << viewer.output;
  EXPECT_EQ(viewer.output.rfind("created: physics none (nothing moves or breaks); octree workers: 1; objects: 1 static, "
                                "0 in physics; GL programs: none (no renderer)", 0), 0u)
      << "the first line says what was created:\n" << viewer.output;
  std::ifstream in(dir / "cost.json");
  const auto j = nlohmann::json::parse(in);
  ASSERT_TRUE(j.contains("created")) << j.dump();
  EXPECT_FALSE(j["created"]["physics_world"].get<bool>());
  EXPECT_EQ(j["created"]["octree_worker_threads"].get<int>(), 1);
  EXPECT_FALSE(j["created"]["renderer"].get<bool>());
  EXPECT_TRUE(j["created"]["gl_programs"].empty());
  EXPECT_EQ(j["created"]["objects"]["static"].get<int>(), 1);
  EXPECT_EQ(j["created"]["objects"]["physics"].get<int>(), 0);
  EXPECT_TRUE(j["physics"].is_boolean() && !j["physics"].get<bool>());
  // The courtyard moves and breaks: it has a physics world.
  const CommandRun courtyard = run_rubble("play --scene courtyard --no-render --frames 5 --threads 1 --out '" + dir.string() + "'");
  ASSERT_EQ(courtyard.exit_code, 0) << courtyard.output;
  std::ifstream in2(dir / "cost.json");
  const auto k = nlohmann::json::parse(in2);
  EXPECT_TRUE(k["created"]["physics_world"].get<bool>());
  EXPECT_GE(k["created"]["objects"]["physics"].get<int>(), 100);
  EXPECT_EQ(k["scene"], "courtyard");
  std::filesystem::remove_all(dir);
}

TEST(Cli, OctreeRuleOptionIsCheckedAndReported) {
  const auto dir = test::scratch_dir("rule");
  const std::string vox = (test::testdata_dir() / "vox" / "menger.vox").string();
  const CommandRun bad = run_rubble("render '" + vox + "' --renderer cpu --rule average --out '" + (dir / "x.png").string() + "'");
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_NE(bad.output.find("--rule"), std::string::npos) << bad.output;
  for (const char* rule : {"exact", "study"}) {
    const CommandRun r = run_rubble("render '" + vox + "' --renderer cpu --size 64x48 --rule " + std::string(rule) +
                                    " --out '" + (dir / (std::string(rule) + ".png")).string() + "'");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find(std::string(rule) + " rule"), std::string::npos) << r.output;
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace rubble
