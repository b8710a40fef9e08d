// Input that used to be silently ignored or misreported (issue 30, part 4): each case runs the
// real binary and checks that it is refused with a message naming the option, file or line, or
// that it is now reported as it is.
// Index: [options and files] [raw files] [scenes] [replays] [perception]

#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

#include "rubble/core/file.hpp"
#include "rubble/voxel/raw_io.hpp"
#include "run_rubble.hpp"
#include "test_support.hpp"

namespace rubble {
namespace {


std::string q(const std::filesystem::path& p) { return test::shell_quoted(p); }

std::filesystem::path teapot() { return test::testdata_dir() / "vox" / "teapot.vox"; }

void write(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
}

std::string read(const std::filesystem::path& path) {
  auto text = read_file_text(path, 1u << 24);
  return text ? text.value() : std::string();
}

// An 8x8x8 8-bit volume of a few values, as bytes.
std::vector<std::uint8_t> small_volume_bytes() {
  std::vector<std::uint8_t> b(512);
  for (std::size_t i = 0; i < b.size(); ++i) b[i] = static_cast<std::uint8_t>((i * 7) % 256);
  return b;
}

// The same volume written gzip-compressed by the program's own writer, as bytes.
std::string gzip_of_small_volume(const std::filesystem::path& dir) {
  auto volume = voxel::Volume8::create(glm::ivec3(8));
  EXPECT_TRUE(volume.ok());
  const auto bytes = small_volume_bytes();
  std::copy(bytes.begin(), bytes.end(), volume.value().mutable_data().begin());
  voxel::RawFormat format;
  format.compression = voxel::Compression::Gzip;
  const std::filesystem::path file = dir / "made.raw.gz";
  EXPECT_TRUE(voxel::save_raw(file, voxel::ScalarVolume(std::move(volume).value()), format, false).ok());
  return read(file);
}

// A small static scene (no test data needed), with or without a description.
std::string box_scene(const std::string& name, bool description) {
  return "{\"name\": \"" + name + "\", " + (description ? "\"description\": \"a box\", " : "") +
         "\"camera\": {\"target\": [0, 0.4, 0], \"azimuth_deg\": 30, \"elevation_deg\": 20, \"distance_m\": 4},"
         " \"objects\": [{\"name\": \"b\", \"kind\": \"static\", \"source\": {\"generator\": \"box\", \"dims\": [16, 16, 16]},"
         " \"voxel_size_m\": 0.05, \"position_m\": [0, 0, 0]}]}";
}

// ---- [options and files] -------------------------------------------------------------------

TEST(HostileIgnored, OptionsOfTheOtherFileTypeAreRefusedNamingTheOptionAndTheFile) {
  const auto dir = test::scratch_dir("ignored-options");
  write(dir / "v_8x8x8.raw", std::string(512, '\x40'));
  const std::string vox = q(teapot()), raw = q(dir / "v_8x8x8.raw");
  struct Case {
    std::string args, message;
  };
  const std::vector<Case> cases = {
      {"render " + vox + " --iso 3 --out " + q(dir / "a.png"), "--iso applies to .raw volumes (scalar data); "},
      {"render " + vox + " --tf " + q(dir / "none.json") + " --out " + q(dir / "a.png"), "--tf applies to .raw volumes"},
      {"render " + raw + " --model 2 --out " + q(dir / "a.png"), "--model applies to MagicaVoxel files (.vox); "},
      {"info " + vox + " --dims 1 2 3", "--dims applies to .raw volumes"},
      {"info " + vox + " --bits 16", "--bits applies to .raw volumes"},
      {"octree build " + raw + " --model 1 --out " + q(dir / "a.rbo"), "--model applies to MagicaVoxel files"},
      {"octree build " + vox + " --spacing 1 1 2 --out " + q(dir / "a.rbo"), "--spacing applies to .raw volumes"},
      {"view " + vox + " --iso 3 --frames 1", "--iso applies to .raw volumes"},
      {"view " + raw + " --model 1 --frames 1", "--model applies to MagicaVoxel files"},
      {"view " + vox + " --animate --model 1 --frames 1", "--model picks one model to view; --animate plays every model"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.args);
    const CommandRun r = run_headless(c.args);
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_TRUE(has(r, c.message)) << r.output;
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "a.png"));
  EXPECT_FALSE(std::filesystem::exists(dir / "a.rbo"));
  // Each kind's own options still work, and info of both kinds takes the .raw options.
  const CommandRun both = run_rubble("info " + vox + " " + raw + " --bits 8");
  EXPECT_EQ(both.exit_code, 0) << both.output;
  const CommandRun model = run_rubble("octree build " + vox + " --model 0 --out " + q(dir / "t.rbo"));
  EXPECT_EQ(model.exit_code, 0) << model.output;
  std::filesystem::remove_all(dir);
}

// ---- [raw files] ---------------------------------------------------------------------------

TEST(HostileIgnored, ASidecarWrongAboutTheCompressionIsRefused) {
  const auto dir = test::scratch_dir("ignored-sidecar");
  const auto bytes = small_volume_bytes();
  write(dir / "plain.raw", std::string(bytes.begin(), bytes.end()));
  write(dir / "plain.raw.json", R"({"dims": [8, 8, 8], "compression": "gzip"})");
  const CommandRun plain = run_rubble("info " + q(dir / "plain.raw"));
  EXPECT_EQ(plain.exit_code, 1) << plain.output;
  EXPECT_TRUE(has(plain, "plain.raw.json) says \"compression\": \"gzip\", but the file is not gzip data")) << plain.output;

  write(dir / "packed.raw", gzip_of_small_volume(dir));
  write(dir / "packed.raw.json", R"({"dims": [8, 8, 8], "compression": "none"})");
  const CommandRun packed = run_rubble("info " + q(dir / "packed.raw"));
  EXPECT_EQ(packed.exit_code, 1) << packed.output;
  EXPECT_TRUE(has(packed, "packed.raw.json) says \"compression\": \"none\", but the file is gzip data")) << packed.output;

  // A plain file named .gz is reported as what it is, not by its name.
  write(dir / "named_8x8x8.raw.gz", std::string(bytes.begin(), bytes.end()));
  const CommandRun named = run_rubble("info --json " + q(dir / "named_8x8x8.raw.gz"));
  EXPECT_EQ(named.exit_code, 0) << named.output;
  EXPECT_TRUE(has(named, "\"gzip\": false")) << named.output;
  std::filesystem::remove_all(dir);
}

TEST(HostileIgnored, AGzipStreamMustEndWithItsTrailerAndItsChecksMustHold) {
  const auto dir = test::scratch_dir("ignored-gzip");
  const std::string gz = gzip_of_small_volume(dir);
  ASSERT_GT(gz.size(), 18u);
  write(dir / "whole_8x8x8.raw.gz", gz);
  const CommandRun whole = run_rubble("info " + q(dir / "whole_8x8x8.raw.gz"));
  EXPECT_EQ(whole.exit_code, 0) << whole.output;
  EXPECT_TRUE(has(whole, "gzip-compressed")) << whole.output;

  for (const std::size_t cut : {8, 4, 1}) {
    SCOPED_TRACE(cut);
    write(dir / "cut_8x8x8.raw.gz", gz.substr(0, gz.size() - cut));
    const CommandRun r = run_rubble("info " + q(dir / "cut_8x8x8.raw.gz"));
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_TRUE(has(r, "before its 8-byte trailer")) << r.output;
  }
  std::string crc = gz;
  crc[crc.size() - 8] = static_cast<char>(crc[crc.size() - 8] ^ 0x5a);
  write(dir / "crc_8x8x8.raw.gz", crc);
  const CommandRun bad_crc = run_rubble("info " + q(dir / "crc_8x8x8.raw.gz"));
  EXPECT_EQ(bad_crc.exit_code, 1) << bad_crc.output;
  EXPECT_TRUE(has(bad_crc, "gzip data is corrupt") && has(bad_crc, "incorrect data check")) << bad_crc.output;
  std::string isize = gz;
  isize[isize.size() - 4] = static_cast<char>(isize[isize.size() - 4] ^ 0x01);
  write(dir / "isize_8x8x8.raw.gz", isize);
  const CommandRun bad_isize = run_rubble("info " + q(dir / "isize_8x8x8.raw.gz"));
  EXPECT_EQ(bad_isize.exit_code, 1) << bad_isize.output;
  EXPECT_TRUE(has(bad_isize, "incorrect length check")) << bad_isize.output;
  std::filesystem::remove_all(dir);
}

// ---- [scenes] ------------------------------------------------------------------------------

TEST(HostileIgnored, ASceneWithoutADescriptionIsListedAsSuch) {
  const auto dir = test::scratch_dir("ignored-list");
  std::filesystem::create_directories(dir / "scenes");
  write(dir / "scenes" / "plain.json", box_scene("plain", false));
  write(dir / "scenes" / "broken.json", "{\"name\": \"broken\", ");
  const CommandRun list = run_shell("RUBBLE_ASSETS=" + q(dir) + " '" RUBBLE_BINARY "' play --list-scenes 2>&1");
  EXPECT_EQ(list.exit_code, 0) << list.output;
  EXPECT_TRUE(has(list, "plain      (no description)")) << list.output;
  EXPECT_TRUE(has(list, "broken     (cannot be read: ")) << list.output;
  EXPECT_TRUE(has(list, "not valid JSON")) << list.output;
  // And it plays, its headline without an empty "()".
  const CommandRun play = run_rubble("play --no-render --frames 2 --out " + q(dir / "out") + " --scene " +
                                     q(dir / "scenes" / "plain.json"));
  EXPECT_EQ(play.exit_code, 0) << play.output;
  EXPECT_TRUE(has(play, "scene 'plain', no renderer")) << play.output;
  std::filesystem::remove_all(dir);
}

TEST(HostileIgnored, AVoxSceneInAnyCaseIsAMagicaVoxelFile) {
  const auto dir = test::scratch_dir("ignored-vox-case");
  for (const char* name : {"TEAPOT.VOX", "Teapot.Vox"}) {
    SCOPED_TRACE(name);
    std::filesystem::copy_file(teapot(), dir / name, std::filesystem::copy_options::overwrite_existing);
    const CommandRun r = run_rubble("play --no-render --frames 2 --out " + q(dir / "out") + " --scene " + q(dir / name));
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_TRUE(has(r, "every model of")) << r.output;
    EXPECT_FALSE(has(r, "not valid JSON")) << r.output;
  }
  std::filesystem::remove_all(dir);
}

TEST(HostileIgnored, TheTestDataHintComesOnlyWithAFileNotFound) {
  const auto dir = test::scratch_dir("ignored-hint");
  write(dir / "schema.json",
        R"({"name": "s", "camera": {"target": [0, 0, 0], "azimuth_deg": 0, "elevation_deg": 20, "distance_m": 4},
            "colour": 1, "objects": []})");
  const CommandRun schema = run_rubble("play --no-render --scene " + q(dir / "schema.json"));
  EXPECT_EQ(schema.exit_code, 1) << schema.output;
  EXPECT_TRUE(has(schema, "schema.json: colour: unknown key")) << schema.output;
  EXPECT_FALSE(has(schema, "RUBBLE_DATA")) << schema.output;
  EXPECT_FALSE(has(schema, "test data")) << schema.output;
  write(dir / "missing.json",
        R"({"name": "m", "camera": {"target": [0, 0, 0], "azimuth_deg": 0, "elevation_deg": 20, "distance_m": 4},
            "objects": [{"name": "t", "kind": "static", "source": {"vox": "vox/not_there.vox"}, "voxel_size_m": 0.05,
                         "position_m": [0, 0, 0]}]})");
  const CommandRun missing = run_rubble("play --no-render --scene " + q(dir / "missing.json") + " --data " + q(dir / "nodata"));
  EXPECT_EQ(missing.exit_code, 1) << missing.output;
  EXPECT_TRUE(has(missing, "'vox/not_there.vox' not found")) << missing.output;
  EXPECT_TRUE(has(missing, "nodata, which does not exist; the test data's folder is set with --data or $RUBBLE_DATA"))
      << missing.output;
  std::filesystem::remove_all(dir);
}

