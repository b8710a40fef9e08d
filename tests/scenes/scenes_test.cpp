// Scene files: every shipped scene loads and runs, a scene written here (a generated wall, a
// .vox prop, a .raw statue) loads as written, and every kind of bad file is refused with the
// file, the JSON path of the problem and what was expected.

#include <gtest/gtest.h>

#include <fstream>
#include <map>

#include "runtime/game.hpp"
#include "rubble/voxel/raw_io.hpp"
#include "scenes/scene_file.hpp"
#include "test_support.hpp"
#include "vox_builder.hpp"

namespace rubble::scenes {
namespace {

void write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  ASSERT_TRUE(out.good()) << path;
}

void run_frames(Scene scene, int frames) {
  runtime::GameSettings settings;
  settings.render = false;
  auto game = runtime::Game::create(std::move(scene), settings);
  ASSERT_TRUE(game.ok()) << game.error().message;
  for (int i = 0; i < frames; ++i) ASSERT_TRUE(game.value()->frame(1.0 / 60.0).ok()) << "frame " << i;
}

TEST(SceneFiles, EveryShippedSceneLoadsAndRuns60Frames) {
  const auto scenes = scene_list();
  ASSERT_GE(scenes.size(), 2u) << "no scenes found in " << default_assets_dir();
  for (const SceneInfo& info : scenes) {
    SCOPED_TRACE(info.name);
    EXPECT_FALSE(info.description.empty());
    auto scene = make_scene(info.name, test::testdata_dir());
    ASSERT_TRUE(scene.ok()) << scene.error().message;
    EXPECT_EQ(scene.value().name, info.name);
    EXPECT_FALSE(scene.value().objects.empty());
    run_frames(std::move(scene).value(), 60);
  }
}

TEST(SceneFiles, DemoKeepsItsReplay) {
  auto scene = make_scene("demo", test::testdata_dir());
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  EXPECT_EQ(scene.value().shots.size(), 63u);
  ASSERT_EQ(scene.value().blasts.size(), 1u);
  EXPECT_DOUBLE_EQ(scene.value().blasts[0].time_s, 304.0 / 60.0);
  EXPECT_FLOAT_EQ(glm::length(scene.value().shots[0].velocity), 300.0f);
  EXPECT_EQ(scene.value().objects.size(), 7u);
}

TEST(SceneFiles, CourtyardIsTheHeavyOne) {
  auto scene = make_scene("courtyard", test::testdata_dir());
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  int props = 0, biggest_side = 0;
  for (const SceneObject& o : scene.value().objects) {
    props += o.kind == ObjectKind::Prop ? 1 : 0;
    const glm::ivec3 d = o.volume.indices.dims();
    biggest_side = std::max({biggest_side, d.x, d.y, d.z});
  }
  EXPECT_GE(props, 100);
  EXPECT_GE(biggest_side, 120);
  // 50 or more shots land within one second: the most in any 1 s window of the replay.
  const auto& shots = scene.value().shots;
  std::size_t most = 0;
  for (std::size_t i = 0, j = 0; i < shots.size(); ++i) {
    while (shots[i].time_s - shots[j].time_s >= 1.0) ++j;
    most = std::max(most, i - j + 1);
  }
  EXPECT_GE(most, 50u);
}

class SceneFileTest : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::scratch_dir("scene-file");
    // A 16^3 8-bit volume: a ball of value 200 in a field of 40.
    auto v = voxel::Volume8::create(glm::ivec3(16)).value();
    for (int z = 0; z < 16; ++z)
      for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x) {
          const glm::vec3 d = glm::vec3(x, y, z) + 0.5f - 8.0f;
          v.set(x, y, z, glm::dot(d, d) <= 36.0f ? 200 : 40);
          solid_ += glm::dot(d, d) <= 36.0f ? 1 : 0;
        }
    voxel::RawFormat f;
    f.compression = voxel::Compression::None;
    ASSERT_TRUE(voxel::save_raw(dir_ / "statue.raw", voxel::ScalarVolume(std::move(v)), f, false).ok());
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  // A complete scene with `object` as its objects' third entry.
  std::string scene_with(const std::string& third) const {
    return R"({
      "name": "mine", "description": "written by a test", "duration_s": 2,
      "camera": {"target": [0, 0.5, 0], "azimuth_deg": 30, "elevation_deg": 15, "distance_m": 4},
      "objects": [
        {"name": "wall", "kind": "wall", "source": {"generator": "brick_wall", "dims": [40, 20, 4]},
         "voxel_size_m": 0.05, "position_m": [-1, 0, 0], "density_kg_m3": 1800},
        {"name": "sword", "kind": "prop", "source": {"vox": "vox/chr_sword.vox"},
         "voxel_size_m": 0.05, "position_m": [0.5, 0.01, 0.8], "yaw_deg": 20},
        )" + third + R"(
      ]
    })";
  }
  std::string statue(const std::string& dims = "[16, 16, 16]") const {
    return R"({"name": "statue", "kind": "wall", "source": {"raw": "statue.raw", "dims": )" + dims +
           R"(, "bits": 8, "iso": 100}, "voxel_size_m": 0.05, "position_m": [1, 0, -1]})";
  }
  Result<Scene> load(const std::string& text) {
    write_text(dir_ / "mine.json", text);
    return load_scene_file(dir_ / "mine.json", test::testdata_dir());
  }
  // Loading `text` fails with a message holding each of `parts`.
  void expect_refused(const std::string& text, const std::vector<std::string>& parts) {
    auto s = load(text);
    ASSERT_FALSE(s.ok()) << "accepted: " << text;
    for (const std::string& p : parts) EXPECT_NE(s.error().message.find(p), std::string::npos) << s.error().message;
  }

  std::filesystem::path dir_;
  std::size_t solid_ = 0;
};

