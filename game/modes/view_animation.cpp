#include "modes/view_animation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "rubble/core/clock.hpp"
#include "rubble/octree/alpha_lut.hpp"
#include "rubble/octree/octree_file.hpp"
#include "rubble/voxel/animation.hpp"
#include "modes/view_octree.hpp"

namespace rubble::modes {
namespace {

octree::OctreeSource mask_source(const voxel::Volume8& mask) {
  return {octree::volume_hash(mask), octree::AlphaLut::solid8().hash()};
}

}  // namespace

ViewAnimation::ViewAnimation(std::vector<scenes::LoadedVolume> frames)
    : frames_(std::move(frames)), masks_(frames_.size()), trees_(frames_.size()) {}
ViewAnimation::~ViewAnimation() = default;
ViewAnimation::ViewAnimation(ViewAnimation&&) noexcept = default;
ViewAnimation& ViewAnimation::operator=(ViewAnimation&&) noexcept = default;

void ViewAnimation::set_masks(const FrameMask& mask_of) {
  // The scheduler's destructor cancels what it still had queued or running.
  scheduler_.reset();
  for (std::size_t i = 0; i < frames_.size(); ++i) {
    masks_[i] = mask_of(frames_[i]);
    trees_[i].reset();
  }
}

void ViewAnimation::build_ahead(std::size_t current) {
  scheduler_.reset();
  scheduler_ = std::make_unique<octree::BuildScheduler>(octree::BuildScheduler::Backend::Pool);
  const std::int64_t now = now_ns();
  for (std::size_t k = 0; k < frames_.size(); ++k) {
    const std::size_t i = (current + k) % frames_.size();
    if (trees_[i]) continue;
    // Same size on screen; the order of the "edits" gives the frames' play order.
    scheduler_->submit(i, start_render_build(masks_[i]), 1.0f, now + static_cast<std::int64_t>(k));
  }
}

void ViewAnimation::poll() {
  if (!scheduler_) return;
  for (const auto& done : scheduler_->collect()) {
    const std::size_t i = static_cast<std::size_t>(done.object_id);
    if (i >= trees_.size()) continue;
    trees_[i] = done.build->latest();
    ++built_;
  }
}

int ViewAnimation::ready() const {
  return static_cast<int>(std::count_if(trees_.begin(), trees_.end(), [](const auto& t) { return t != nullptr; }));
}

std::filesystem::path frame_octree_path(const std::filesystem::path& dir, std::size_t frame) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%03zu.rbo", frame);
  return dir / name;
}

Result<int> ViewAnimation::save(const std::filesystem::path& dir) const {
  if (ready() != static_cast<int>(size()))
    return make_error("the frames' octrees are still being built (", ready(), " of ", size(), "): save when all are");
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return make_error(dir.string(), ": ", ec.message());
  for (std::size_t i = 0; i < size(); ++i)
    RUBBLE_TRY_VOID(octree::save_octree(frame_octree_path(dir, i), *trees_[i], mask_source(*masks_[i])));
  return static_cast<int>(size());
}

Result<int> ViewAnimation::load(const std::filesystem::path& dir) {
  std::vector<std::shared_ptr<const octree::Octree>> loaded(size());
  for (std::size_t i = 0; i < size(); ++i) {
    if (!masks_[i]) return make_error("frame ", i, " has no mask yet");
    RUBBLE_TRY(octree::Octree tree, octree::load_octree(frame_octree_path(dir, i), mask_source(*masks_[i])));
    loaded[i] = std::make_shared<const octree::Octree>(std::move(tree));
  }
  // Loaded: the builds still running are not needed.
  scheduler_.reset();
  trees_ = std::move(loaded);
  return static_cast<int>(size());
}

int next_animation_frame(int current, int frames, float fps, double elapsed_ms, double& carry_ms) {
  if (frames <= 1 || !(fps > 0.0f)) return current;
  const double period_ms = 1000.0 / static_cast<double>(fps);
  carry_ms += std::max(0.0, elapsed_ms);
  const auto steps = static_cast<long long>(std::floor(carry_ms / period_ms));
  carry_ms -= static_cast<double>(steps) * period_ms;
  return static_cast<int>((static_cast<long long>(current) + steps) % frames);
}

Result<std::vector<scenes::LoadedVolume>> load_volume_frames(const std::filesystem::path& path, const scenes::RawOverrides& raw) {
  std::vector<scenes::LoadedVolume> frames;
  if (scenes::is_vox_path(path)) {
    RUBBLE_TRY(const voxel::VoxFile file, voxel::load_vox(path));
    for (voxel::MaterialVolume& m : voxel::vox_frames(file, path.filename().string())) {
      scenes::LoadedVolume v;
      v.material = std::move(m);
      frames.push_back(std::move(v));
    }
    if (frames.empty()) return make_error(path.string(), ": has no models");
    return frames;
  }
  RUBBLE_TRY(const voxel::RawFormat format, scenes::raw_format_for(path, raw));
  RUBBLE_TRY(voxel::ScalarAnimation anim, voxel::load_raw_sequence(path, format));
  for (voxel::ScalarVolume& s : anim.frames) {
    scenes::LoadedVolume v;
    v.scalar = std::move(s);
    frames.push_back(std::move(v));
  }
  return frames;
}

}  // namespace rubble::modes
