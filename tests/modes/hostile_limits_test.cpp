// Issue 30 part 4, the limits: nesting depth in every JSON file, counts checked before the work
// they imply, and replays that hold more than they play. Every case runs the real binary: it
// must refuse with the limit named (exit 1, never a signal, never exit 0).
// Index: [depth] [counts] [replays]

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "rubble/core/file.hpp"
#include "rubble/core/hash.hpp"
#include "run_rubble.hpp"
#include "test_support.hpp"

namespace rubble {
namespace {


std::string q(const std::filesystem::path& p) { return test::shell_quoted(p); }

void write(const std::filesystem::path& p, const std::string& text) { ASSERT_TRUE(write_file_text(p, text)); }

// `n` arrays inside one another, unclosed or closed: both are refused at the 129th bracket.
std::string nested(std::size_t n, bool closed) {
  std::string s(n, '[');
  if (closed) s.append(n, ']');
  return s;
}

// An 8^3 volume of values 0..100 with a sidecar.
std::filesystem::path tiny_raw(const std::filesystem::path& dir) {
  std::vector<std::uint8_t> bytes(512);
  for (std::size_t i = 0; i < bytes.size(); ++i) bytes[i] = static_cast<std::uint8_t>(i % 101);
  EXPECT_TRUE(write_file_bytes(dir / "tiny.raw", bytes));
  EXPECT_TRUE(write_file_text(dir / "tiny.raw.json", R"({"dims": [8, 8, 8]})"));
  return dir / "tiny.raw";
}

const char* kYard = R"({"name": "yard", "description": "a wall", "duration_s": 2,
  "camera": {"target": [0, 0.4, 0], "azimuth_deg": 30, "elevation_deg": 20, "distance_m": 3},
  "objects": [{"name": "wall", "kind": "wall", "source": {"generator": "box", "dims": [8, 8, 2]},
               "voxel_size_m": 0.05, "position_m": [0, 0, 0]}]})";

constexpr const char* kDeep = "arrays and objects nested more than 128 deep (the limit for every JSON file)";

// ---- [depth] ----------------------------------------------------------------------------------

// 10^5 and 10^6 nested brackets in every kind of JSON file: a scene, a replay's header and a
// replay's event line, an experiment, a transfer function, a sidecar.
TEST(HostileLimits, NestingIsCappedInEveryJsonFile) {
  const auto dir = test::scratch_dir("limits-depth");
  const auto raw = tiny_raw(dir);
  write(dir / "yard.json", kYard);
  // Each kind has a byte limit (scene 16 MiB, replay 64 MiB, experiment and transfer function
  // 1 MiB, sidecar 64 KiB): a file over it is refused by its size before it is parsed.
  const auto refused = [&](const CommandRun& r, const std::string& file, std::size_t bytes, std::size_t limit) {
    EXPECT_EQ(r.exit_code, 1) << r.output.substr(0, 2000);
    if (bytes > limit)
      EXPECT_TRUE(has(r, file + ": file is " + std::to_string(bytes) + " bytes, more than the limit of " +
                             std::to_string(limit)))
          << r.output.substr(0, 2000);
    else
      EXPECT_TRUE(has(r, file + ": " + std::string(kDeep))) << r.output.substr(0, 2000);
  };
  for (const std::size_t n : {std::size_t{30000}, std::size_t{100000}, std::size_t{1000000}}) {
    for (const bool closed : {false, true}) {
      SCOPED_TRACE(std::to_string(n) + (closed ? " closed" : " open"));
      const std::string deep = nested(n, closed);
      std::string text = R"({"name": "deep", "camera": {}, "objects": )" + deep + "}";
      write(dir / "deep_scene.json", text);
      refused(run_rubble("play --scene " + q(dir / "deep_scene.json") + " --no-render --frames 1"), "deep_scene.json",
              text.size(), 16u << 20);

      text = R"({"rubble_replay": 1, "scene": "yard.json", "x": )" + deep + "}\n";
      write(dir / "deep_header.jsonl", text);
      refused(run_rubble("replay " + q(dir / "deep_header.jsonl") + " --no-render --quiet"), "deep_header.jsonl:1",
              text.size(), 64u << 20);

      text = "{\"rubble_replay\": 1, \"scene\": \"yard.json\", \"tick_hz\": 60, \"ticks\": 60}\n{\"tick\": 1, \"fire\": " +
             deep + "}\n";
      write(dir / "deep_line.jsonl", text);
      refused(run_rubble("replay " + q(dir / "deep_line.jsonl") + " --no-render --quiet"), "deep_line.jsonl:2",
              text.size(), 64u << 20);

      text = R"({"name": "deep", "scene": "yard.json", "event": )" + deep + "}";
      write(dir / "deep_experiment.json", text);
      refused(run_rubble("perceive --experiment " + q(dir / "deep_experiment.json") + " --participant p1 --out " +
                         q(dir / "session") + " --headless --simulate-observer threshold=5,slope=3,lapse=0.02"),
              "deep_experiment.json", text.size(), 1u << 20);

      text = R"({"points": )" + deep + "}";
      write(dir / "deep_tf.json", text);
      refused(run_rubble("render " + q(raw) + " --mode volume --tf " + q(dir / "deep_tf.json") + " --size 32x24 --out " +
                         q(dir / "tf.png")),
              "deep_tf.json", text.size(), 1u << 20);
      EXPECT_FALSE(std::filesystem::exists(dir / "tf.png"));

      text = R"({"dims": )" + deep + "}";
      write(dir / "deep.raw.json", text);
      std::filesystem::copy_file(raw, dir / "deep.raw", std::filesystem::copy_options::overwrite_existing);
      refused(run_rubble("info " + q(dir / "deep.raw")), "deep.raw.json", text.size(), 64u << 10);
    }
  }
  // Objects count too, and 128 levels are still read (the limit is "more than 128").
  std::string objects;
  for (int i = 0; i < 129; ++i) objects += "{\"a\": ";
  objects += "1" + std::string(129, '}');
  write(dir / "deep_tf.json", R"({"points": [)" + objects + "]}");
  const CommandRun tf_objects = run_rubble("render " + q(raw) + " --mode volume --tf " + q(dir / "deep_tf.json") +
                                           " --out " + q(dir / "tf.png"));
  EXPECT_EQ(tf_objects.exit_code, 1) << tf_objects.output;
  EXPECT_TRUE(has(tf_objects, kDeep)) << tf_objects.output;
  // 128 deep ({, [, {, [ and 124 more): read, then refused by its schema.
  write(dir / "deep_tf.json", R"({"points": [{"x": 0, "rgba": [0, 0, 0, )" + std::string(124, '[') +
                                  std::string(124, ']') + "]}]}");
  const CommandRun at_limit = run_rubble("render " + q(raw) + " --mode volume --tf " + q(dir / "deep_tf.json") +
                                         " --out " + q(dir / "tf.png"));
  EXPECT_EQ(at_limit.exit_code, 1) << at_limit.output;
  EXPECT_FALSE(has(at_limit, kDeep)) << at_limit.output;
  EXPECT_TRUE(has(at_limit, "point 0")) << at_limit.output;
  std::filesystem::remove_all(dir);
}