// ---- [replays] -----------------------------------------------------------------------------

TEST(HostileIgnored, ARecordedScenePathIsFoundFromAnyWorkingFolder) {
  const auto dir = test::scratch_dir("ignored-record");
  for (const char* sub : {"work", "replays", "elsewhere", "more"}) std::filesystem::create_directories(dir / sub);
  write(dir / "work" / "scene.json", box_scene("boxed", true));
  // Written from work/, into replays/: the header names the scene from the replay's folder.
  const CommandRun record =
      run_rubble("record --scene scene.json --out ../replays/r.jsonl --ticks 30", (dir / "work").string());
  ASSERT_EQ(record.exit_code, 0) << record.output;
  EXPECT_TRUE(has(CommandRun{0, read(dir / "replays" / "r.jsonl")}, "\"scene\":\"../work/scene.json\""))
      << read(dir / "replays" / "r.jsonl");
  const CommandRun verify =
      run_rubble("replay --no-render --verify " + q(dir / "replays" / "r.jsonl"), (dir / "elsewhere").string());
  EXPECT_EQ(verify.exit_code, 0) << verify.output;
  EXPECT_TRUE(has(verify, "verify: every check matched")) << verify.output;
  // Recorded again from another replay, into a third folder.
  const CommandRun from =
      run_rubble("record --from ../replays/r.jsonl --out ../more/r2.jsonl --ticks 30", (dir / "elsewhere").string());
  ASSERT_EQ(from.exit_code, 0) << from.output;
  EXPECT_TRUE(has(CommandRun{0, read(dir / "more" / "r2.jsonl")}, "\"scene\":\"../work/scene.json\""))
      << read(dir / "more" / "r2.jsonl");
  // play --record writes by the same rule.
  const CommandRun play = run_rubble("play --scene scene.json --no-render --frames 30 --out " + q(dir / "out") +
                                         " --record ../replays/p.jsonl",
                                     (dir / "work").string());
  ASSERT_EQ(play.exit_code, 0) << play.output;
  const CommandRun again =
      run_rubble("replay --no-render --verify " + q(dir / "replays" / "p.jsonl"), (dir / "elsewhere").string());
  EXPECT_EQ(again.exit_code, 0) << again.output;
  std::filesystem::remove_all(dir);
}

