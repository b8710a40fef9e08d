#pragma once
// What `rubble bench physics` measures, as types: the benchmark fills these, prints its tables
// from them and writes them with one to_json (the fields are listed in docs/physics.md).

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

#include "replay/optional_json.hpp"

namespace rubble::bench {

// One stability scenario under one internal rate x solver iterations.
struct PhysicsSettingRow {
  int hz = 0, iterations = 0;
  std::string scenario;
  int bodies = 0;
  double step_ms_median = 0.0, step_ms_p99 = 0.0;
  double max_penetration_m = 0.0;
  std::optional<double> stack_drift_m;  // scenarios with a resting structure only
  double energy_gain = 0.0;             // (max energy - start) / |start|
  std::uint64_t tunnels = 0;
};

// 200 active voxel bodies (the blast) at 120 Hz against the target.
struct PhysicsStepTarget {
  double step_ms_median = 0.0, step_ms_p99 = 0.0;
  double target_ms_p99 = 2.0;
};

// A pitted wall split in two by one crater.
struct PhysicsFractureRow {
  std::uint64_t voxels = 0;
  glm::ivec3 dims{0};
  std::size_t shape_boxes = 0;
  std::uint64_t voxels_removed = 0;
  std::size_t pieces = 0;
  double connectivity_ms = 0.0, shape_rebuild_ms = 0.0, carve_ms = 0.0;
};

// One way of applying the damage (local pass with incremental shapes, or the whole object).
struct PhysicsFracturePass {
  double connectivity_ms = 0.0, shape_rebuild_ms = 0.0;
  std::size_t shape_boxes_after = 0;
};

// A large object hit once, fractured both ways in the same run.
struct PhysicsLocalFractureRow {
  std::string name;  // "case" in the JSON
  bool wall = false;
  glm::ivec3 dims{0};
  std::uint64_t voxels = 0;
  double find_islands_ms = 0.0, find_detached_islands_ms = 0.0;  // connectivity alone
  std::uint64_t detached_seeds = 0, detached_visited = 0;
  PhysicsFracturePass local, whole;
  std::size_t shape_boxes = 0;
  // These three from the whole-object run, the later of the two.
  std::uint64_t voxels_removed = 0;
  std::size_t pieces = 0;
  std::uint64_t debris_voxels = 0;
};

// One of Bullet's BenchmarkDemo scenes under one setting.
struct PhysicsPeerRow {
  std::string scene;
  std::size_t bodies = 0;
  int hz = 0, iterations = 0;
  double step_ms_median = 0.0, step_ms_p99 = 0.0;
};

// Everything after the work-precision table: what --table-only leaves out.
struct PhysicsCosts {
  PhysicsStepTarget target_200_bodies_120hz;
  double shape_build_4096_ms = 0.0;  // target <= 0.5 ms
  std::vector<PhysicsFractureRow> fracture;
  std::vector<PhysicsLocalFractureRow> fracture_local;
  std::vector<PhysicsPeerRow> peers;
};

struct PhysicsBenchResult {
  double seconds_per_scenario = 0.0;
  std::uint64_t seed = 0;
  std::string bullet;  // the peer library's version
  std::vector<PhysicsSettingRow> settings;
  std::optional<PhysicsCosts> costs;  // absent with --table-only, and so are its keys
  bool interrupted = false;           // Ctrl-C / SIGTERM: the rows measured before it, no more
};

inline nlohmann::json to_json(const PhysicsBenchResult& r) {
  using nlohmann::json;
  using replay::optional_json;
  auto dims_json = [](glm::ivec3 d) { return json{d.x, d.y, d.z}; };
  json out;
  out["seconds_per_scenario"] = r.seconds_per_scenario;
  out["seed"] = r.seed;
  out["bullet"] = r.bullet;
  out["interrupted"] = r.interrupted;
  out["settings"] = json::array();
  for (const auto& s : r.settings)
    out["settings"].push_back({{"hz", s.hz}, {"iterations", s.iterations}, {"scenario", s.scenario},
                               {"bodies", s.bodies}, {"step_ms_median", s.step_ms_median},
                               {"step_ms_p99", s.step_ms_p99}, {"max_penetration_m", s.max_penetration_m},
                               {"stack_drift_m", optional_json(s.stack_drift_m)}, {"energy_gain", s.energy_gain},
                               {"tunnels", s.tunnels}});
  if (!r.costs) return out;
  const PhysicsCosts& c = *r.costs;
  out["target_200_bodies_120hz"] = {{"step_ms_median", c.target_200_bodies_120hz.step_ms_median},
                                    {"step_ms_p99", c.target_200_bodies_120hz.step_ms_p99},
                                    {"target_ms_p99", c.target_200_bodies_120hz.target_ms_p99}};
  out["shape_build_4096_ms"] = c.shape_build_4096_ms;
  out["fracture"] = json::array();
  for (const auto& f : c.fracture)
    out["fracture"].push_back({{"voxels", f.voxels}, {"dims", dims_json(f.dims)}, {"shape_boxes", f.shape_boxes},
                               {"voxels_removed", f.voxels_removed}, {"pieces", f.pieces},
                               {"connectivity_ms", f.connectivity_ms}, {"shape_rebuild_ms", f.shape_rebuild_ms},
                               {"carve_ms", f.carve_ms}});
  auto pass_json = [](const PhysicsFracturePass& p) {
    return json{{"connectivity_ms", p.connectivity_ms}, {"shape_rebuild_ms", p.shape_rebuild_ms},
                {"shape_boxes_after", p.shape_boxes_after}};
  };
  out["fracture_local"] = json::array();
  for (const auto& f : c.fracture_local)
    out["fracture_local"].push_back(
        {{"case", f.name}, {"kind", f.wall ? "wall" : "prop"}, {"dims", dims_json(f.dims)}, {"voxels", f.voxels},
         {"find_islands_ms", f.find_islands_ms}, {"find_detached_islands_ms", f.find_detached_islands_ms},
         {"detached_seeds", f.detached_seeds}, {"detached_visited", f.detached_visited},
         {"local", pass_json(f.local)}, {"whole", pass_json(f.whole)}, {"shape_boxes", f.shape_boxes},
         {"voxels_removed", f.voxels_removed}, {"pieces", f.pieces}, {"debris_voxels", f.debris_voxels}});
  out["peers"] = json::array();
  for (const auto& p : c.peers)
    out["peers"].push_back({{"scene", p.scene}, {"bodies", p.bodies}, {"hz", p.hz}, {"iterations", p.iterations},
                            {"step_ms_median", p.step_ms_median}, {"step_ms_p99", p.step_ms_p99}});
  return out;
}

}  // namespace rubble::bench
