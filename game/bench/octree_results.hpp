#pragma once
// What `rubble bench octree` measures, as types: the benchmark fills these, prints its tables
// from them and writes them with one to_json each (the fields are listed in docs/octree.md).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

#include "replay/optional_json.hpp"

namespace rubble::bench {

// The rubble-gpu row's own fields (bench_octree_gpu.hpp): the GL renderer it ran on, both
// timings (median_ms is the fenced wall time) and whether the tree read back is the CPU's.
struct OctreeGpuBuild {
  std::string renderer;
  bool software = false;        // llvmpipe and the like: the "GPU" work ran on the CPU cores
  double wall_ms = 0.0;         // glFinish-fenced wall time
  double timer_query_ms = 0.0;  // GL_TIME_ELAPSED (not trustworthy on llvmpipe)
  int dispatches = 0;
  bool identical = false;       // nodes, bricks, level_begin and root flags equal the CPU build's
  // A crater of radius 8 at the volume's centre: the texture's box sent (not timed), then
  // GpuOctreeBuilder::update (base cells and pyramid of the box, every level re-emitted),
  // glFinish-fenced wall time; identical to build_octree of the carved volume.
  double crater8_update_ms = 0.0;
  bool crater8_identical = false;
};

struct OctreeBuilderRow {
  std::string name;
  int threads = 1;
  int depth = 0;
  double median_ms = 0.0;
  std::size_t nodes = 0;  // rubble: nodes + bricks; VDB: active voxels
  std::size_t bytes = 0;
  std::optional<double> bytes_per_voxel;  // rubble only
  std::optional<std::size_t> bricks;      // rubble only
  // The volume's read pass (evicted from cache first) over this build's time: 1.0 = the build
  // costs one read of the volume from memory.
  double bandwidth_fraction = 0.0;
  // rubble only: the same build with the volume evicted from cache before each repeat (the
  // other rows repeat back to back, so a volume that fits the cache is read from it).
  std::optional<double> cold_median_ms, cold_bandwidth_fraction;
};

struct OctreeRuleRow {
  std::string rule;
  double median_ms = 0.0;
  std::size_t nodes = 0, bytes = 0;
  std::uint64_t misclassified_voxels = 0;
  double misclassified_fraction = 0.0;
};

struct OctreeDepthRow {
  int depth = 0;
  double ms = 0.0;
  std::size_t nodes = 0;
  double alpha_mae = 0.0, misclassified_fraction = 0.0;
  double seed_dfs_ms = 0.0;
  std::size_t seed_nodes = 0;
};

struct OctreeCraterRow {
  double radius = 0.0;
  double update_ms = 0.0, pyramid_update_ms = 0.0, emit_ms = 0.0, full_rebuild_ms = 0.0;
  bool identical = false;
  // Nodes and bricks the in-place edit changes (emit_ms is the edit), and the bytes the game's
  // GPU update sends: the edit's written ranges (OctreeEdit), runs closer than 32 merged.
  std::size_t nodes_written = 0, upload_bytes = 0;
};

struct OctreeProgressiveRow {
  std::string mode;
  std::optional<int> threads;
  std::optional<double> budget_ms;  // main thread only
  double first_level_ms = 0.0, full_ms = 0.0;
  std::optional<double> work_ms;
  std::optional<std::size_t> frames;
  std::optional<double> p99_overrun_ms, max_overrun_ms;  // main thread only
};

struct OctreeRotationRow {
  double angle_deg = 0.0, rotate_ms = 0.0, rebuild_ms = 0.0, gap_fraction = 0.0, overlap_fraction = 0.0;
  std::size_t leaves = 0;
};

struct OctreeVolumeResult {
  std::string name;
  glm::ivec3 dims{0};
  double nonempty_fraction = 0.0;
  // This machine's read bandwidth, measured in the same run: one pass, 8 bytes at a time, over
  // a buffer of the volume's size, evicted from cache first (and again with it warm).
  std::size_t volume_bytes = 0;
  double read_pass_ms = 0.0, read_pass_warm_ms = 0.0, bandwidth_gbs = 0.0;
  std::vector<OctreeBuilderRow> builders;
  std::optional<OctreeGpuBuild> gpu;  // the rubble-gpu row's details (bench_octree_gpu.hpp)
  std::vector<OctreeRuleRow> rules;
  double exact_over_study_ms = 0.0;
  std::vector<OctreeDepthRow> per_depth;
  std::vector<OctreeCraterRow> crater;
  std::vector<OctreeProgressiveRow> progressive;
  std::vector<OctreeRotationRow> rotation;