// ---- [perception] --------------------------------------------------------------------------

const char* kObserver = " --headless --simulate-observer threshold=9,slope=3,lapse=0.02 --max-trials 2";

TEST(HostileIgnored, AnObserverKeyGivenTwiceIsRefused) {
  const auto dir = test::scratch_dir("ignored-observer");
  for (const char* twice : {"threshold=1,threshold=2,slope=3,lapse=0.02", "threshold=9,slope=3,lapse=0.02,lapse=0.1",
                            "threshold=9,slope=3,lapse=0.02,seed=1,seed=2"}) {
    SCOPED_TRACE(twice);
    const CommandRun r = run_rubble("perceive --participant P01 --out " + q(dir / "s") +
                                    " --headless --simulate-observer " + twice);
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_TRUE(has(r, "--simulate-observer: '")) << r.output;
    EXPECT_TRUE(has(r, "' is given twice")) << r.output;
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "s" / "trials.csv"));
  std::filesystem::remove_all(dir);
}

TEST(HostileIgnored, ANameThatIsNotAnExperimentIsRefusedNamingTheExperiments) {
  const auto dir = test::scratch_dir("ignored-experiment");
  const CommandRun name = run_rubble("perceive --participant P01 --out " + q(dir / "a") + kObserver + " --experiment teapot");
  EXPECT_EQ(name.exit_code, 1) << name.output;
  EXPECT_TRUE(has(name, "--experiment: 'teapot' is neither an experiment file nor a shipped experiment (experiments: "
                        "refinement"))
      << name.output;
  const CommandRun scene = run_rubble("perceive --participant P01 --out " + q(dir / "b") + kObserver + " --experiment " +
                                      q(std::filesystem::path(RUBBLE_SOURCE_DIR) / "assets/scenes/teapot.json"));
  EXPECT_EQ(scene.exit_code, 1) << scene.output;
  EXPECT_TRUE(has(scene, "this is a scene file, not an experiment")) << scene.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "a" / "trials.csv"));
  EXPECT_FALSE(std::filesystem::exists(dir / "b" / "trials.csv"));
  std::filesystem::remove_all(dir);
}