// ---- [counts] ---------------------------------------------------------------------------------

// A scene of 10^6 objects is read in one pass (the duplicate-key check was quadratic through
// nlohmann's callback parser) and refused by the object limit; a key twice in one of them is
// still found.
TEST(HostileLimits, AMillionObjectsAreCountedNotPlayed) {
  const auto dir = test::scratch_dir("limits-objects");
  std::string scene = R"({"name": "many", "camera": {"target": [0, 0, 0], "azimuth_deg": 0, "elevation_deg": 0,
    "distance_m": 3}, "objects": [)";
  for (int i = 0; i < 1000000; ++i) scene += i == 0 ? "{\"name\": \"o\"}" : ",{\"name\": \"o\"}";
  write(dir / "many.json", scene + "]}");
  const CommandRun many = run_rubble("play --scene " + q(dir / "many.json") + " --no-render --frames 1");
  EXPECT_EQ(many.exit_code, 1) << many.output;
  EXPECT_TRUE(has(many, "objects: at most 4096 objects, got 1000000")) << many.output;
  write(dir / "twice.json", scene + R"(,{"name": "p", "kind": "wall", "name": "q"}]})");
  const CommandRun twice = run_rubble("play --scene " + q(dir / "twice.json") + " --no-render --frames 1");
  EXPECT_EQ(twice.exit_code, 1) << twice.output;
  EXPECT_TRUE(has(twice, "key \"name\" appears twice in one object")) << twice.output;
  std::filesystem::remove_all(dir);
}

// A 1 MiB transfer function (tens of thousands of points) is refused by its point count.
TEST(HostileLimits, ATransferFunctionsPointsAreCountedFirst) {
  const auto dir = test::scratch_dir("limits-tf");
  const auto raw = tiny_raw(dir);
  std::string tf = R"({"points": [)";
  for (int i = 0; tf.size() < (1u << 20) - 64; ++i)
    tf += std::string(i == 0 ? "" : ",") + "{\"x\": " + std::to_string(i * 255.0 / 40000.0) + ", \"rgba\": [1, 1, 1, 1]}";
  write(dir / "big.json", tf + "]}");
  const CommandRun big = run_rubble("render " + q(raw) + " --mode volume --tf " + q(dir / "big.json") + " --out " +
                                    q(dir / "big.png"));
  EXPECT_EQ(big.exit_code, 1) << big.output;
  EXPECT_TRUE(has(big, "control points, more than the limit of 1024")) << big.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "big.png"));
  std::filesystem::remove_all(dir);
}

