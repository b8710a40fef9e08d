// `rubble bench octree`: the octree engine against the 2011 study's builders (the seed
// baseline) and NanoVDB/OpenVDB, measured in the same run on the same volumes. Prints a
// table and writes JSON (docs/octree.md lists the fields).

#include <tbb/global_control.h>
#include <unistd.h>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <thread>

#include "rubble/core/log.hpp"
#include "rubble/core/stats.hpp"
#include "bench/benchmarks.hpp"
#include "bench/bench_octree_gpu.hpp"
#include "cli/interrupt.hpp"
#include "runtime/json_file.hpp"
#include "bench/octree_results.hpp"
#include "cli/options.hpp"
#include "scenes/volume_files.hpp"
#include "rubble/core/rng.hpp"
#include "rubble/octree/full_build.hpp"
#include "rubble/octree/build_scheduler.hpp"
#include "rubble/octree/error_metrics.hpp"
#include "rubble/octree/inspect.hpp"
#include "rubble/octree/pyramid_builder.hpp"
#include "rubble/octree/progressive_build.hpp"
#include "rubble/octree/rotation.hpp"
#include "rubble/octree/seed_octree.hpp"
#include "rubble/voxel/edits.hpp"
#include "rubble/voxel/procedural.hpp"
#include "rubble/voxel/vox_io.hpp"
#include "bench/vdb_peers.hpp"