TEST_F(SceneFileTest, AWallAVoxPropAndARawStatue) {
  auto s = load(scene_with(statue()));
  ASSERT_TRUE(s.ok()) << s.error().message;
  const Scene& scene = s.value();
  EXPECT_EQ(scene.name, "mine");
  ASSERT_EQ(scene.objects.size(), 3u);
  EXPECT_EQ(scene.objects[0].kind, ObjectKind::Wall);
  EXPECT_EQ(scene.objects[0].volume.indices.dims(), glm::ivec3(40, 20, 4));
  EXPECT_EQ(scene.objects[1].kind, ObjectKind::Prop);
  EXPECT_EQ(scene.objects[1].volume.name, "sword");
  EXPECT_DOUBLE_EQ(scene.objects[1].yaw_degrees, 20.0);
  const auto& raw = scene.objects[2].volume;
  EXPECT_EQ(raw.indices.dims(), glm::ivec3(16));
  std::size_t solid = 0;
  for (std::uint8_t i : raw.indices.data()) solid += i != 0 ? 1 : 0;
  EXPECT_EQ(solid, solid_) << "solid where the value is at least iso";
  EXPECT_NEAR(scene.camera.distance * scene.camera.radius, 4.0f, 1e-5f);
  EXPECT_TRUE(scene.shots.empty());
  run_frames(std::move(s).value(), 60);
}

TEST_F(SceneFileTest, SettingsReachTheGame) {
  std::string text = scene_with(statue());
  text.replace(text.find("\"objects\""), 9,
               R"("settings": {"octree": {"threshold": 0.2, "max_depth": 4, "build": "dedicated_thread"},
                               "physics": {"rate_hz": 120, "solver_iterations": 5}},
                  "objects")");
  auto s = load(text);
  ASSERT_TRUE(s.ok()) << s.error().message;
  const SceneSettings& st = s.value().settings;
  EXPECT_FLOAT_EQ(st.octree_threshold, 0.2f);
  EXPECT_EQ(st.octree_max_depth, 4);
  EXPECT_TRUE(st.octree_dedicated_thread);
  EXPECT_EQ(st.physics_substeps, 2);
  EXPECT_EQ(st.solver_iterations, 5);
  runtime::GameSettings gs;
  gs.render = false;
  auto game = runtime::Game::create(std::move(s).value(), gs);
  ASSERT_TRUE(game.ok()) << game.error().message;
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(game.value()->frame(1.0 / 60.0).ok());
  game.value()->finish_octrees();
  EXPECT_EQ(game.value()->octrees().threads(), 1);
  EXPECT_EQ(game.value()->world()->settings().substeps, 2);
  EXPECT_EQ(game.value()->world()->settings().solver_iterations, 5);
  std::vector<physics::BodyHandle> bodies;
  game.value()->world()->living_bodies(bodies);
  int checked = 0;
  for (physics::BodyHandle h : bodies) {
    const auto id = game.value()->object_of(h);
    if (!id) continue;
    if (auto tree = game.value()->octrees().published(*id)) {
      EXPECT_EQ(tree->depth, std::min(4, tree->max_level));
      EXPECT_FLOAT_EQ(tree->threshold, 0.2f);
      ++checked;
    }
  }
  EXPECT_EQ(checked, 3);
  // What the game loop cannot run yet is refused, not ignored.
  std::string octants = scene_with(statue());
  octants.replace(octants.find("\"objects\""), 9, R"("settings": {"octree": {"build": "octants"}}, "objects")");
  expect_refused(octants, {"settings.octree.build", "not run by the game loop yet"});
  std::string rate = scene_with(statue());
  rate.replace(rate.find("\"objects\""), 9, R"("settings": {"physics": {"rate_hz": 100}}, "objects")");
  expect_refused(rate, {"settings.physics.rate_hz", "multiple of the 60 Hz"});
}

