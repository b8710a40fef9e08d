#include "modes/view_panel_build.hpp"

#include "rubble/core/clock.hpp"
#include "rubble/octree/alpha_reader.hpp"

namespace rubble::modes {
namespace {

// A reader over the snapshot's voxels that keeps the snapshot alive (aliasing shared_ptrs).
std::shared_ptr<const octree::AlphaReader> snapshot_reader(const std::shared_ptr<const scenes::LoadedVolume>& v,
                                                           const std::shared_ptr<const octree::AlphaLut>& lut) {
  if (v->material)
    return std::make_shared<octree::SnapshotAlphaReader<std::uint8_t>>(
        std::shared_ptr<const voxel::Volume8>(v, &v->material->indices), lut);
  if (const auto* v8 = std::get_if<voxel::Volume8>(&*v->scalar))
    return std::make_shared<octree::SnapshotAlphaReader<std::uint8_t>>(std::shared_ptr<const voxel::Volume8>(v, v8), lut);
  return std::make_shared<octree::SnapshotAlphaReader<std::uint16_t>>(
      std::shared_ptr<const voxel::Volume16>(v, &std::get<voxel::Volume16>(*v->scalar)), lut);
}

}  // namespace

const char* panel_build_mode_name(PanelBuildMode mode) {
  return mode == PanelBuildMode::AtOnce ? "at-once" : mode == PanelBuildMode::OneThread ? "one-thread" : "frame-time";
}

PanelOctreeBuilder::~PanelOctreeBuilder() {
  if (progressive_) progressive_->cancel();
}

void PanelOctreeBuilder::start(PanelBuildMode mode, std::shared_ptr<const scenes::LoadedVolume> volume,
                               std::shared_ptr<const octree::AlphaLut> lut, int builder, int depth, float threshold) {
  if (thread_.valid()) abandoned_.push_back(std::move(thread_));
  if (progressive_) progressive_->cancel();
  progressive_.reset();
  ready_.reset();
  started_ns_ = now_ns();
  work_ns_ = 0;
  frames_ = 0;
  switch (mode) {
    case PanelBuildMode::AtOnce:
      ready_ = build_panel_octree(*volume, *lut, builder, depth, threshold);
      break;
    case PanelBuildMode::OneThread:
      // The snapshot and the table travel with the thread: the viewer may clip meanwhile.
      thread_ = std::async(std::launch::async, [volume, lut, builder, depth, threshold] {
        return build_panel_octree(*volume, *lut, builder, depth, threshold);
      });
      break;
    case PanelBuildMode::FrameTime:
      progressive_ = std::make_unique<octree::ProgressiveBuild>(
          snapshot_reader(volume, lut), octree::BuildSettings{depth, threshold, octree::SubdivisionRule::Exact});
      break;
  }
}

std::optional<PanelOctree> PanelOctreeBuilder::poll(std::int64_t deadline_ns) {
  abandoned_.remove_if([](std::future<PanelOctree>& f) {
    return f.wait_for(std::chrono::seconds(0)) == std::future_status::ready;
  });
  if (ready_) {
    std::optional<PanelOctree> out = std::move(ready_);
    ready_.reset();
    return out;
  }
  if (thread_.valid() && thread_.wait_for(std::chrono::seconds(0)) == std::future_status::ready) return thread_.get();
  if (!progressive_) return std::nullopt;
  const std::int64_t start = now_ns();
  const bool done = progressive_->run_until(deadline_ns);
  work_ns_ += now_ns() - start;
  ++frames_;
  if (!done) return std::nullopt;
  const std::shared_ptr<const octree::Octree> tree = progressive_->latest();
  progressive_.reset();
  PanelOctree out;
  out.builder = "rubble (progressive)";
  // The work done in the frames' slices, not the wall time across them.
  out.build_ms = ns_to_ms(work_ns_);
  out.frames = frames_;
  out.wall_ms = ns_to_ms(now_ns() - started_ns_);
  out.nodes = tree->nodes.size() + tree->bricks.size();
  out.bytes = tree->bytes();
  out.depth = tree->depth;
  out.tree = *tree;
  return out;
}

}  // namespace rubble::modes