TEST(HostileIgnored, AnExperimentClippingAPhysicsObjectIsRefused) {
  const auto dir = test::scratch_dir("ignored-clip");
  write(dir / "props.json",
        R"({"name": "props", "camera": {"target": [0, 0.4, 0], "azimuth_deg": 30, "elevation_deg": 20, "distance_m": 4},
            "objects": [{"name": "crate", "kind": "prop", "source": {"generator": "crate", "size": 16},
                         "voxel_size_m": 0.05, "position_m": [0, 0.5, 0]}]})");
  write(dir / "exp.json", R"({"name": "clip-a-prop", "scene": "props.json",
            "event": {"clip": {"object": "crate", "axis": "x", "percent": 30}},
            "conditions": [{"id": "c"}]})");
  const CommandRun r = run_rubble("perceive --participant P01 --out " + q(dir / "s") + kObserver + " --experiment " +
                                  q(dir / "exp.json"));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_TRUE(has(r, "exp.json: event.clip.object: \"crate\" is a physics object (a prop) in scene 'props'")) << r.output;
  EXPECT_FALSE(has(r, "frame budget")) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "s" / "trials.csv"));
  // A replay's clip of it is refused by the same rule.
  write(dir / "clip.jsonl", "{\"rubble_replay\": 1, \"scene\": \"props.json\", \"tick_hz\": 60}\n"
                            "{\"tick\": 3, \"clip\": {\"object\": \"crate\", \"axis\": \"x\", \"percent\": 30}}\n");
  const CommandRun replay = run_rubble("replay --no-render " + q(dir / "clip.jsonl"));
  EXPECT_EQ(replay.exit_code, 1) << replay.output;
  EXPECT_TRUE(has(replay, "clip.jsonl:2: clip at tick 3: \"crate\" is a physics object")) << replay.output;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace rubble
