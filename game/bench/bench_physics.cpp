#include "bench/bench_physics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <glm/geometric.hpp>

#include "bench/benchmarks.hpp"
#include "rubble/core/log.hpp"
#include "rubble/core/stats.hpp"
#include "cli/interrupt.hpp"
#include "runtime/json_file.hpp"
#include "cli/options.hpp"
#include "bench/physics_results.hpp"
#include "rubble/core/clock.hpp"
#include "rubble/physics/islands.hpp"
#include "rubble/physics/scenarios.hpp"
#include "rubble/voxel/dense_volume.hpp"
#include "rubble/voxel/edits.hpp"

namespace rubble::bench {
namespace {

using namespace rubble::physics;

struct BenchOptions {
  std::string json_path;
  double seconds = 2.0;      // simulated time per scenario and setting
  std::uint64_t seed = 1;
  bool quick = false;        // 60/240 Hz x 10 iterations only
  std::vector<int> rates{60, 120, 240, 480};
  std::vector<int> iterations{5, 10, 20};
  std::vector<std::string> scenarios{"crate_stack", "box_pyramid", "heavy_on_light", "blast"};
  bool table_only = false;   // skip targets, fracture and peers
};

// One row of the table but its setting (hz, iterations), which the caller fills in.
PhysicsSettingRow run_scenario(const NamedScenario& scenario, const WorldSettings& base, const BenchOptions& opt) {
  WorldSettings s = base;
  s.sleeping = !scenario.resting;  // stacks are judged awake, as in the suite
  PhysicsWorld world(s);
  world.add_ground_plane(0.0);
  Rng rng(opt.seed);
  const SceneBodies scene = scenario.build(world, rng);
  PhysicsSettingRow m;
  m.scenario = scenario.name;
  m.bodies = static_cast<int>(scene.bodies.size());
  const double e0 = world.total_energy();
  double e_max = e0;
  std::vector<double> ms;
  const int steps = std::max(1, static_cast<int>(std::lround(opt.seconds / s.step_seconds)));
  ms.reserve(static_cast<std::size_t>(steps));
  for (int i = 0; i < steps; ++i) {
    const std::int64_t t0 = now_ns();
    world.step();
    ms.push_back(ns_to_ms(now_ns() - t0));
    e_max = std::max(e_max, world.total_energy());
  }
  m.step_ms_median = percentile(ms, 50);
  m.step_ms_p99 = percentile(ms, 99);
  m.max_penetration_m = world.counters().max_penetration_ever_m;
  m.energy_gain = (e_max - e0) / std::max(1e-9, std::abs(e0));
  m.tunnels = world.counters().tunnelling_events;
  if (scenario.resting) {
    if (scenario.drift_of_top) {  // the top crate
      const glm::dvec3 d = world.state(scene.bodies.back()).position - scene.start.back();
      m.stack_drift_m = glm::length(d);
    } else {
      m.stack_drift_m = measure_drift(world, scene).max_move;
    }
  }
  return m;
}

// Steps `world` `steps` times and returns per-step milliseconds.
std::vector<double> time_steps(PhysicsWorld& world, int steps) {
  std::vector<double> ms;
  ms.reserve(static_cast<std::size_t>(steps));
  for (int i = 0; i < steps; ++i) {
    const std::int64_t t0 = now_ns();
    world.step();
    ms.push_back(ns_to_ms(now_ns() - t0));
  }
  return ms;
}

// A wall of `dims` voxels (5 cm) pitted by craters so its shape has many boxes, then split
// through the middle by one big crater.
PhysicsFractureRow fracture_case(glm::ivec3 dims, std::uint64_t seed) {
  PhysicsWorld world;
  world.add_ground_plane(0.0);
  Rng rng(seed);
  VoxelBodyDesc d;
  d.volume = solid_volume(dims);
  for (int i = 0; i < 12; ++i)
    (void)voxel::carve_sphere(d.volume.indices,
                              glm::vec3(rng.uniform(0.0f, static_cast<float>(dims.x)),
                                        rng.uniform(0.0f, static_cast<float>(dims.y)),
                                        0.0f),
                              rng.uniform(1.0f, 2.5f));
  d.voxel_size = 0.05f;
  d.density = 2000.0f;
  PhysicsFractureRow row;
  row.dims = dims;
  for (auto v : d.volume.indices.data()) row.voxels += v != 0;
  auto wall = world.add_voxel_body(std::move(d));
  RUBBLE_ASSERT(wall.ok(), "fracture bench wall refused");
  row.shape_boxes = world.shape_box_count(wall.value());
  const glm::dvec3 corner = world.volume_corner(wall.value());
  const float radius = 0.05f * (0.5f * static_cast<float>(std::max(dims.y, dims.z)) + 1.5f);
  const glm::dvec3 centre = corner + 0.05 * (glm::dvec3(dims) * 0.5);
  const FractureReport r = world.apply_damage({wall.value(), centre, radius, glm::vec3(0.0f)});
  row.voxels_removed = r.voxels_removed;
  row.pieces = r.new_bodies.size() + (r.target_destroyed ? 0 : 1);
  row.connectivity_ms = r.connectivity_ms;
  row.shape_rebuild_ms = r.shape_rebuild_ms;
  row.carve_ms = r.carve_ms;
  return row;
}

// A large object hit once, with the local connectivity pass and incremental shapes and with
// the whole-object reference (WorldSettings::local_fracture = false), in the same run.
struct LocalFractureCase {
  const char* name;
  bool wall;
  glm::ivec3 dims;
  glm::vec3 hit;   // voxel coordinates
  float radius;    // voxels
  std::vector<voxel::DirtyBox> slots;  // emptied before the object is made: the piece to knock out
};

PhysicsLocalFractureRow local_fracture_case(const LocalFractureCase& c, std::uint64_t seed) {
  voxel::MaterialVolume base = solid_volume(c.dims);
  Rng rng(seed);
  for (int i = 0; i < 12; ++i)  // pits on the front face, so the shape has a few more boxes
    (void)voxel::carve_sphere(base.indices,
                              glm::vec3(rng.uniform(0.0f, static_cast<float>(c.dims.x)),
                                        rng.uniform(0.0f, static_cast<float>(c.dims.y)), 0.0f),
                              rng.uniform(1.0f, 2.5f));
  for (const voxel::DirtyBox& slot : c.slots) (void)voxel::set_box(base.indices, slot, std::uint8_t{0});
  PhysicsLocalFractureRow row;
  row.name = c.name;
  row.wall = c.wall;
  row.dims = c.dims;
  for (auto v : base.indices.data()) row.voxels += v != 0;

  // Connectivity alone on the carved volume: the whole-object pass beside the local one.
  voxel::Volume8 carved = base.indices;
  const voxel::DirtyBox dirty = voxel::carve_sphere(carved, c.hit, c.radius);
  std::optional<voxel::DirtyBox> anchor;
  if (c.wall) anchor = voxel::DirtyBox{glm::ivec3(0), glm::ivec3(c.dims.x, 1, c.dims.z)};
  IslandMap map;
  std::vector<double> whole_ms, local_ms;
  DetachStats stats;
  for (int rep = 0; rep < 21; ++rep) {
    std::int64_t t0 = now_ns();
    find_islands(carved, anchor ? *anchor : voxel::DirtyBox{}, map);
    whole_ms.push_back(ns_to_ms(now_ns() - t0));
    t0 = now_ns();
    stats = find_detached_islands(carved, dirty, anchor, map);
    local_ms.push_back(ns_to_ms(now_ns() - t0));
  }

  row.find_islands_ms = percentile(whole_ms, 50);
  row.find_detached_islands_ms = percentile(local_ms, 50);
  row.detached_seeds = stats.seeds;
  row.detached_visited = stats.visited;
  // The whole damage in a world, both ways; median of 5 fresh worlds each.
  for (const bool local : {true, false}) {
    std::vector<double> conn, shape;
    FractureReport last;
    std::size_t boxes = 0, boxes_after = 0;
    for (int rep = 0; rep < 5; ++rep) {
      WorldSettings s;
      s.local_fracture = local;
      PhysicsWorld world(s);
      VoxelBodyDesc d;
      d.volume = base;
      d.voxel_size = 0.05f;
      d.density = 2000.0f;
      d.is_static = c.wall;
      auto h = world.add_voxel_body(std::move(d));
      RUBBLE_ASSERT(h.ok(), "local fracture bench object refused");
      boxes = world.shape_box_count(h.value());
      const glm::dvec3 at = world.volume_corner(h.value()) + 0.05 * glm::dvec3(c.hit);
      last = world.apply_damage({h.value(), at, 0.05f * c.radius, glm::vec3(0.0f)});
      boxes_after = world.shape_box_count(h.value());
      conn.push_back(last.connectivity_ms);
      shape.push_back(last.shape_rebuild_ms);
    }
    // Field by field: GCC 12 miscompiles `(local ? row.local : row.whole) = {...}` (garbage in `whole`).
    PhysicsFracturePass& pass = local ? row.local : row.whole;
    pass.connectivity_ms = percentile(conn, 50);
    pass.shape_rebuild_ms = percentile(shape, 50);
    pass.shape_boxes_after = boxes_after;
    row.shape_boxes = boxes;
    row.voxels_removed = last.voxels_removed;  // the whole-object run's, which comes last
    row.pieces = last.new_bodies.size() + (last.target_destroyed ? 0 : 1);
    row.debris_voxels = last.debris_voxels;
  }
  return row;
}

std::vector<LocalFractureCase> local_fracture_cases() {
  std::vector<LocalFractureCase> cases;
  const glm::ivec3 wall(256, 128, 16), prop(64);
  cases.push_back({"wall crater at the top edge, nothing breaks", true, wall, {200.3f, 126.2f, 8.1f}, 3.0f, {}});
  // A 24x16 corner block held by a 2x6 bridge that the crater cuts.
  cases.push_back({"wall corner knocked out", true, wall, {231.0f, 119.0f, 8.0f}, 9.0f,
                   {{{230, 112, 0}, {232, 116, 16}}, {{230, 122, 0}, {232, 128, 16}},
                    {{230, 110, 0}, {256, 112, 16}}}});
  cases.push_back({"prop crater on a face, nothing breaks", false, prop, {32.2f, 63.5f, 31.7f}, 3.0f, {}});
  // A 12^3 corner held by a 4x4 bridge in the x slot.
  cases.push_back({"prop corner knocked off", false, prop, {51.0f, 57.0f, 57.0f}, 4.0f,
                   {{{50, 50, 50}, {52, 55, 64}}, {{50, 59, 50}, {52, 64, 64}},
                    {{50, 55, 50}, {52, 59, 55}}, {{50, 55, 59}, {52, 59, 64}},
                    {{52, 50, 50}, {64, 52, 64}}, {{52, 52, 50}, {64, 64, 52}}}});
  cases.push_back({"prop 16^3 (4096 voxels) crater", false, glm::ivec3(16), {8.2f, 15.5f, 7.9f}, 2.5f, {}});
  return cases;
}

// A shape rebuild alone: the time to merge and build a compound for a `n`^3 prop (4096 for 16).
double shape_build_ms(int n, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<double> ms;
  for (int rep = 0; rep < 20; ++rep) {
    VoxelBodyDesc d;
    d.volume = solid_volume(glm::ivec3(n));
    for (int i = 0; i < 6; ++i)
      (void)voxel::carve_sphere(d.volume.indices,
                                glm::vec3(rng.uniform(0.0f, static_cast<float>(n)),
                                          rng.uniform(0.0f, static_cast<float>(n)),
                                          rng.uniform(0.0f, static_cast<float>(n))),
                                rng.uniform(1.0f, 3.0f));
    PhysicsWorld world;
    const std::int64_t t0 = now_ns();
    auto h = world.add_voxel_body(std::move(d));
    ms.push_back(ns_to_ms(now_ns() - t0));
    RUBBLE_ASSERT(h.ok(), "shape bench prop refused");
  }
  return percentile(ms, 50);
}

void print_setting(const PhysicsSettingRow& m) {
  std::printf("%5d %5d %-14s %6d | %9.3f %9.3f | %12.6f %10s %11.5f %7llu\n", m.hz, m.iterations, m.scenario.c_str(),
              m.bodies, m.step_ms_median, m.step_ms_p99, m.max_penetration_m,
              m.stack_drift_m ? std::to_string(*m.stack_drift_m).substr(0, 8).c_str() : "-", m.energy_gain,
              static_cast<unsigned long long>(m.tunnels));
}

// The work-precision table: every named scenario under every rate x iterations.
std::vector<PhysicsSettingRow> run_table(const BenchOptions& opt) {
  std::vector<int> rates = opt.rates, iterations = opt.iterations;
  if (opt.quick) {
    rates = {60, 240};
    iterations = {10};
  }
  std::printf("Work-precision table (%.1f s simulated per scenario; step = one 1/60 s fixed step)\n",
              opt.seconds);
  std::printf("%5s %5s %-14s %6s | %9s %9s | %12s %10s %11s %7s\n", "hz", "iters", "scenario", "bodies",
              "median_ms", "p99_ms", "max_pen_m", "drift_m", "energy_gain", "tunnels");
  std::vector<PhysicsSettingRow> rows;
  for (int hz : rates)
    for (int it : iterations) {
      WorldSettings s;
      s.substeps = hz / 60;
      s.solver_iterations = it;
      for (const std::string& name : opt.scenarios) {
        if (cli::interrupted()) return rows;
        PhysicsSettingRow m = run_scenario(*find_stability_scenario(name), s, opt);
        m.hz = hz;
        m.iterations = it;
        print_setting(m);
        rows.push_back(std::move(m));
      }
      std::fflush(stdout);
    }
  return rows;
}

// Targets from the issue: 200 voxel bodies at 120 Hz and a 4096-voxel shape build.
void run_targets(const BenchOptions& opt, PhysicsCosts& out) {
  WorldSettings s;
  s.substeps = 2;  // 120 Hz internal
  PhysicsWorld world(s);
  world.add_ground_plane(0.0);
  Rng rng(opt.seed);
  (void)build_blast(world, 200, rng);
  const std::vector<double> ms = time_steps(world, 60);
  PhysicsStepTarget& t = out.target_200_bodies_120hz;
  t.step_ms_median = percentile(ms, 50);
  t.step_ms_p99 = percentile(ms, 99);
  std::printf("\n200 active voxel bodies (blast), 120 Hz x 10: median %.3f ms, p99 %.3f ms per step (target p99 <= %g ms)\n",
              t.step_ms_median, t.step_ms_p99, t.target_ms_p99);
  out.shape_build_4096_ms = shape_build_ms(16, opt.seed);
  std::printf("Shape build of a pitted 16^3 (4096-voxel) prop: median %.3f ms (target <= 0.5 ms)\n",
              out.shape_build_4096_ms);
}

void run_fracture(const BenchOptions& opt, PhysicsCosts& out) {
  std::printf("\nFracture (pitted wall split in two by one crater)\n%10s %12s %8s %16s %17s\n", "voxels",
              "dims", "boxes", "connectivity_ms", "shape_rebuild_ms");
  for (glm::ivec3 dims : {glm::ivec3(60, 10, 6), glm::ivec3(64, 16, 4), glm::ivec3(128, 32, 8),
                          glm::ivec3(256, 64, 8)}) {
    if (cli::interrupted()) return;
    const PhysicsFractureRow& f = out.fracture.emplace_back(fracture_case(dims, opt.seed));
    std::printf("%10llu %12s %8zu %16.3f %17.3f  (pieces %zu)\n", static_cast<unsigned long long>(f.voxels),
                voxel::dims_string(f.dims).c_str(), f.shape_boxes, f.connectivity_ms, f.shape_rebuild_ms, f.pieces);
  }

  std::printf("\nLocal vs whole-object fracture (same run; connectivity alone: median of 21; apply_damage: median of 5 worlds)\n"
              "%-44s %8s %6s %6s | %13s %11s %8s | %9s %9s | %9s %9s\n",
              "case", "voxels", "boxes", "pieces", "find_islands", "local_pass", "visited", "conn_loc", "conn_all",
              "shape_inc", "shape_all");
  for (const LocalFractureCase& c : local_fracture_cases()) {
    if (cli::interrupted()) return;
    const PhysicsLocalFractureRow& f = out.fracture_local.emplace_back(local_fracture_case(c, opt.seed));
    std::printf("%-44s %8llu %6zu %6zu | %13.3f %11.4f %8llu | %9.4f %9.3f | %9.3f %9.3f\n", f.name.c_str(),
                static_cast<unsigned long long>(f.voxels), f.shape_boxes, f.pieces, f.find_islands_ms,
                f.find_detached_islands_ms, static_cast<unsigned long long>(f.detached_visited),
                f.local.connectivity_ms, f.whole.connectivity_ms, f.local.shape_rebuild_ms, f.whole.shape_rebuild_ms);
    std::fflush(stdout);
  }
}

// Peer anchors: Bullet's BenchmarkDemo scenes, with its settings (60 Hz, 5 iterations) and ours.
void run_peers(const BenchOptions& opt, PhysicsCosts& out) {
  std::printf("\nPeer anchors (Bullet BenchmarkDemo scenes, same run)\n%-28s %6s %5s %5s %9s %9s\n",
              "scene", "bodies", "hz", "iters", "median_ms", "p99_ms");
  struct PeerSetting { int hz, it; };
  for (const char* name : {"bullet_pyramid_1240", "bullet_3008_boxes"})
    for (PeerSetting ps : {PeerSetting{60, 5}, PeerSetting{240, 10}}) {
      if (cli::interrupted()) return;
      WorldSettings s;
      s.substeps = ps.hz / 60;
      s.solver_iterations = ps.it;
      PhysicsWorld world(s);
      BoxDesc ground;  // Bullet's demo ground: a 500 x 100 x 500 box, top at y = 0
      ground.half_extents = glm::vec3(250.0f, 50.0f, 250.0f);
      ground.mass = 0.0f;
      ground.position = glm::dvec3(0, -50, 0);
      world.add_box(ground);
      const SceneBodies scene = std::string(name) == "bullet_pyramid_1240" ? build_bullet_pyramid(world, 15)
                                                                            : build_bullet_3008(world);
      const std::vector<double> ms = time_steps(world, static_cast<int>(std::lround(opt.seconds * 60)));
      const PhysicsPeerRow& p = out.peers.emplace_back(
          PhysicsPeerRow{name, scene.bodies.size(), ps.hz, ps.it, percentile(ms, 50), percentile(ms, 99)});
      std::printf("%-28s %6zu %5d %5d %9.3f %9.3f\n", p.scene.c_str(), p.bodies, p.hz, p.iterations,
                  p.step_ms_median, p.step_ms_p99);
      std::fflush(stdout);
    }
}

int run(const BenchOptions& opt) {
  PhysicsBenchResult result;
  result.seconds_per_scenario = opt.seconds;
  result.seed = opt.seed;
  result.bullet = "Debian libbullet 3.24, single precision";
  cli::install_interrupt_handlers();  // Ctrl-C stops at the next row and keeps the rows so far
  result.settings = run_table(opt);
  if (!opt.table_only && !cli::interrupted()) {
    PhysicsCosts& costs = result.costs.emplace();
    run_targets(opt, costs);
    run_fracture(opt, costs);
    run_peers(opt, costs);
  }
  result.interrupted = cli::interrupted();
  if (result.interrupted)
    std::printf("\nrubble bench physics: interrupted by signal %d; keeping the rows measured so far\n",
                cli::interrupt_signal());
  const int status = result.interrupted ? cli::interrupted_exit_code() : 0;
  if (opt.json_path.empty()) return status;
  if (auto ok = runtime::write_json_file(opt.json_path, to_json(result)); !ok) {
    log_error("rubble bench physics: ", ok.error().message);
    return 1;
  }
  std::printf("\nwrote %s\n", opt.json_path.c_str());
  return status;
}

}  // namespace

void register_bench_physics_command(CLI::App& bench) {
  auto opt = std::make_shared<BenchOptions>();
  CLI::App* cmd = bench.add_subcommand(
      "physics", "Physics work-precision table, fracture costs and Bullet peer scenes");
  cmd->add_option("--json", opt->json_path, "Write the results as JSON to this file");
  cmd->add_option("--seconds", opt->seconds, "Simulated seconds per scenario and setting")
      ->check(cli::finite_in(0.1, 60.0));
  cmd->add_option("--seed", opt->seed, "Scene seed")->check(cli::unsigned_in(0, std::numeric_limits<std::uint64_t>::max()));
  cmd->add_flag("--quick", opt->quick, "Only 60 and 240 Hz at 10 iterations");
  cmd->add_option("--rates", opt->rates, "Internal rates in Hz (multiples of 60)")
      ->check(CLI::IsMember({60, 120, 180, 240, 300, 360, 420, 480, 600, 960}));
  cmd->add_option("--iterations", opt->iterations, "Solver iterations")->check(CLI::Range(1, 200));
  std::vector<std::string> names;
  for (const NamedScenario& s : stability_scenarios()) names.emplace_back(s.name);
  cmd->add_option("--scenarios", opt->scenarios, "Stability scenarios for the table, by name")->check(CLI::IsMember(names));
  cmd->add_flag("--table-only", opt->table_only, "Only the work-precision table");
  cmd->callback([opt] { cli::exit_code() = run(*opt); });
}

}  // namespace rubble::bench