TEST_F(SceneFileTest, BadFilesNameTheFileThePathAndWhatWasExpected) {
  const std::string file = (dir_ / "mine.json").string();
  // Not JSON at all.
  expect_refused("{\"name\": ", {file, "not valid JSON"});
  // A number JSON can write but not hold (found by fuzz_scene_file: it was an uncaught throw).
  std::string overflow = scene_with(statue());
  overflow.replace(overflow.find("\"duration_s\": 2"), 15, "\"duration_s\": 1e999");
  expect_refused(overflow, {file, "not valid JSON"});
  // Wrong type.
  std::string wrong = scene_with(statue());
  wrong.replace(wrong.find("\"duration_s\": 2"), 15, "\"duration_s\": \"long\"");
  expect_refused(wrong, {file, "duration_s", "expected a number"});
  // A missing field.
  std::string missing = scene_with(statue());
  missing.replace(missing.find("\"voxel_size_m\": 0.05, \"position_m\": [0.5"), 22, "");
  expect_refused(missing, {file, "objects[1].voxel_size_m", "missing"});
  // An unknown generator.
  std::string gen = scene_with(statue());
  gen.replace(gen.find("brick_wall"), 10, "castle");
  expect_refused(gen, {file, "objects[0].source.generator", "unknown generator \"castle\"", "brick_wall"});
  // A missing file.
  std::string vox = scene_with(statue());
  vox.replace(vox.find("vox/chr_sword.vox"), 17, "vox/nothing.vox");
  expect_refused(vox, {file, "objects[1].source.vox", "'vox/nothing.vox' not found"});
  // Dims that do not match the .raw.
  expect_refused(scene_with(statue("[16, 16, 20]")), {file, "objects[2].source.raw", "statue.raw"});
  // Dims that are not dims.
  expect_refused(scene_with(statue("[16, 16]")), {file, "objects[2].source.dims", "expected [x, y, z]"});
  // An unknown key, a bad kind, a duplicate name, a NaN-free range check.
  std::string key = scene_with(statue());
  key.replace(key.find("\"yaw_deg\": 20"), 13, "\"yaw\": 20");
  expect_refused(key, {file, "objects[1].yaw", "unknown key", "yaw_deg"});
  std::string kind = scene_with(statue());
  kind.replace(kind.find("\"kind\": \"prop\""), 14, "\"kind\": \"ghost\"");
  expect_refused(kind, {file, "objects[1].kind", "\"prop\""});
  std::string twice = scene_with(statue());
  twice.replace(twice.find("\"name\": \"sword\""), 15, "\"name\": \"wall\"");
  expect_refused(twice, {file, "objects[1].name", "names two objects"});
  std::string el = scene_with(statue());
  el.replace(el.find("\"elevation_deg\": 15"), 19, "\"elevation_deg\": 95");
  expect_refused(el, {file, "camera.elevation_deg", "[-89, 89]"});
  // A generated object too big for the scene's budget is refused before it is made.
  std::string huge = scene_with(statue());
  huge.replace(huge.find("[40, 20, 4]"), 11, "[512, 512, 512]");
  auto s = parse_scene(huge, "huge.json", {dir_, test::testdata_dir()}, {.max_voxels = 1u << 20});
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("objects[0].source.dims"), std::string::npos) << s.error().message;
}

