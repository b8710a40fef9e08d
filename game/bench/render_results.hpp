#pragma once
// What `rubble bench render` measures, as types: the benchmark fills these, prints its table
// from them and writes them with one to_json (the fields are listed in docs/render.md).

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <nlohmann/json.hpp>

#include "replay/optional_json.hpp"

namespace rubble::bench {

// Mean ray-marching steps per ray that entered a box, per renderer.
struct RenderStepsPerRay {
  double octree = 0.0, bruteforce = 0.0;
  std::optional<double> cpu;    // as cpu_ms
  std::optional<double> surface;  // as surface_ms (summed over a pixel's hull fragments)
};

// Draw time per step (ns): the draw's time over all its rays' steps, so it includes the fixed
// costs of a draw (clear, fence, shading the hit); comparable between traversals of one case.
struct RenderNsPerStep {
  double octree = 0.0, bruteforce = 0.0;
};

// One case: its frames drawn by each renderer, the times and steps averaged over the frames.
struct RenderCaseRow {
  std::string name, mode;
  int width = 0, height = 0;
  std::size_t objects = 0;
  std::optional<double> step_voxels;  // sample spacing: volume and iso cases only (solid ignores it)
  double octree_ms = 0.0, bruteforce_ms = 0.0;
  std::optional<double> cpu_ms;  // solid cases without --no-cpu
  double speedup = 0.0;          // bruteforce_ms / octree_ms
  double image_rmse = 0.0;       // octree against brute-force frames
  // Solid cases: the octree caster with rays that start at the surface (RenderSettings::
  // surface_boxes on; octree_ms is the proxy-box caster, the default), its speed against the
  // proxy-box caster (octree_ms / surface_ms) and its RMSE against brute force.
  std::optional<double> surface_ms, surface_vs_proxy, surface_rmse;
  // Solid cases: the first octree caster (Traversal::OctreeV1, frozen at the start of the
  // ray-casting work), the octree caster's speed against it (v1_ms / octree_ms) and its RMSE
  // against brute force.
  std::optional<double> v1_ms, vs_v1, v1_rmse;
  RenderStepsPerRay steps_per_ray;
  RenderNsPerStep ns_per_step;
};

struct RenderBenchResult {
  std::string renderer, gl_version;
  std::string timing_method, cpu_timing_method;  // how GPU and CPU times were taken
  int width = 0, height = 0, frames = 0;  // the first size
  std::vector<glm::ivec2> sizes;           // every case is drawn at each
  std::vector<RenderCaseRow> cases;
  bool interrupted = false;  // Ctrl-C / SIGTERM: the cases drawn before it, no more
};

inline nlohmann::json to_json(const RenderBenchResult& r) {
  using nlohmann::json;
  using replay::optional_json;
  json out;
  out["renderer"] = r.renderer;
  out["gl_version"] = r.gl_version;
  out["interrupted"] = r.interrupted;
  out["timing_method"] = r.timing_method;
  out["cpu_timing_method"] = r.cpu_timing_method;
  out["width"] = r.width;
  out["height"] = r.height;
  out["frames"] = r.frames;
  out["sizes"] = json::array();
  for (const glm::ivec2& s : r.sizes) out["sizes"].push_back({s.x, s.y});
  out["cases"] = json::array();
  for (const auto& c : r.cases)
    out["cases"].push_back({{"name", c.name}, {"mode", c.mode}, {"width", c.width}, {"height", c.height},
                            {"objects", c.objects}, {"step_voxels", optional_json(c.step_voxels)},
                            {"octree_ms", c.octree_ms}, {"bruteforce_ms", c.bruteforce_ms},
                            {"cpu_ms", optional_json(c.cpu_ms)}, {"speedup", c.speedup},
                            {"image_rmse", c.image_rmse},
                            {"surface_ms", optional_json(c.surface_ms)},
                            {"surface_vs_proxy", optional_json(c.surface_vs_proxy)},
                            {"surface_rmse", optional_json(c.surface_rmse)},
                            {"v1_ms", optional_json(c.v1_ms)}, {"vs_v1", optional_json(c.vs_v1)},
                            {"v1_rmse", optional_json(c.v1_rmse)},
                            {"steps_per_ray", {{"octree", c.steps_per_ray.octree},
                                               {"bruteforce", c.steps_per_ray.bruteforce},
                                               {"cpu", optional_json(c.steps_per_ray.cpu)},
                                               {"surface", optional_json(c.steps_per_ray.surface)}}},
                            {"ns_per_step", {{"octree", c.ns_per_step.octree},
                                             {"bruteforce", c.ns_per_step.bruteforce}}}});
  return out;
}

}  // namespace rubble::bench
