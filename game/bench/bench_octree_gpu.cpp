#include "bench/bench_octree_gpu.hpp"

#include <memory>
#include <vector>

#include "cli/interrupt.hpp"
#include "rubble/core/clock.hpp"
#include "rubble/core/log.hpp"
#include "rubble/core/stats.hpp"
#include "rubble/render/gl_context.hpp"
#include "rubble/render/gpu_octree_builder.hpp"
#include "rubble/render/gpu_timer.hpp"
#include "rubble/render/gpu_volume.hpp"
#include "rubble/octree/full_build.hpp"
#include "rubble/voxel/edits.hpp"
#include "rubble/voxel/material_volume.hpp"

namespace rubble::bench {
namespace {

struct Gpu {
  std::unique_ptr<render::GlContext> context;
  std::optional<render::GpuOctreeBuilder> builder;
};

// One headless context and builder for the whole run, made on first use.
Gpu* gpu() {
  static Gpu g;
  static bool tried = false;
  if (!tried) {
    tried = true;
    auto c = render::GlContext::create({.width = 16, .height = 16, .headless = true});
    if (!c) {
      log_warning("bench octree: no GL context, no rubble-gpu rows: ", c.error().message);
      return nullptr;
    }
    g.context = std::move(c).value();
    // SDL may have put its own SIGINT/SIGTERM handlers in (interrupt.hpp): Ctrl-C must still
    // end the benchmark after the volume it is measuring.
    cli::install_interrupt_handlers();
    auto b = render::GpuOctreeBuilder::create();
    if (!b) {
      log_warning("bench octree: no rubble-gpu rows: ", b.error().message);
      g.context.reset();
      return nullptr;
    }
    g.builder.emplace(std::move(b).value());
    log_info("bench octree: rubble-gpu on ", g.context->renderer());
  }
  return g.context ? &g : nullptr;
}

bool same_tree(const octree::Octree& a, const octree::Octree& b) {
  return a.nodes == b.nodes && a.bricks == b.bricks && a.level_begin == b.level_begin &&
         a.root_subdivided == b.root_subdivided && a.root_filled == b.root_filled;
}

render::GpuVolume texture_of(const voxel::Volume8& v) {
  // R8UI: the values fetched as they are; the alpha table maps them (8-bit scalars included).
  voxel::MaterialVolume m;
  m.indices = v;
  return render::GpuVolume::from_material(m);
}
render::GpuVolume texture_of(const voxel::Volume16& v) {
  const voxel::ScalarVolume s = v;
  return render::GpuVolume::from_scalar(s, voxel::TransferFunction::ramp());
}

}  // namespace

template <class T>
std::optional<OctreeBuilderRow> bench_gpu_builder(const voxel::DenseVolume<T>& volume, const octree::AlphaLut& lut,
                                                  const octree::Octree& cpu_tree, int repeats,
                                                  std::optional<OctreeGpuBuild>& details) {
  Gpu* g = gpu();
  if (g == nullptr) return std::nullopt;
  const render::GpuVolume texture = texture_of(volume);
  render::GpuOctree tree;
  const octree::BuildSettings settings{};
  // The first build compiles the passes and allocates; not timed.
  auto first = g->builder->build(texture, lut, settings, tree);
  if (!first) {
    log_error("bench octree: rubble-gpu failed: ", first.error().message);
    return std::nullopt;
  }
  std::vector<double> wall, query;
  render::GpuBuildInfo info;
  for (int i = 0; i < repeats; ++i) {
    render::GpuTimer fenced(render::TimingMethod::FinishFenced);
    render::GpuTimer timer(render::TimingMethod::TimerQuery);
    fenced.begin();
    timer.begin();
    auto r = g->builder->build(texture, lut, settings, tree);
    query.push_back(timer.end_ms());
    wall.push_back(fenced.end_ms());
    if (r) info = std::move(r).value();
  }
  const octree::Octree back = render::GpuOctreeBuilder::download(tree, info);
  const bool identical = same_tree(back, cpu_tree);
  // A crater of radius 8 at the centre, on a copy: the texture's box is sent untimed.
  voxel::DenseVolume<T> carved = volume;
  const voxel::DirtyBox box = voxel::carve_sphere(carved, glm::vec3(volume.dims()) * 0.5f, 8.0f);
  render::GpuVolume carved_texture = texture_of(volume);
  std::vector<double> update_wall;
  bool crater_identical = true;
  for (int i = 0; i < repeats; ++i) {
    carved_texture.update_region(volume, box);  // back to the uncarved volume
    auto undo = g->builder->build(carved_texture, lut, settings, tree);
    carved_texture.update_region(carved, box);
    render::GpuTimer fenced(render::TimingMethod::FinishFenced);
    fenced.begin();
    auto r = g->builder->update(carved_texture, box, tree);
    update_wall.push_back(fenced.end_ms());
    if (!undo || !r) {
      crater_identical = false;
      break;
    }
    if (i == 0)
      crater_identical = same_tree(render::GpuOctreeBuilder::download(tree, r.value()), octree::build_octree(carved, lut, settings));
  }
  OctreeBuilderRow row{};
  row.name = "rubble-gpu";
  row.threads = 0;  // not a CPU thread count: the GL implementation's (llvmpipe: its own threads)
  row.depth = info.depth;
  row.median_ms = median(wall);
  row.nodes = back.nodes.size() + back.bricks.size();
  row.bytes = back.bytes();
  row.bricks = back.bricks.size();
  details = OctreeGpuBuild{g->context->renderer(), g->context->is_software(), median(wall), median(query),
                           info.dispatches, identical, median(update_wall), crater_identical};
  return row;
}

template std::optional<OctreeBuilderRow> bench_gpu_builder(const voxel::Volume8&, const octree::AlphaLut&,
                                                           const octree::Octree&, int,
                                                           std::optional<OctreeGpuBuild>&);
template std::optional<OctreeBuilderRow> bench_gpu_builder(const voxel::Volume16&, const octree::AlphaLut&,
                                                           const octree::Octree&, int,
                                                           std::optional<OctreeGpuBuild>&);

}  // namespace rubble::bench