// Two walls alike but for their anchor, each cut clean across by a blast between its bottom
// rows and its top: the one held by its bottom layer loses its top, the one hung from its top
// row keeps it; a prop dropped on
// a static block comes to rest on it, and the block never changes and is no physics body.
TEST_F(SceneFileTest, AnchorsDecideWhatFallsAndStaticObjectsNeverChange) {
  write_text(dir_ / "cut.jsonl",
             "{\"rubble_replay\": 1, \"scene\": \"cut\", \"seed\": 1, \"tick_hz\": 60, \"ticks\": 90}\n"
             "{\"tick\": 2, \"blast\": {\"at\": [-0.75, 0.4, 0.05], \"radius\": 0.35, \"impulse\": 1}}\n"
             "{\"tick\": 2, \"blast\": {\"at\": [0.75, 0.4, 0.05], \"radius\": 0.35, \"impulse\": 1}}\n"
             "{\"tick\": 3, \"blast\": {\"at\": [0, 0.2, 3.15], \"radius\": 0.3, \"impulse\": 1}}\n");
  auto s = load(R"({"name": "cut", "duration_s": 1.5, "replay": "cut.jsonl",
    "camera": {"target": [0, 0.5, 0], "azimuth_deg": 0, "elevation_deg": 10, "distance_m": 4},
    "objects": [
      {"name": "standing", "kind": "wall", "source": {"generator": "brick_wall", "dims": [10, 20, 2]},
       "voxel_size_m": 0.05, "position_m": [-1, 0, 0]},
      {"name": "hanging", "kind": "wall", "source": {"generator": "brick_wall", "dims": [10, 20, 2]},
       "voxel_size_m": 0.05, "position_m": [0.5, 0, 0], "anchored": {"min": [0, 19, 0], "max": [10, 20, 2]}},
      {"name": "block", "kind": "static", "source": {"generator": "brick_wall", "dims": [10, 8, 10]},
       "voxel_size_m": 0.05, "position_m": [-0.25, 0, 2.9]},
      {"name": "sword", "kind": "prop", "source": {"vox": "vox/chr_sword.vox"},
       "voxel_size_m": 0.02, "position_m": [-0.1, 0.8, 3.0]}
    ]})");
  ASSERT_TRUE(s.ok()) << s.error().message;
  ASSERT_EQ(s.value().objects[1].anchor, (voxel::DirtyBox{{0, 19, 0}, {10, 20, 2}}));
  EXPECT_EQ(s.value().objects[2].kind, ObjectKind::Static);
  const std::uint64_t block_version = s.value().objects[2].volume.indices.version();
  runtime::GameSettings gs;
  gs.render = false;
  gs.octree_threads = 1;
  auto game = runtime::Game::create(std::move(s).value(), gs);
  ASSERT_TRUE(game.ok()) << game.error().message;
  runtime::Game& g = *game.value();
  ASSERT_TRUE(g.has_physics());
  EXPECT_EQ(g.created().static_objects, 1u);
  EXPECT_EQ(g.created().physics_objects, 3u);
  while (!g.finished()) ASSERT_TRUE(g.frame(1.0 / 60.0).ok());
  EXPECT_EQ(g.counters().blasts, 3u);
  // What is left of each wall above the cut (y >= 15 of 20).
  physics::PhysicsWorld& w = *g.world();
  std::vector<physics::BodyHandle> bodies;
  w.living_bodies(bodies);
  std::map<std::string, std::size_t> top_voxels;
  for (const physics::BodyHandle h : bodies) {
    if (w.state(h).kind != physics::BodyKind::VoxelWall) continue;
    const voxel::Volume8& v = w.volume(h)->indices;
    std::size_t n = 0;
    for (int z = 0; z < v.dims().z; ++z)
      for (int y = 15; y < v.dims().y; ++y)
        for (int x = 0; x < v.dims().x; ++x) n += v.get(x, y, z) != 0 ? 1 : 0;
    top_voxels[w.volume(h)->name] = n;
  }
  ASSERT_EQ(top_voxels.size(), 2u);
  EXPECT_EQ(top_voxels["standing"], 0u) << "cut off from its bottom layer, the top fell";
  EXPECT_EQ(top_voxels["hanging"], 10u * 5u * 2u) << "hung from its top row, the top stays";
  // The sword lies on the block (top at 0.4 m), not on the ground: the block collides.
  bool sword_seen = false;
  for (const physics::BodyHandle h : bodies) {
    const voxel::MaterialVolume* v = w.volume(h);
    if (v == nullptr || v->name != "sword") continue;
    sword_seen = true;
    EXPECT_GT(w.state(h).position.y, 0.38) << "the sword fell through the static block";
  }
  EXPECT_TRUE(sword_seen);
  // The block took a blast and is as it was; it lives in the static store, not in physics.
  ASSERT_EQ(g.static_objects().size(), 1u);
  EXPECT_EQ(g.static_objects().object(0).volume.name, "block");
  EXPECT_EQ(g.static_objects().object(0).volume.indices.version(), block_version);
  for (const physics::BodyHandle h : bodies) {
    if (const voxel::MaterialVolume* v = w.volume(h)) {
      EXPECT_NE(v->name, "block");
    }
  }
}

