#include "scenes/replay_file.hpp"

#include <algorithm>
#include <charconv>
#include <cstdlib>
#include <cmath>
#include <cstdio>
#include <vector>

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "rubble/core/file.hpp"
#include "scenes/scene_file.hpp"

namespace rubble::scenes {
namespace {

using json = nlohmann::ordered_json;

json vec(glm::dvec3 v) { return json::array({v.x, v.y, v.z}); }

// A float as the shortest decimal that reads back as the same float (0.3f is written 0.3, not
// 0.30000001192092896).
double shortest(float f) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf - 1, f);
  *r.ptr = '\0';
  return std::strtod(buf, nullptr);
}
json vec(glm::vec3 v) { return json::array({shortest(v.x), shortest(v.y), shortest(v.z)}); }

}  // namespace

std::string hash_hex(std::uint64_t h) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

Result<Scene> load_replay_scene(const std::filesystem::path& replay, const std::filesystem::path& data_dir) {
  RUBBLE_TRY(const auto bytes, read_file_bytes(replay, 64u << 20));
  const std::string_view text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  Scene probe;  // the header alone first: it names the scene
  const std::size_t first_end = text.find('\n');
  RUBBLE_TRY_VOID(parse_replay(text.substr(0, first_end), replay.string(), probe));
  std::string name = probe.replay.scene;
  if (name.empty()) return make_error(replay.string(), ":1: scene: missing: the header must name the scene it plays");
  name = replay_scene_as_opened(name, replay);
  auto scene = make_scene(name, data_dir);
  if (!scene) return make_error(replay.string(), ": its scene: ", scene.error().message);
  RUBBLE_TRY_VOID(parse_replay(text, replay.string(), scene.value()));
  return scene;
}

std::string replay_scene_as_opened(const std::string& scene, const std::filesystem::path& replay) {
  if (!names_scene_file(scene) || std::filesystem::path(scene).is_absolute()) return scene;
  // Not normalised by hand: "link/.." must go where the kernel takes it (through the link), as
  // replay_scene_as_written measured it between the real folders.
  return (replay.parent_path() / scene).string();
}

std::string replay_scene_as_written(const std::string& scene, const std::filesystem::path& replay) {
  if (!names_scene_file(scene) || std::filesystem::path(scene).is_absolute()) return scene;
  std::error_code ec;
  const std::filesystem::path file = std::filesystem::weakly_canonical(std::filesystem::absolute(scene, ec), ec);
  const std::filesystem::path dir =
      std::filesystem::weakly_canonical(std::filesystem::absolute(replay, ec).parent_path(), ec);
  std::string relative = file.lexically_relative(dir).string();
  if (ec || relative.empty()) return file.string();
  // "scenes/x" (a file without an extension) seen from scenes/ must stay a path, not a name.
  if (!names_scene_file(relative)) relative = "./" + relative;
  return relative;
}

std::string replay_text(const ReplayHeader& h, const Scene& e) {
  json head{{"rubble_replay", 1}, {"scene", h.scene}, {"seed", h.seed}, {"tick_hz", h.tick_hz}, {"ticks", h.ticks}};
  if (!h.build.empty()) head["build"] = h.build;
  if (!h.scene_hash.empty()) head["scene_hash"] = h.scene_hash;
  if (!h.strategy.empty()) head["strategy"] = h.strategy;
  if (h.octree_budget > 0) head["octree_budget"] = h.octree_budget;
  struct Line {
    std::int64_t tick;
    int order;  // events before checks in a tick, each kind in its own order
    std::size_t index;
    json value;
  };
  std::vector<Line> lines;
  const auto tick_of = [&](double t) { return static_cast<std::int64_t>(std::llround(t * h.tick_hz)); };
  for (std::size_t i = 0; i < e.shots.size(); ++i) {
    const ScriptedShot& s = e.shots[i];
    // A shot read from a replay keeps its numbers; one the player fired is aimed 1 m ahead.
    const bool named = s.speed > 0.0;
    const double speed = named ? s.speed : glm::length(glm::dvec3(s.velocity));
    const glm::dvec3 to = named ? s.to : s.from + glm::dvec3(s.velocity) / std::max(speed, 1e-9);
    lines.push_back({tick_of(s.time_s), 0, i,
                     {{"tick", tick_of(s.time_s)}, {"fire", {{"from", vec(s.from)}, {"to", vec(to)}, {"speed", speed}}}}});
  }
  for (std::size_t i = 0; i < e.blasts.size(); ++i) {
    const ScriptedBlast& b = e.blasts[i];
    lines.push_back({tick_of(b.time_s), 1, i,
                     {{"tick", tick_of(b.time_s)}, {"blast", {{"at", vec(b.point)}, {"radius", shortest(b.radius)}, {"impulse", shortest(b.impulse)}}}}});
  }
  for (std::size_t i = 0; i < e.carves.size(); ++i) {
    const ScriptedCarve& c = e.carves[i];
    lines.push_back({tick_of(c.time_s), 2, i, {{"tick", tick_of(c.time_s)}, {"carve", {{"at", vec(c.point)}, {"radius", shortest(c.radius)}}}}});
  }
  for (std::size_t i = 0; i < e.clips.size(); ++i) {
    const ScriptedClip& c = e.clips[i];
    const std::string axis(1, static_cast<char>('x' + c.axis));
    lines.push_back({tick_of(c.time_s), 3, i,
                     {{"tick", tick_of(c.time_s)}, {"clip", {{"object", c.object}, {"axis", axis}, {"percent", shortest(c.percent)}}}}});
  }
  for (std::size_t i = 0; i < e.camera_moves.size(); ++i) {
    const SceneCamera& c = e.camera_moves[i].camera;
    lines.push_back({tick_of(e.camera_moves[i].time_s), 4, i,
                     {{"tick", tick_of(e.camera_moves[i].time_s)},
                      {"camera", {{"target", vec(c.target)}, {"azimuth_deg", shortest(c.azimuth_degrees)},
                                  {"elevation_deg", shortest(c.elevation_degrees)}, {"radius_m", shortest(c.radius)},
                                  {"distance_m", shortest(c.distance * c.radius)}}}}});
  }
  for (std::size_t i = 0; i < e.checks.size(); ++i) {
    const ReplayCheck& c = e.checks[i];
    lines.push_back({c.tick, 5, i,
                     {{"tick", c.tick},
                      {"check", {{"state", hash_hex(c.state)}, {"physics", hash_hex(c.physics)}, {"volumes", hash_hex(c.volumes)},
                                 {"octrees", hash_hex(c.octrees)}}}}});
  }
  std::stable_sort(lines.begin(), lines.end(), [](const Line& a, const Line& b) {
    return a.tick != b.tick ? a.tick < b.tick : a.order != b.order ? a.order < b.order : a.index < b.index;
  });
  std::string out = head.dump() + "\n";
  for (const Line& l : lines) out += l.value.dump() + "\n";
  return out;
}

}  // namespace rubble::scenes
