#pragma once
// ErrorTracker: error against run time after each deformation, for `rubble replay`. From the
// frame an object is edited until what it shows is its new voxels, every frame compares what
// the player sees with what the complete octree of the same volume version would show: the
// octree's error (voxels drawn wrongly, over the object's voxels) and, with a renderer, the
// image error over the object's pixels (RMSE and PSNR of the object rendered alone against a
// reference rendering of it from its complete octree, same camera). Only objects large enough
// for the strategies to differ are tracked (tiny objects are one frame long whatever runs).

#include <cstdint>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "runtime/game.hpp"
#include "replay/replay_report.hpp"
#include "rubble/octree/octree.hpp"
#include "rubble/render/gpu_octree.hpp"
#include "rubble/render/gpu_volume.hpp"

namespace rubble::replay {

struct ErrorTrackerSettings {
  std::uint64_t min_voxels = 64 * 64 * 64;  // smaller objects are not tracked
  std::size_t max_tracked = 4;              // deformations measured at once (each renders twice a frame)
  int max_frames = 600;                     // a curve that has not reached zero by then ends there
  bool images = true;                       // image error too (needs the game's renderer)
};

class ErrorTracker {
 public:
  explicit ErrorTracker(const ErrorTrackerSettings& settings = {}) : settings_(settings) {}
  ~ErrorTracker();

  // After each game frame that took `frame_ms`: starts a curve for each edit of a large object
  // (ending the object's previous curve) and adds this frame's point to every open curve.
  void after_frame(runtime::Game& game, double frame_ms);
  // The mean over every deformation at each frame since it (a curve that ended at zero counts
  // as zero after), for `strategy`.
  ErrorCurve curve(const std::string& strategy) const;
  std::size_t deformations() const { return closed_.size() + open_.size(); }

 private:
  struct Reference {  // the complete octree of one volume version, and its GPU copy
    std::uint64_t version = 0;
    std::vector<std::uint8_t> solid;  // per voxel: 1 where the volume is solid
    std::unique_ptr<render::GpuVolume> volume;
    std::unique_ptr<render::GpuOctree> octree;
  };
  struct Open {
    runtime::ObjectId object;
    std::vector<ErrorPoint> points;
    double ms = 0.0;
  };
  const Reference& reference(runtime::Game& game, runtime::ObjectId id, const voxel::MaterialVolume& v);
  ErrorPoint measure(runtime::Game& game, Open& o, const voxel::MaterialVolume& v);

  ErrorTrackerSettings settings_;
  std::vector<Open> open_;
  std::vector<std::vector<ErrorPoint>> closed_;
  std::vector<bool> closed_at_zero_;
  std::unordered_map<std::uint64_t, Reference> references_;
};

}  // namespace rubble::replay