TEST_F(SceneFileTest, AnchorsAndKindsAreChecked) {
  const std::string file = (dir_ / "mine.json").string();
  auto with_wall = [&](const std::string& extra) {
    std::string t = scene_with(statue());
    t.replace(t.find("\"density_kg_m3\": 1800"), 21, "\"density_kg_m3\": 1800, " + extra);
    return t;
  };
  expect_refused(with_wall(R"("anchored": false)"), {file, "objects[0].anchored", "use kind \"prop\""});
  expect_refused(with_wall(R"("anchored": "bottom")"), {file, "objects[0].anchored", "expected true"});
  expect_refused(with_wall(R"("anchored": {"min": [0, 0, 0], "max": [40, 0, 4]})"),
                 {file, "objects[0].anchored", "empty"});
  expect_refused(with_wall(R"("anchored": {"min": [0, 0.5, 0], "max": [40, 1, 4]})"),
                 {file, "objects[0].anchored", "whole numbers"});
  expect_refused(with_wall(R"("anchored": {"min": [50, 0, 0], "max": [60, 1, 4]})"),
                 {file, "objects[0].anchored", "outside the object's 40x20x4 voxels"});
  expect_refused(with_wall(R"("anchored": {"min": [0, 0, 0]})"), {file, "objects[0].anchored.max", "missing"});
  std::string prop = scene_with(statue());
  prop.replace(prop.find("\"yaw_deg\": 20"), 13, "\"yaw_deg\": 20, \"anchored\": true");
  expect_refused(prop, {file, "objects[1].anchored", "only walls are anchored"});
  auto ok = load(with_wall(R"("anchored": true)"));
  ASSERT_TRUE(ok.ok()) << ok.error().message;
  EXPECT_TRUE(ok.value().objects[0].anchor.empty()) << "true: the bottom layer, as without the key";
}