  // The builder row of this name (the benchmark always has the seed, rubble and VDB rows).
  const OctreeBuilderRow* builder(const std::string& n) const {
    for (const auto& b : builders)
      if (b.name == n) return &b;
    return nullptr;
  }
};

inline nlohmann::json to_json(const OctreeVolumeResult& v) {
  using nlohmann::json;
  using replay::optional_json;
  json out;
  out["name"] = v.name;
  out["dims"] = {v.dims.x, v.dims.y, v.dims.z};
  out["nonempty_fraction"] = v.nonempty_fraction;
  out["volume_bytes"] = v.volume_bytes;
  out["read_pass_ms"] = v.read_pass_ms;
  out["read_pass_warm_ms"] = v.read_pass_warm_ms;
  out["bandwidth_gbs"] = v.bandwidth_gbs;
  out["builders"] = json::array();
  for (const auto& b : v.builders) {
    json row{{"name", b.name}, {"threads", b.threads}, {"depth", b.depth}, {"median_ms", b.median_ms},
             {"nodes", b.nodes}, {"bytes", b.bytes}, {"bandwidth_fraction", b.bandwidth_fraction}};
    if (b.cold_median_ms) row["cold_median_ms"] = *b.cold_median_ms;
    if (b.cold_bandwidth_fraction) row["cold_bandwidth_fraction"] = *b.cold_bandwidth_fraction;
    if (b.bytes_per_voxel) row["bytes_per_voxel"] = *b.bytes_per_voxel;
    if (b.bricks) row["bricks"] = *b.bricks;
    if (b.name == "rubble-gpu" && v.gpu)
      row["gpu"] = {{"method", "compute shaders; median_ms = glFinish-fenced wall time"},
                    {"renderer", v.gpu->renderer}, {"software", v.gpu->software}, {"wall_ms", v.gpu->wall_ms},
                    {"timer_query_ms", v.gpu->timer_query_ms}, {"dispatches", v.gpu->dispatches},
                    {"identical", v.gpu->identical}, {"crater8_update_ms", v.gpu->crater8_update_ms},
                    {"crater8_identical", v.gpu->crater8_identical}};
    out["builders"].push_back(row);
  }
  out["rules"] = json::array();
  for (const auto& r : v.rules)
    out["rules"].push_back({{"rule", r.rule}, {"median_ms", r.median_ms}, {"nodes", r.nodes}, {"bytes", r.bytes},
                            {"misclassified_voxels", r.misclassified_voxels},
                            {"misclassified_fraction", r.misclassified_fraction}});
  out["exact_over_study_ms"] = v.exact_over_study_ms;
  out["per_depth"] = json::array();
  for (const auto& d : v.per_depth)
    out["per_depth"].push_back({{"depth", d.depth}, {"ms", d.ms}, {"nodes", d.nodes}, {"alpha_mae", d.alpha_mae},
                                {"misclassified_fraction", d.misclassified_fraction}, {"seed_dfs_ms", d.seed_dfs_ms},
                                {"seed_nodes", d.seed_nodes}});
  out["crater"] = json::array();
  for (const auto& c : v.crater)
    out["crater"].push_back({{"radius", c.radius}, {"update_ms", c.update_ms}, {"pyramid_update_ms", c.pyramid_update_ms},
                             {"emit_ms", c.emit_ms}, {"full_rebuild_ms", c.full_rebuild_ms}, {"identical", c.identical},
                             {"nodes_written", c.nodes_written}, {"upload_bytes", c.upload_bytes}});
  out["progressive"] = json::array();
  for (const auto& p : v.progressive) {
    json row{{"mode", p.mode}, {"budget_ms", optional_json(p.budget_ms)}, {"first_level_ms", p.first_level_ms},
             {"full_ms", p.full_ms}, {"p99_overrun_ms", optional_json(p.p99_overrun_ms)},
             {"max_overrun_ms", optional_json(p.max_overrun_ms)}};
    if (p.threads) row["threads"] = *p.threads;
    if (p.work_ms) row["work_ms"] = *p.work_ms;
    if (p.frames) row["frames"] = *p.frames;
    out["progressive"].push_back(row);
  }
  out["rotation"] = json::array();
  for (const auto& r : v.rotation)
    out["rotation"].push_back({{"angle_deg", r.angle_deg}, {"rotate_ms", r.rotate_ms}, {"rebuild_ms", r.rebuild_ms},
                               {"gap_fraction", r.gap_fraction}, {"overlap_fraction", r.overlap_fraction},
                               {"leaves", r.leaves}});
  return out;
}

}  // namespace rubble::bench
