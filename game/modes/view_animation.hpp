#pragma once
// The viewer's animation (the 2011 study's playback of a pre-recorded volume sequence): the
// frames, and one render octree per frame, built ahead on the pool while the first frames play
// (octree::BuildScheduler) or loaded from octree files saved by an earlier run. The viewer asks
// for the current frame's tree and falls back to a progressive build of its own while it is
// not ready.

#include <filesystem>
#include <functional>
#include <memory>
#include <vector>

#include "rubble/core/result.hpp"
#include "rubble/octree/build_scheduler.hpp"
#include "rubble/octree/octree.hpp"
#include "scenes/volume_files.hpp"

namespace rubble::modes {

// What the render octree of a frame is built from (the viewer's mode, transfer function, iso
// value and clip applied to it).
using FrameMask = std::function<std::shared_ptr<const voxel::Volume8>(const scenes::LoadedVolume&)>;

class ViewAnimation {
 public:
  explicit ViewAnimation(std::vector<scenes::LoadedVolume> frames);
  ~ViewAnimation();
  ViewAnimation(ViewAnimation&&) noexcept;
  ViewAnimation& operator=(ViewAnimation&&) noexcept;

  std::size_t size() const { return frames_.size(); }
  const scenes::LoadedVolume& frame(std::size_t i) const { return frames_.at(i); }

  // Each frame's mask from `mask_of` (after a change of mode, transfer function, iso value or
  // clip); drops every tree and cancels the builds under way.
  void set_masks(const FrameMask& mask_of);
  // Builds every frame's tree from its mask on the pool, the frames from `current` on first
  // (they are played next).
  void build_ahead(std::size_t current);
  // Takes the builds finished since the last call.
  void poll();
  // The frame's tree, or null while it is built.
  std::shared_ptr<const octree::Octree> tree(std::size_t i) const { return trees_.at(i); }
  int ready() const;
  std::uint64_t built() const { return built_; }

  // Every frame's tree as DIR/frame_NNN.rbo (all frames must be ready); how many were written.
  Result<int> save(const std::filesystem::path& dir) const;
  // Every frame's tree from DIR/frame_NNN.rbo, each checked against what that frame's mask
  // is now (a file made for another mode, clip or frame is refused); all or none.
  Result<int> load(const std::filesystem::path& dir);

 private:
  std::vector<scenes::LoadedVolume> frames_;
  std::vector<std::shared_ptr<const voxel::Volume8>> masks_;  // what each tree is built from
  std::vector<std::shared_ptr<const octree::Octree>> trees_;
  std::unique_ptr<octree::BuildScheduler> scheduler_;
  std::uint64_t built_ = 0;
};

// The playback clock: the frame shown after `elapsed_ms` more of playing at `fps`, from
// `current`, wrapping at `frames`; `carry_ms` keeps the time not yet spent between calls.
int next_animation_frame(int current, int frames, float fps, double elapsed_ms, double& carry_ms);

// The file a frame's octree is saved as, under DIR.
std::filesystem::path frame_octree_path(const std::filesystem::path& dir, std::size_t frame);

// The frames of FILE: every model of a .vox, or the numbered .raw files from FILE on
// (frame_000.raw, frame_001.raw, ...; voxel::load_raw_sequence).
Result<std::vector<scenes::LoadedVolume>> load_volume_frames(const std::filesystem::path& path, const scenes::RawOverrides& raw);

}  // namespace rubble::modes