// A 112-byte octree file claiming 1024^3 voxels: one root node, depth 0, a right checksum.
std::vector<std::uint8_t> claimed_octree(std::int32_t axis) {
  // Filled in place (GCC 12 warns falsely, array-bounds, on vector::insert here).
  std::vector<std::uint8_t> f(112, 0);
  std::memcpy(f.data(), "RBLOCTRE", 8);
  const std::uint32_t version = 2;
  std::memcpy(f.data() + 8, &version, 4);
  const std::int32_t dims[3] = {axis, axis, axis};
  std::memcpy(f.data() + 12, dims, 12);
  std::int32_t max_level = 0;
  while ((1 << max_level) < axis) ++max_level;
  std::memcpy(f.data() + 24, &max_level, 4);  // depth (28) 0, threshold (32) 0
  f[38] = 1;                                   // root filled
  const std::uint32_t node_levels = 1;
  std::memcpy(f.data() + 64, &node_levels, 4);
  const std::uint64_t node_count = 1;
  std::memcpy(f.data() + 72, &node_count, 8);
  const std::uint32_t level_begin[2] = {0, 1};
  std::memcpy(f.data() + 88, level_begin, 8);
  f[102] = f[103] = 0xff;  // the root: no children, average alpha 1
  const std::uint64_t checksum = hash_bytes(f.data(), 104);
  std::memcpy(f.data() + 104, &checksum, 8);
  return f;
}

// The file claims 1024^3 voxels in 112 bytes: `view --octree` refuses it by the view's limit
// before a voxel is made (it aborted making 1 GiB of them twice over); a small one is read.
TEST(HostileLimits, AnOctreeFilesDimsAreCheckedBeforeItIsDrawn) {
  const auto dir = test::scratch_dir("limits-rbo");
  const std::vector<std::uint8_t> big = claimed_octree(1024);
  ASSERT_EQ(big.size(), 112u);
  ASSERT_TRUE(write_file_bytes(dir / "big.rbo", big));
  const CommandRun r = run_headless("view --octree " + q(dir / "big.rbo") + " --frames 1 --size 32x24");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_TRUE(has(r, "big.rbo: an octree of 1024x1024x1024 is drawn on its own from a volume of as many voxels "
                     "(1073741824), over the limit of 268435456 (2^28)"))
      << r.output;
  // 16^3 in the same 112 bytes is drawn.
  ASSERT_TRUE(write_file_bytes(dir / "small.rbo", claimed_octree(16)));
  const CommandRun small = run_headless("view --octree " + q(dir / "small.rbo") + " --frames 1 --size 32x24 --out " +
                                        q(dir / "view"));
  EXPECT_EQ(small.exit_code, 0) << small.output;
  std::filesystem::remove_all(dir);
}

// 2^64 - 1 read as a signed integer was -1 (a scene's max_depth: full depth): out of range,
// never wrapped, in a scene and in a sidecar.
TEST(HostileLimits, IntegersAreWholeAndNeverWrap) {
  const auto dir = test::scratch_dir("limits-integers");
  std::string deep_scene = kYard;
  deep_scene.insert(deep_scene.size() - 1, R"(, "settings": {"octree": {"max_depth": 18446744073709551615}})");
  write(dir / "max_depth.json", deep_scene);
  const CommandRun max_depth = run_rubble("play --scene " + q(dir / "max_depth.json") + " --no-render --frames 1");
  EXPECT_EQ(max_depth.exit_code, 1) << max_depth.output;
  EXPECT_TRUE(has(max_depth, "settings.octree.max_depth: expected an integer in [-1, 16], got 18446744073709551615"))
      << max_depth.output;
  const auto raw = tiny_raw(dir);
  write(dir / "tiny.raw.json", R"({"dims": [8, 18446744073709551615, 8]})");
  const CommandRun dims = run_rubble("info " + q(raw));
  EXPECT_EQ(dims.exit_code, 1) << dims.output;
  EXPECT_TRUE(has(dims, "\"dims\" value 18446744073709551615 is out of range (1..1073741824)")) << dims.output;
  std::filesystem::remove_all(dir);
}

// ---- [replays] --------------------------------------------------------------------------------

std::string header(const std::string& extra) {
  return R"({"rubble_replay": 1, "scene": "yard.json", "tick_hz": 60, "ticks": 60)" + extra + "}\n";
}

