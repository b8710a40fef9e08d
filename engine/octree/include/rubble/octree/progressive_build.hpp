#pragma once
// ProgressiveBuild: an octree build cut into bounded work units (a few thousand voxels or
// nodes each) that can stop and resume between any two of them, publishing each level as
// soon as it is complete so the renderer can draw level k while level k + 1 is built.
//
// It runs the same way on the main thread (run_until a deadline inside the frame), on a
// dedicated worker or on the pool (BuildScheduler). A build reads an immutable snapshot
// through its AlphaReader and carries that snapshot's volume version; the caller never
// publishes a build whose version is older than the volume's. cancel() stops it between units.

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <vector>

#include "rubble/octree/pyramid_builder.hpp"

namespace rubble::octree {

struct ProgressiveSettings {
  std::uint32_t voxels_per_unit = 8192;  // voxel-pass unit: whole brick rows, about this many voxels
  std::uint32_t cells_per_unit = 4096;   // pyramid-reduction unit
  std::uint32_t nodes_per_unit = 256;    // emission unit
};

class ProgressiveBuild {
 public:
  // A full build of the reader's volume.
  ProgressiveBuild(std::shared_ptr<const AlphaReader> reader, const BuildSettings& settings,
                   const ProgressiveSettings& units = {});
  // An incremental build: `builder` holds the pyramid of an earlier version of the same volume;
  // only the bricks `dirty` touches and their ancestors are recomputed, then all levels are
  // emitted again. The builder is taken over (do not share it with another running build).
  // With `previous` (the octree of the version the builder last finished, complete), the
  // result is a copy of it edited in place (OctreeBuilder::edit, one unit, no partial levels):
  // its `last_edit` names the ranges that changed.
  ProgressiveBuild(std::shared_ptr<const AlphaReader> reader, std::shared_ptr<OctreeBuilder> builder,
                   const voxel::DirtyBox& dirty, const ProgressiveSettings& units = {},
                   std::shared_ptr<const Octree> previous = nullptr);

  // Runs one unit. Returns false once the build is complete or cancelled.
  bool step();
  // Runs units until one ends at or after `deadline_ns` (now_ns() clock) or the build is done;
  // returns true when done. Each unit is bounded, so the overrun is at most one unit.
  bool run_until(std::int64_t deadline_ns);
  void run_to_completion();

  void cancel() { cancelled_.store(true, std::memory_order_relaxed); }
  bool cancelled() const { return cancelled_.load(std::memory_order_relaxed); }
  bool done() const { return done_.load(std::memory_order_acquire); }

  std::uint64_t version() const { return version_; }
  std::uint64_t units_done() const { return units_.load(std::memory_order_relaxed); }
  // The newest published octree (levels 0..ready_level), or null before the first level;
  // safe to call from any thread while another runs the build.
  std::shared_ptr<const Octree> latest() const;
  // The pyramid, for the next incremental build once this one is done.
  std::shared_ptr<OctreeBuilder> builder() const { return builder_; }

 private:
  enum class Phase { Bricks, Reduce, Emit, Done };
  void publish();
  void plan_reduce();

  std::shared_ptr<const AlphaReader> reader_;
  std::shared_ptr<OctreeBuilder> builder_;
  ProgressiveSettings units_cfg_;
  std::uint64_t version_ = 0;
  Phase phase_ = Phase::Bricks;

  // Voxel pass: brick rows [row_begin, row_end) of box x range [bx0, bx1), y/z range of the box.
  glm::ivec3 brick_lo_{0}, brick_hi_{0};
  int next_row_ = 0;  // index into the box's (y, z) rows
  // Reduction: level, z-slab cursor, and the box per level.
  int reduce_level_ = -1;
  int reduce_z_ = 0;
  glm::ivec3 reduce_lo_{0}, reduce_hi_{0};

  OctreeEmission emission_;
  std::shared_ptr<const Octree> previous_;
  voxel::DirtyBox dirty_;
  std::atomic<bool> cancelled_{false};
  std::atomic<bool> done_{false};
  std::atomic<std::uint64_t> units_{0};
  mutable std::mutex published_mutex_;
  std::shared_ptr<const Octree> published_;
};

}  // namespace rubble::octree