TEST(SceneFiles, TheReadmeExampleLoadsAsWritten) {
  // The README's example scene, taken from the README itself, with a replay beside it.
  std::ifstream in(std::filesystem::path(RUBBLE_SOURCE_DIR) / "README.md");
  const std::string readme((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto section = readme.find("## Scene files");
  ASSERT_NE(section, std::string::npos);
  const auto begin = readme.find("```json\n", section);
  const auto end = readme.find("```", begin + 8);
  ASSERT_NE(begin, std::string::npos);
  const auto dir = test::scratch_dir("readme-scene");
  write_text(dir / "backyard.json", readme.substr(begin + 8, end - begin - 8));
  write_text(dir / "backyard.jsonl",
             "{\"rubble_replay\": 1, \"scene\": \"backyard\", \"seed\": 1, \"tick_hz\": 60, \"ticks\": 240}\n"
             "{\"tick\": 30, \"fire\": {\"from\": [0, 1.5, 6], \"to\": [0, 0.8, 0], \"speed\": 300}}\n"
             "{\"tick\": 120, \"blast\": {\"at\": [0, 0.5, 0], \"radius\": 0.6, \"impulse\": 400}}\n");
  auto scene = load_scene_file(dir / "backyard.json", test::testdata_dir());
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  ASSERT_EQ(scene.value().objects.size(), 4u);
  EXPECT_EQ(scene.value().objects[0].anchor, (voxel::DirtyBox{{0, 0, 0}, {60, 1, 6}}));
  EXPECT_EQ(scene.value().objects[3].kind, ObjectKind::Static);
  EXPECT_EQ(scene.value().shots.size(), 1u);
  EXPECT_EQ(scene.value().blasts.size(), 1u);
  std::filesystem::remove_all(dir);
}

// A version-200 file: model 0 (2x2x2, standing on the ground), model 1 (4x2x1, turned 90
// degrees about .vox's up axis and lifted), and model 0 again on a hidden layer.
std::vector<std::uint8_t> vox_scene_file() {
  using test::VoxBuilder;
  auto trn = [](int id, int child, int layer, const std::string& t, const std::string& r) {
    std::vector<std::uint8_t> c = VoxBuilder::ints({id, 0});  // id, no node attributes
    for (int v : {child, -1, layer, 1}) VoxBuilder::append_int(c, v);
    VoxBuilder::append_int(c, r.empty() ? 1 : 2);
    VoxBuilder::append_string(c, "_t");
    VoxBuilder::append_string(c, t);
    if (!r.empty()) {
      VoxBuilder::append_string(c, "_r");
      VoxBuilder::append_string(c, r);
    }
    return c;
  };
  std::vector<std::uint8_t> layer1 = VoxBuilder::ints({1, 1});
  VoxBuilder::append_string(layer1, "_hidden");
  VoxBuilder::append_string(layer1, "1");
  VoxBuilder::append_int(layer1, -1);
  return VoxBuilder()
      .size(2, 2, 2).xyzi({{0, 0, 0, 1}, {1, 1, 1, 2}})
      .size(4, 2, 1).xyzi({{0, 0, 0, 3}, {3, 1, 0, 3}, {2, 0, 0, 4}})
      .chunk("nTRN", trn(0, 1, -1, "0 0 0", ""))
      .chunk("nGRP", VoxBuilder::ints({1, 0, 3, 2, 4, 6}))
      .chunk("nTRN", trn(2, 3, 0, "0 0 1", ""))
      .chunk("nSHP", VoxBuilder::ints({3, 0, 1, 0, 0}))
      .chunk("nTRN", trn(4, 5, 0, "10 0 20", "17"))
      .chunk("nSHP", VoxBuilder::ints({5, 0, 1, 1, 0}))
      .chunk("nTRN", trn(6, 7, 1, "-8 0 1", ""))
      .chunk("nSHP", VoxBuilder::ints({7, 0, 1, 0, 0}))
      .chunk("LAYR", VoxBuilder::ints({0, 0, -1}))
      .chunk("LAYR", layer1)
      .build(200);
}

TEST(SceneFiles, AMagicaVoxelSceneImportsWhole) {
  const auto dir = test::scratch_dir("vox-scene");
  const auto bytes = vox_scene_file();
  {
    std::ofstream out(dir / "yard.vox", std::ios::binary);
    out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  }
  // Played directly: two objects (the third is on a hidden layer), the one on the ground a wall.
  auto played = make_scene((dir / "yard.vox").string(), test::testdata_dir());
  ASSERT_TRUE(played.ok()) << played.error().message;
  ASSERT_EQ(played.value().objects.size(), 2u);
  const SceneObject& ground = played.value().objects[0];
  const SceneObject& lifted = played.value().objects[1];
  EXPECT_EQ(ground.kind, ObjectKind::Wall);
  EXPECT_EQ(lifted.kind, ObjectKind::Prop);
  EXPECT_EQ(ground.volume.indices.dims(), glm::ivec3(2));
  EXPECT_EQ(lifted.volume.indices.dims(), glm::ivec3(2, 1, 4)) << "turned 90 degrees about the up axis";
  std::size_t solid = 0;
  for (std::uint8_t v : lifted.volume.indices.data()) solid += v != 0 ? 1 : 0;
  EXPECT_EQ(solid, 3u);
  EXPECT_NEAR(ground.position.y, 0.0, 1e-9) << "on the ground";
  EXPECT_NEAR(lifted.position.y - ground.position.y, 20 * 0.05, 1e-6) << "its low voxel 20 up, the ground one at 0";
  run_frames(std::move(played).value(), 30);
  // In a scene file, as one object of several models, with the file's kind.
  write_text(dir / "s.json", R"({"name": "s", "camera": {"target": [0, 0, 0], "azimuth_deg": 0, "elevation_deg": 10,
    "distance_m": 3}, "objects": [{"name": "yard", "kind": "wall", "source": {"vox_scene": "yard.vox"},
    "voxel_size_m": 0.1, "position_m": [1, 0, 2]}]})");
  auto scene = load_scene_file(dir / "s.json", test::testdata_dir());
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  ASSERT_EQ(scene.value().objects.size(), 2u);
  EXPECT_EQ(scene.value().objects[1].kind, ObjectKind::Wall);
  EXPECT_NE(scene.value().objects[0].volume.name.find("yard/"), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(Replay, BadLinesNameTheirLineNumber) {
  Scene scene;
  const std::string header = "{\"rubble_replay\": 1, \"scene\": \"x\", \"seed\": 1, \"tick_hz\": 60, \"ticks\": 100}\n";
  ASSERT_TRUE(parse_replay(header + "{\"tick\": 3, \"blast\": {\"at\": [0, 1, 0], \"radius\": 0.5}}\n", "r.jsonl", scene).ok());
  ASSERT_EQ(scene.blasts.size(), 1u);
  EXPECT_DOUBLE_EQ(scene.blasts[0].time_s, 3.0 / 60.0);
  auto out_of_order = parse_replay(header + "{\"tick\": 5, \"blast\": {\"at\": [0, 1, 0], \"radius\": 0.5}}\n\n"
                                            "{\"tick\": 4, \"blast\": {\"at\": [0, 1, 0], \"radius\": 0.5}}\n",
                                   "r.jsonl", scene);
  ASSERT_FALSE(out_of_order.ok());
  EXPECT_NE(out_of_order.error().message.find("r.jsonl:4: tick: events must be in tick order"), std::string::npos)
      << out_of_order.error().message;
  auto same_point = parse_replay(header + "{\"tick\": 1, \"fire\": {\"from\": [0, 1, 0], \"to\": [0, 1, 0], \"speed\": 300}}\n",
                                 "r.jsonl", scene);
  ASSERT_FALSE(same_point.ok());
  EXPECT_NE(same_point.error().message.find("r.jsonl:2: fire.to"), std::string::npos) << same_point.error().message;
  auto no_header = parse_replay("{\"tick\": 1, \"blast\": {\"at\": [0, 1, 0], \"radius\": 0.5}}\n", "r.jsonl", scene);
  ASSERT_FALSE(no_header.ok());
  EXPECT_NE(no_header.error().message.find("r.jsonl:1: (header): the first line must be the header"), std::string::npos) << no_header.error().message;
  auto unknown = parse_replay(header + "{\"tick\": 1, \"teleport\": {}}\n", "r.jsonl", scene);
  ASSERT_FALSE(unknown.ok());
  EXPECT_NE(unknown.error().message.find("r.jsonl:2: (event): expected one of fire, blast, carve, clip, camera, check"),
            std::string::npos)
      << unknown.error().message;
  EXPECT_EQ(scene.blasts.size(), 1u) << "a refused replay leaves the scene as it was";
  // The other kinds: each field checked where it is read.
  const auto refused = [&](const std::string& line, const std::string& part) {
    auto r = parse_replay(header + line + "\n", "r.jsonl", scene);
    ASSERT_FALSE(r.ok()) << line;
    EXPECT_NE(r.error().message.find(part), std::string::npos) << r.error().message;
  };
  refused(R"({"tick": 1, "carve": {"at": [0, 1, 0]}})", "r.jsonl:2: carve.radius: missing");
  refused(R"({"tick": 1, "clip": {"object": "x", "axis": "w", "percent": 10}})", "clip.axis: expected \"x\", \"y\" or \"z\"");
  refused(R"({"tick": 1, "clip": {"object": "x", "axis": "x", "percent": 140}})", "clip.percent: expected a number in [0, 100]");
  refused(R"({"tick": 1, "clip": {"object": "ghost", "axis": "x", "percent": 10}})", "no object named \"ghost\"");
  refused(R"({"tick": 1, "camera": {"target": [0, 0, 0], "azimuth_deg": 0, "elevation_deg": 95, "distance_m": 2}})",
          "camera.elevation_deg");
  refused(R"({"tick": 1, "check": {"state": "xyz", "physics": "0", "volumes": "0", "octrees": "0"}})",
          "check.state: expected a hash of 1 to 16 hex digits");
  refused(R"({"tick": 1, "fire": {"from": [0, 0, 0], "to": [1, 0, 0], "speed": 3}, "blast": {}})",
          "expected {\"tick\": N, KIND: {...}} with one of");
  EXPECT_EQ(scene.blasts.size(), 1u);
}

}  // namespace
}  // namespace rubble::scenes