TEST(HostileLimits, AReplayHoldsNothingItDoesNotPlay) {
  const auto dir = test::scratch_dir("limits-replay");
  write(dir / "yard.json", kYard);
  const auto replay = [&](const std::string& name, const std::string& text) {
    write(dir / name, text);
    return run_rubble("replay " + q(dir / name) + " --no-render --quiet --verify");
  };
  const std::string check = R"("check": {"state": "1", "physics": "2", "volumes": "3", "octrees": "4"})";
  // A check after the last tick would never be compared, an event at or after it never run.
  const CommandRun late_check = replay("late_check.jsonl", header("") + "{\"tick\": 61, " + check + "}\n");
  EXPECT_EQ(late_check.exit_code, 1) << late_check.output;
  EXPECT_TRUE(has(late_check, "late_check.jsonl:2: tick: a check at tick 61 lies after the replay's last tick, 60 (the "
                              "header's ticks): it would never be compared"))
      << late_check.output;
  const CommandRun late_event =
      replay("late_event.jsonl", header("") + R"({"tick": 60, "carve": {"at": [0, 0, 0], "radius": 0.1}})" + "\n");
  EXPECT_EQ(late_event.exit_code, 1) << late_event.output;
  EXPECT_TRUE(has(late_event, "late_event.jsonl:2: tick: an event at tick 60 lies at or after the replay's last tick, 60 "
                              "(the header's ticks): it would never run"))
      << late_event.output;
  // An event at tick 23 (23 / 60.0 is one ulp above 23 steps of 1 / 60.0) in a 24-tick replay
  // runs in its tick, not one late or never.
  const CommandRun last = replay("last.jsonl", R"({"rubble_replay": 1, "scene": "yard.json", "tick_hz": 60, "ticks": 24})"
                                               "\n" R"({"tick": 23, "carve": {"at": [0, 0.2, 0], "radius": 0.1}})" "\n");
  EXPECT_EQ(last.exit_code, 3) << last.output;  // played whole; --verify fails only for want of check lines
  EXPECT_TRUE(has(last, "the replay has no check lines")) << last.output;
  EXPECT_FALSE(has(last, "did not run")) << last.output;
  // Without ticks in the header the scene's duration_s (2 s: 120 ticks) ends it.
  const CommandRun by_duration = replay("by_duration.jsonl", R"({"rubble_replay": 1, "scene": "yard.json", "tick_hz": 60})"
                                                             "\n{\"tick\": 500, " + check + "}\n");
  EXPECT_EQ(by_duration.exit_code, 1) << by_duration.output;
  EXPECT_TRUE(has(by_duration, "by_duration.jsonl:2: tick: a check at tick 500 lies after the replay's last tick, 120 "
                               "(the scene's duration_s"))
      << by_duration.output;
  // Header values that are not what they claim.
  const CommandRun strategy = replay("strategy.jsonl", header(R"(, "strategy": "fastest")"));
  EXPECT_EQ(strategy.exit_code, 1) << strategy.output;
  EXPECT_TRUE(has(strategy, "strategy.jsonl:1: strategy: \"fastest\" is not a rebuild strategy (known: keep-complete, "
                            "incremental, study)"))
      << strategy.output;
  const CommandRun seed = replay("seed.jsonl", header(R"(, "seed": 1.7)"));
  EXPECT_EQ(seed.exit_code, 1) << seed.output;
  EXPECT_TRUE(has(seed, "seed.jsonl:1: seed: expected an integer in [0, 18446744073709551615], got 1.7")) << seed.output;
  const CommandRun negative_seed = replay("negative_seed.jsonl", header(R"(, "seed": -3)"));
  EXPECT_EQ(negative_seed.exit_code, 1) << negative_seed.output;
  EXPECT_TRUE(has(negative_seed, "seed: expected an integer in [0, 18446744073709551615], got -3")) << negative_seed.output;
  const CommandRun whole = replay("whole.jsonl", header("") + "{\"tick\": 1.0, " + check + "}\n");
  EXPECT_EQ(whole.exit_code, 1) << whole.output;
  EXPECT_TRUE(has(whole, "whole.jsonl:2: tick: expected an integer in [0, 216000], got 1.0")) << whole.output;
  // 2^30 ticks ran until memory ran out: refused before a tick is played.
  const CommandRun ticks = replay("ticks.jsonl", R"({"rubble_replay": 1, "scene": "yard.json", "tick_hz": 60, "ticks": 1073741824})"
                                                 "\n");
  EXPECT_EQ(ticks.exit_code, 1) << ticks.output;
  EXPECT_TRUE(has(ticks, "ticks.jsonl:1: ticks: expected an integer in [0, 216000], got 1073741824")) << ticks.output;
  // What is in range still plays and verifies nothing it did not see.
  const CommandRun fine = replay("fine.jsonl", header(R"(, "seed": 18446744073709551615, "strategy": "study")"));
  EXPECT_EQ(fine.exit_code, 3) << fine.output;  // no check lines: --verify fails, saying so
  EXPECT_TRUE(has(fine, "the replay has no check lines")) << fine.output;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace rubble