namespace rubble::bench {
namespace {

using nlohmann::json;
using namespace rubble::octree;

struct BenchOptions {
  std::string json_path;
  std::vector<std::string> inputs;
  cli::RawOptions raw;  // the .raw format of the --input files
  int repeats = 5;
  int threads = 0;
  bool quick = false;
  std::vector<std::string> only;
  std::string data_dir;  // empty: default_data_dir()
  SubdivisionRule rule = SubdivisionRule::Exact;  // the production builder's rows
  bool gpu = true;  // the rubble-gpu row (a headless GL context)
};

constexpr double kFrameMs = 1000.0 / 60.0;

struct Context {
  const BenchOptions& opt;
  int threads;
  SubdivisionRule rule;
};

template <class T>
std::vector<std::uint8_t> alpha_of(const voxel::DenseVolume<T>& v, const AlphaLut& lut) {
  std::vector<std::uint8_t> a(v.voxel_count());
  const auto d = v.data();
  for (std::size_t i = 0; i < a.size(); ++i) a[i] = lut(d[i]);
  return a;
}

// Evicts [p, p + bytes) from every cache level: clflush of each line on x86; elsewhere, a
// write pass over a scratch buffer twice the last-level cache (64 MiB if it is not known).
void evict_from_cache(const void* p, std::size_t bytes) {
#if defined(__x86_64__) || defined(__i386__)
  const char* c = static_cast<const char*>(p);
  for (std::size_t i = 0; i < bytes; i += 64) _mm_clflush(c + i);
  _mm_mfence();
#else
  (void)p;
  (void)bytes;
  const long llc = sysconf(_SC_LEVEL3_CACHE_SIZE);
  static std::vector<std::uint8_t> scratch(llc > 0 ? 2 * static_cast<std::size_t>(llc) : std::size_t{64} << 20);
  for (std::size_t i = 0; i < scratch.size(); i += 64) scratch[i] = static_cast<std::uint8_t>(scratch[i] + 1);
#endif
}

// One pass over n words, 8 bytes at a time (four independent sums).
std::uint64_t read_pass(const std::uint64_t* w, std::size_t n) {
  std::uint64_t s0 = 0, s1 = 0, s2 = 0, s3 = 0;
  std::size_t i = 0;
  for (; i + 4 <= n; i += 4) {
    s0 += w[i];
    s1 += w[i + 1];
    s2 += w[i + 2];
    s3 += w[i + 3];
  }
  for (; i < n; ++i) s0 += w[i];
  return s0 + s1 + s2 + s3;
}

struct ReadPass {
  double cold_ms = 0.0, warm_ms = 0.0, gbs = 0.0;
};

// This machine's read bandwidth for a volume of `bytes`: the median of `repeats` timed passes
// over a buffer of that size evicted from cache first, and of passes right after (warm).
ReadPass measure_read_pass(std::size_t bytes, int repeats) {
  std::vector<std::uint64_t> buffer((bytes + 7) / 8);
  for (std::size_t i = 0; i < buffer.size(); ++i) buffer[i] = i * 0x9e3779b97f4a7c15ull;
  std::vector<double> cold, warm;
  std::uint64_t sink = 0;
  for (int r = 0; r < std::max(3, repeats); ++r) {
    evict_from_cache(buffer.data(), buffer.size() * 8);
    std::int64_t t0 = now_ns();
    sink += read_pass(buffer.data(), buffer.size());
    cold.push_back(ns_to_ms(now_ns() - t0));
    t0 = now_ns();
    sink += read_pass(buffer.data(), buffer.size());
    warm.push_back(ns_to_ms(now_ns() - t0));
  }
  volatile std::uint64_t keep = sink;  // the sums are used, so the passes are not optimised away
  (void)keep;
  ReadPass out{median(cold), median(warm), 0.0};
  out.gbs = out.cold_ms > 0 ? static_cast<double>(bytes) / (out.cold_ms * 1e6) : 0.0;
  return out;
}

// A non-empty voxel near the middle of the volume's content, for craters.
template <class T>
glm::ivec3 surface_point(const voxel::DenseVolume<T>& v, const AlphaLut& lut, Rng& rng) {
  const glm::ivec3 d = v.dims();
  for (int tries = 0; tries < 100000; ++tries) {
    const glm::ivec3 p(static_cast<int>(rng.uniform_int(0, d.x - 1)), static_cast<int>(rng.uniform_int(0, d.y - 1)),
                       static_cast<int>(rng.uniform_int(0, d.z - 1)));
    if (lut(v.get(p.x, p.y, p.z)) > 0) return p;
  }
  return d / 2;
}

// Builds of rubble and the peers: a warm-up, then `repeats` and at least kMinTimedMs of them.
constexpr double kMinTimedMs = 20.0;

// The whole tree by the production builder's rule.
BuildSettings full_build(const Context& ctx) { return {-1, 0.0f, ctx.rule}; }

// What the later sections reuse of the builder rows: rubble's tree and its build time, and the
// octant builder's time.
struct BuilderRuns {
  Octree tree;
  double rubble_ms = 0.0, octants_ms = 0.0;
};

// The builder rows: the study's four, rubble's (warm and from memory), its octant builder, the
// GPU's and the two peers', each with its fraction of the read bandwidth.
template <class T>
BuilderRuns bench_builders(const Context& ctx, const voxel::DenseVolume<T>& volume, const AlphaLut& lut,
                           const std::vector<std::uint8_t>& alpha, bool big, OctreeVolumeResult& out) {
  const glm::ivec3 dims = volume.dims();
  const int repeats = ctx.opt.repeats;
  const int seed_repeats = big ? 1 : std::max(1, repeats / 2);
  BuilderRuns runs;
  std::vector<OctreeBuilderRow>& builders = out.builders;
  const BuildSettings full = full_build(ctx);
  // The seed builders are the study's, whatever the rule of the rubble rows.
  const BuildSettings seed_full{-1, 0.0f, SubdivisionRule::Study};
  for (SeedBuilder b : {SeedBuilder::BfsRecursive, SeedBuilder::BfsQueue, SeedBuilder::Dfs, SeedBuilder::Octants}) {
    SeedOctree seed;
    const double ms = median_ms(seed_repeats, [&] { seed = build_seed_octree(volume, lut, seed_full, b); });
    builders.push_back({seed_builder_name(b), b == SeedBuilder::Octants ? 9 : 1, seed.depth, ms, seed.node_count, seed.bytes(), {}, {}, 0.0, {}, {}});
  }
  Octree& tree = runs.tree;
  runs.rubble_ms = warm_median_ms(repeats, kMinTimedMs, [&] { tree = build_octree(volume, lut, full); });
  builders.push_back({"rubble", ctx.threads, tree.depth, runs.rubble_ms, tree.nodes.size() + tree.bricks.size(), tree.bytes(),
                      static_cast<double>(tree.bytes()) / static_cast<double>(volume.voxel_count()), tree.bricks.size(), 0.0, {}, {}});
  {
    // The same build from memory: the volume evicted from cache before each repeat.
    std::vector<double> cold;
    for (int i = 0; i < repeats; ++i) {
      evict_from_cache(volume.data().data(), out.volume_bytes);
      cold.push_back(median_ms(1, [&] { tree = build_octree(volume, lut, full); }));
    }
    builders.back().cold_median_ms = median(cold);
    builders.back().cold_bandwidth_fraction = out.read_pass_ms / median(cold);
  }
  Octree octants_tree;
  runs.octants_ms = warm_median_ms(repeats, kMinTimedMs, [&] { octants_tree = build_octree_octants(volume, lut, full); });
  builders.push_back({"rubble-octants", 8, octants_tree.depth, runs.octants_ms, octants_tree.nodes.size() + octants_tree.bricks.size(),
                      octants_tree.bytes(), {}, {}, 0.0, {}, {}});
  // The same exact tree generated on the GPU from the volume's texture (issue 15, part 3).
  if (ctx.opt.gpu && ctx.rule == SubdivisionRule::Exact)
    if (auto row = bench_gpu_builder(volume, lut, tree, repeats, out.gpu)) builders.push_back(std::move(*row));
  {
    PeerBuild nano, vdb;
    const int peer_repeats = std::max(1, big ? 1 : repeats / 2);
    const std::vector<double> nano_ms = timed_calls(peer_repeats, kMinTimedMs, [&] {
      nano = nanovdb_grid_builder(alpha, dims);
      return nano.ms;
    });
    const std::vector<double> vdb_ms = timed_calls(peer_repeats, kMinTimedMs, [&] {
      vdb = openvdb_copy_from_dense(alpha, dims);
      return vdb.ms;
    });
    builders.push_back({"nanovdb-gridbuilder", 1, 0, median(nano_ms), nano.nodes, nano.bytes, {}, {}, 0.0, {}, {}});
    builders.push_back({"openvdb-copyfromdense", ctx.threads, 0, median(vdb_ms), vdb.nodes, vdb.bytes, {}, {}, 0.0, {}, {}});
  }

  for (OctreeBuilderRow& b : builders) b.bandwidth_fraction = b.median_ms > 0 ? out.read_pass_ms / b.median_ms : 0.0;
  return runs;
}

// The exact rule against the study's: build time and what each decodes to.
template <class T>
void bench_rules(const Context& ctx, const voxel::DenseVolume<T>& volume, const AlphaLut& lut, const BuilderRuns& runs,
                 const std::vector<DepthError>& errors, OctreeVolumeResult& out) {
  const int repeats = ctx.opt.repeats;
  double rule_ms[2] = {0.0, 0.0};
  for (SubdivisionRule rule : {SubdivisionRule::Exact, SubdivisionRule::Study}) {
    Octree t;
    const BuildSettings s{-1, 0.0f, rule};
    const double ms = rule == ctx.rule ? runs.rubble_ms : warm_median_ms(repeats, kMinTimedMs, [&] { t = build_octree(volume, lut, s); });
    if (rule == ctx.rule) t = runs.tree;
    rule_ms[static_cast<int>(rule)] = ms;
    const std::uint64_t wrong = (rule == ctx.rule ? errors : error_per_depth(volume, lut, t)).back().misclassified_voxels;
    out.rules.push_back({subdivision_rule_name(rule), ms, t.nodes.size() + t.bricks.size(), t.bytes(), wrong,
                         static_cast<double>(wrong) / static_cast<double>(volume.voxel_count())});
  }
  out.exact_over_study_ms = rule_ms[1] > 0 ? rule_ms[0] / rule_ms[1] : 0.0;
}

// Error and time per depth, rubble's against the study's depth-first builder.
template <class T>
void bench_depths(const Context& ctx, const voxel::DenseVolume<T>& volume, const AlphaLut& lut,
                  const std::vector<DepthError>& errors, OctreeVolumeResult& out) {
  const int repeats = ctx.opt.repeats;
  for (int d = 0; d <= max_level_for(volume.dims()); ++d) {
    Octree t;
    const double ms = warm_median_ms(repeats, kMinTimedMs, [&] { t = build_octree(volume, lut, {d, 0.0f, ctx.rule}); });
    SeedOctree s;
    const double seed_ms = median_ms(1, [&] { s = build_seed_octree(volume, lut, {d, 0.0f, SubdivisionRule::Study}, SeedBuilder::Dfs); });
    out.per_depth.push_back({d, ms, t.nodes.size() + t.bricks.size(), errors[static_cast<std::size_t>(d)].alpha_mae,
                             errors[static_cast<std::size_t>(d)].misclassified_fraction, seed_ms, s.node_count});
  }
}

// Craters: an incremental update, edited in place, against a full rebuild.
template <class T>
void bench_craters(const Context& ctx, const voxel::DenseVolume<T>& volume, const AlphaLut& lut, OctreeVolumeResult& out) {
  const int repeats = ctx.opt.repeats;
  const BuildSettings full = full_build(ctx);
  Rng rng(77);
  for (float radius : {4.0f, 8.0f}) {
    std::vector<double> pyramid_ms, emit_ms, rebuild_ms, written, uploaded;
    bool identical = true;
    for (int rep = 0; rep < std::max(3, repeats); ++rep) {
      voxel::DenseVolume<T> v = volume;
      OctreeBuilder builder(volume.dims(), full);
      const VolumeAlphaReader<T> reader(v, lut);
      builder.compute_all(reader);
      Octree updated = builder.emit(reader);  // edited in place below: the copy the game keeps
      const voxel::DirtyBox box = voxel::carve_sphere(v, glm::vec3(surface_point(v, lut, rng)) + 0.5f, radius);
      const std::int64_t t0 = now_ns();
      builder.update(reader, box);
      const std::int64_t t1 = now_ns();
      // Re-emission in place: only the nodes whose cells the crater touches are rewritten.
      const OctreeEdit& edit = builder.edit(updated, reader, box);
      const std::int64_t t2 = now_ns();
      pyramid_ms.push_back(ns_to_ms(t1 - t0));
      emit_ms.push_back(ns_to_ms(t2 - t1));
      Octree rebuilt;
      rebuild_ms.push_back(median_ms(1, [&] { rebuilt = build_octree(v, lut, full); }));
      const Octree canonical = breadth_first_copy(updated);
      identical = identical && canonical.nodes == rebuilt.nodes && canonical.bricks == rebuilt.bricks &&
                  canonical.level_begin == rebuilt.level_begin;
      // What the edit wrote, and what the GPU gets: the written ranges, merged when close.
      written.push_back(static_cast<double>(edit.nodes_written + edit.bricks_written));
      uploaded.push_back(static_cast<double>(edit.upload_bytes()));
    }
    out.crater.push_back({radius, median(pyramid_ms) + median(emit_ms), median(pyramid_ms), median(emit_ms),
                          median(rebuild_ms), identical, static_cast<std::size_t>(median(written)),
                          static_cast<std::size_t>(median(uploaded))});
  }
}

// Progressive builds: on the main thread in a budget a frame, on a dedicated worker, on the
// pool, and the octant builder.
template <class T>
void bench_progressive(const Context& ctx, const voxel::DenseVolume<T>& volume, const AlphaLut& lut, double octants_ms,
                       OctreeVolumeResult& out) {
  const BuildSettings full = full_build(ctx);
  auto snapshot = std::make_shared<const voxel::DenseVolume<T>>(volume);
  auto lut_ptr = std::make_shared<const AlphaLut>(lut);
  auto make_reader = [&] { return std::make_shared<SnapshotAlphaReader<T>>(snapshot, lut_ptr); };
  for (double budget : {1.0, 4.0}) {
    // Main thread: each frame gives the build `budget` ms; measure how far past it a frame runs.
    ProgressiveBuild build(make_reader(), full);
    std::vector<double> overruns;
    double game_ms = 0.0, first_level = -1.0, work_ms = 0.0;
    for (int frame = 0; frame < 100000; ++frame) {
      const std::int64_t start = now_ns();
      const std::int64_t deadline = start + static_cast<std::int64_t>(budget * 1e6);
      const bool done = build.run_until(deadline);
      const std::int64_t end = now_ns();
      work_ms += ns_to_ms(end - start);
      if (!done || end > deadline) overruns.push_back(std::max(0.0, ns_to_ms(end - deadline)));
      if (first_level < 0 && build.latest()) first_level = game_ms + ns_to_ms(end - start);
      if (done) {
        game_ms += ns_to_ms(end - start);
        break;
      }
      game_ms += kFrameMs;  // the rest of the frame goes to the game
    }
    out.progressive.push_back({"main-thread", {}, budget, first_level, game_ms, work_ms, overruns.size(),
                               percentile(overruns, 99.0),
                               overruns.empty() ? 0.0 : *std::max_element(overruns.begin(), overruns.end())});
  }
  for (auto backend : {BuildScheduler::Backend::DedicatedThread, BuildScheduler::Backend::Pool}) {
    BuildScheduler scheduler(backend, ctx.threads > 1 ? ctx.threads - 1 : 1);
    auto build = std::make_shared<ProgressiveBuild>(make_reader(), full);
    const std::int64_t t0 = now_ns();
    scheduler.submit(1, build, 1.0f, t0);
    double first_level = -1.0;
    while (!build->done()) {
      if (first_level < 0 && build->latest()) first_level = ns_to_ms(now_ns() - t0);
      std::this_thread::sleep_for(std::chrono::microseconds(50));
    }
    const double full_ms = ns_to_ms(now_ns() - t0);
    if (first_level < 0) first_level = full_ms;
    scheduler.wait_idle();
    out.progressive.push_back({backend == BuildScheduler::Backend::Pool ? "pool" : "dedicated-worker",
                               scheduler.threads(), {}, first_level, full_ms, {}, {}, {}, {}});
  }
  out.progressive.push_back({"octants", 8, {}, octants_ms, octants_ms, {}, {}, {}, {}});
}

// Rotation adaptation: rotating node centres against rebuilding, with its gaps and overlaps.
template <class T>
void bench_rotation(const Context& ctx, const voxel::DenseVolume<T>& volume, const AlphaLut& lut, bool big,
                    OctreeVolumeResult& out) {
  const BuildSettings full = full_build(ctx);
  if (!big || ctx.opt.quick) {
    const std::vector<float> angles = ctx.opt.quick ? std::vector<float>{5, 45} : std::vector<float>{1, 5, 10, 15, 30, 45, 60, 90};
    for (float a : angles) {
      const RotationError r = measure_rotation(volume, lut, full, a);
      out.rotation.push_back({a, r.rotate_ms, r.rebuild_ms, r.gap_fraction, r.overlap_fraction, r.leaves});
    }
  }
}

template <class T>
OctreeVolumeResult bench_volume(const Context& ctx, const std::string& name, const voxel::DenseVolume<T>& volume, const AlphaLut& lut) {
  const glm::ivec3 dims = volume.dims();
  const bool big = volume.voxel_count() > (1u << 22);
  OctreeVolumeResult out;
  out.name = name;
  out.dims = dims;
  const auto alpha = alpha_of(volume, lut);
  std::size_t nonempty = 0;
  for (auto a : alpha) nonempty += a > 0 ? 1 : 0;
  out.nonempty_fraction = static_cast<double>(nonempty) / static_cast<double>(alpha.size());
  log_info("bench octree: ", name, " ", voxel::dims_string(dims), " ...");
  out.volume_bytes = volume.voxel_count() * sizeof(T);
  {
    const ReadPass pass = measure_read_pass(out.volume_bytes, ctx.opt.repeats);
    out.read_pass_ms = pass.cold_ms;
    out.read_pass_warm_ms = pass.warm_ms;
    out.bandwidth_gbs = pass.gbs;
  }
  const BuilderRuns runs = bench_builders(ctx, volume, lut, alpha, big, out);
  const auto errors = error_per_depth(volume, lut, runs.tree);
  bench_rules(ctx, volume, lut, runs, errors, out);
  bench_depths(ctx, volume, lut, errors, out);
  bench_craters(ctx, volume, lut, out);
  bench_progressive(ctx, volume, lut, runs.octants_ms, out);
  bench_rotation(ctx, volume, lut, big, out);
  return out;
}

void print_volume(const OctreeVolumeResult& v) {
  std::printf("\n== %s %dx%dx%d, %.1f %% non-empty\n", v.name.c_str(), v.dims.x, v.dims.y, v.dims.z,
              100.0 * v.nonempty_fraction);
  const auto ms_of = [&](const char* n) { return v.builder(n) ? v.builder(n)->median_ms : 0.0; };
  const double seed_ms = ms_of("seed-bfs-recursive"), nano_ms = ms_of("nanovdb-gridbuilder");
  const double vdb_ms = ms_of("openvdb-copyfromdense"), rubble_ms = ms_of("rubble");
  std::printf("read pass over %zu bytes: %.3f ms evicted from cache (%.2f GB/s), %.3f ms warm\n", v.volume_bytes,
              v.read_pass_ms, v.bandwidth_gbs, v.read_pass_warm_ms);
  std::printf("%-22s %7s %5s %11s %10s %12s %11s %8s\n", "builder", "threads", "depth", "median ms", "nodes", "bytes", "vs seed",
              "bw frac");
  for (const auto& b : v.builders) {
    std::printf("%-22s %7d %5d %11.3f %10zu %12zu %10.1fx %8.3f\n", b.name.c_str(), b.threads, b.depth, b.median_ms, b.nodes,
                b.bytes, b.median_ms > 0 ? seed_ms / b.median_ms : 0.0, b.bandwidth_fraction);
    if (b.cold_median_ms)
      std::printf("%-22s %7s %5s %11.3f %10s %12s %11s %8.3f\n", (b.name + " (cold)").c_str(), "", "", *b.cold_median_ms, "",
                  "", "", b.cold_bandwidth_fraction.value_or(0.0));
    if (b.name == "rubble-gpu" && v.gpu)
      std::printf("%-22s compute shaders on %s%s: %.3f ms glFinish-fenced wall, %.3f ms GL_TIME_ELAPSED, %d dispatches, "
                  "identical to rubble: %s; crater r=8 update %.3f ms, identical: %s\n",
                  "", v.gpu->renderer.c_str(), v.gpu->software ? " (CPU work: no GPU here)" : "", v.gpu->wall_ms,
                  v.gpu->timer_query_ms, v.gpu->dispatches, v.gpu->identical ? "yes" : "NO", v.gpu->crater8_update_ms,
                  v.gpu->crater8_identical ? "yes" : "NO");
  }
  std::printf("rubble: %.0fx faster than seed-bfs-recursive, %.1fx than NanoVDB GridBuilder, %.1fx than OpenVDB copyFromDense\n",
              seed_ms / rubble_ms, nano_ms / rubble_ms, vdb_ms / rubble_ms);
  for (const auto& r : v.rules)
    std::printf("rule %-5s %9.3f ms %10zu nodes %12zu bytes, at full depth %llu voxels misclassified (%.5f %%)\n",
                r.rule.c_str(), r.median_ms, r.nodes, r.bytes, static_cast<unsigned long long>(r.misclassified_voxels),
                100.0 * r.misclassified_fraction);
  std::printf("exactness costs %.2fx the study rule's build time\n", v.exact_over_study_ms);
  std::printf("%5s %10s %10s %9s %12s %14s\n", "depth", "ms", "seed ms", "nodes", "alpha MAE", "misclassified");
  for (const auto& d : v.per_depth)
    std::printf("%5d %10.3f %10.3f %9zu %12.5f %14.5f\n", d.depth, d.ms, d.seed_dfs_ms, d.nodes, d.alpha_mae,
                d.misclassified_fraction);
  for (const auto& c : v.crater)
    std::printf("crater r=%-2.0f update %.4f ms (pyramid %.4f + emit %.4f), full rebuild %.3f ms, identical: %s, "
                "%zu nodes written, %zu upload bytes\n",
                c.radius, c.update_ms, c.pyramid_update_ms, c.emit_ms, c.full_rebuild_ms, c.identical ? "yes" : "NO",
                c.nodes_written, c.upload_bytes);
  for (const auto& p : v.progressive) {
    std::printf("progressive %-16s", p.mode.c_str());
    if (p.budget_ms) std::printf(" budget %.1f ms", *p.budget_ms);
    std::printf(" first level %.3f ms, full %.3f ms", p.first_level_ms, p.full_ms);
    if (p.p99_overrun_ms) std::printf(", overrun p99 %.4f ms max %.4f ms", *p.p99_overrun_ms, p.max_overrun_ms.value_or(0.0));
    std::printf("\n");
  }
  for (const auto& r : v.rotation)
    std::printf("rotation %4.0f deg: rotate %.3f ms vs rebuild %.3f ms, gaps %.4f, overlaps %.4f\n", r.angle_deg, r.rotate_ms,
                r.rebuild_ms, r.gap_fraction, r.overlap_fraction);
}

int run_bench_octree(const BenchOptions& opt) {
  const int hw = static_cast<int>(std::thread::hardware_concurrency());
  const int threads = opt.threads > 0 ? opt.threads : std::max(1, hw);
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
  Context ctx{opt, threads, opt.rule};
  // Ctrl-C / SIGTERM: the volume being measured finishes, the rest are skipped, and the JSON
  // keeps the volumes so far with "interrupted": true.
  cli::install_interrupt_handlers();
  auto wanted = [&](const std::string& n) {
    return !cli::interrupted() &&
           (opt.only.empty() || std::find(opt.only.begin(), opt.only.end(), n) != opt.only.end());
  };
  json root;
  root["benchmark"] = "octree";
  root["threads"] = threads;
  root["hardware_threads"] = hw;
  root["repeats"] = opt.repeats;
  root["rule"] = subdivision_rule_name(ctx.rule);
  std::vector<OctreeVolumeResult> volumes;
  const AlphaLut ramp = AlphaLut::from_transfer_function8(voxel::TransferFunction::ramp());
  const AlphaLut solid = AlphaLut::solid8();
  auto run = [&](const std::string& name, auto make) {
    if (!wanted(name)) return;
    const auto v = make();
    volumes.push_back(bench_volume(ctx, name, v, ramp));
    print_volume(volumes.back());
  };
  run("nucleon", [] { return voxel::make_nucleon(41); });
  run("fuel", [] { return voxel::make_fuel(64); });
  if (!opt.quick) {
    run("bonsai", [] { return voxel::make_bonsai(256); });
    run("sphere", [] { return voxel::make_solid_sphere(256); });
  }
  const auto testdata = cli::data_dir_from(opt.data_dir);
  auto vox_model = [&](const std::string& name, const std::string& file) {
    if (!wanted(name)) return true;
    auto vox = voxel::load_vox(testdata / "vox" / file);
    if (!vox) {
      log_error("rubble bench octree: ", vox.error().message);
      return false;
    }
    volumes.push_back(bench_volume(ctx, name, vox->models[0].indices, solid));
    print_volume(volumes.back());
    return true;
  };
  if (!vox_model("menger", "menger.vox")) return 1;
  if (!opt.quick) {
    if (!vox_model("monu1", "monu1.vox")) return 1;
    if (wanted("brain")) {
      const auto path = testdata / "raw" / "mni152_gm_197x233x189_u8.raw.gz";
      auto brain = voxel::load_raw(path, {{197, 233, 189}, glm::vec3(1.0f), 8, voxel::Endian::Little, voxel::Compression::Auto});
      if (!brain) {
        log_error("rubble bench octree: ", brain.error().message);
        return 1;
      }
      volumes.push_back(bench_volume(ctx, "brain", std::get<voxel::Volume8>(brain.value()), ramp));
      print_volume(volumes.back());
    }
  }
  for (const std::string& input : opt.inputs) {
    if (cli::interrupted()) break;
    const scenes::RawOverrides raw = opt.raw.overrides();
    const std::string name = std::filesystem::path(input).filename().string();
    if (scenes::is_vox_path(input)) {
      auto vox = voxel::load_vox(input);
      if (!vox) {
        log_error("rubble bench octree: ", vox.error().message);
        return 1;
      }
      volumes.push_back(bench_volume(ctx, name, vox->models[0].indices, solid));
    } else {
      auto format = scenes::raw_format_for(input, raw);
      if (!format) {
        log_error("rubble bench octree: ", format.error().message);
        return 1;
      }
      auto vol = voxel::load_raw(input, format.value());
      if (!vol) {
        log_error("rubble bench octree: ", vol.error().message);
        return 1;
      }
      if (auto* v8 = std::get_if<voxel::Volume8>(&vol.value())) {
        volumes.push_back(bench_volume(ctx, name, *v8, ramp));
      } else {
        const AlphaLut lut16 = AlphaLut::from_transfer_function16(voxel::TransferFunction::ramp());
        volumes.push_back(bench_volume(ctx, name, std::get<voxel::Volume16>(vol.value()), lut16));
      }
    }
    print_volume(volumes.back());
  }
  root["volumes"] = json::array();
  for (const OctreeVolumeResult& v : volumes) root["volumes"].push_back(to_json(v));
  root["interrupted"] = cli::interrupted();
  if (cli::interrupted())
    std::printf("\nbench octree: interrupted by signal %d; keeping the %zu volumes measured\n", cli::interrupt_signal(),
                volumes.size());
  const int status = cli::interrupted() ? cli::interrupted_exit_code() : 0;
  if (!opt.json_path.empty()) {
    if (auto ok = runtime::write_json_file(opt.json_path, root); !ok) {
      log_error("rubble bench octree: ", ok.error().message);
      return 1;
    }
    std::printf("\nbench octree: wrote %s (plot: tools/plot_octree.py %s)\n", opt.json_path.c_str(), opt.json_path.c_str());
  }
  return status;
}

}  // namespace

void register_bench_octree_command(CLI::App& bench) {
  auto opt = std::make_shared<BenchOptions>();
  CLI::App* cmd = bench.add_subcommand("octree", "Octree builds against the 2011 builders and NanoVDB/OpenVDB");
  cmd->add_option("--json", opt->json_path, "Write the results as JSON here");
  cmd->add_option("--input", opt->inputs, "Also benchmark this volume (.vox or .raw)")->check(CLI::ExistingFile);
  cli::add_raw_options(cmd, opt->raw);
  cmd->add_option("--repeats", opt->repeats, "Repeats per timing (median reported)")->check(CLI::Range(1, 1000));
  cmd->add_option("--threads", opt->threads, "Threads for the pool (default: all hardware threads)")->check(cli::integer_in(1, cli::kMaxThreads));
  cmd->add_option("--only", opt->only, "Only these built-in volumes (nucleon fuel bonsai sphere menger monu1 brain)")
      ->check(CLI::IsMember({"nucleon", "fuel", "bonsai", "sphere", "menger", "monu1", "brain"}));
  cmd->add_flag("--quick", opt->quick, "Small volumes only (for tests)");
  cmd->add_flag("!--no-gpu", opt->gpu, "No rubble-gpu row (the octree generated by compute shaders)");
  cli::add_rule_option(cmd, opt->rule);
  cli::add_data_option(cmd, opt->data_dir);
  cmd->callback([opt] { cli::exit_code() = run_bench_octree(*opt); });
}

}  // namespace rubble::bench
