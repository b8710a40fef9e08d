#include "rubble/octree/progressive_build.hpp"

#include <algorithm>

#include <glm/common.hpp>

#include "octree_math.hpp"
#include "rubble/core/clock.hpp"
#include "rubble/core/profile.hpp"

namespace rubble::octree {

using namespace detail;

ProgressiveBuild::ProgressiveBuild(std::shared_ptr<const AlphaReader> reader, const BuildSettings& settings,
                                   const ProgressiveSettings& units)
    : reader_(std::move(reader)), units_cfg_(units) {
  RUBBLE_ASSERT(reader_ != nullptr, "ProgressiveBuild needs a reader");
  builder_ = std::make_shared<OctreeBuilder>(reader_->dims(), settings);
  version_ = reader_->version();
  if (builder_->bricked()) brick_hi_ = builder_->brick_counts();
}

ProgressiveBuild::ProgressiveBuild(std::shared_ptr<const AlphaReader> reader, std::shared_ptr<OctreeBuilder> builder,
                                   const voxel::DirtyBox& dirty, const ProgressiveSettings& units,
                                   std::shared_ptr<const Octree> previous)
    : reader_(std::move(reader)), builder_(std::move(builder)), units_cfg_(units), previous_(std::move(previous)) {
  RUBBLE_ASSERT(reader_ != nullptr && builder_ != nullptr, "ProgressiveBuild needs a reader and a builder");
  RUBBLE_ASSERT(reader_->dims() == builder_->dims(), "incremental build of a volume of other dims");
  version_ = reader_->version();
  const voxel::DirtyBox box = dirty.clamped(builder_->dims());
  dirty_ = box;
  if (builder_->bricked() && !box.empty()) {
    brick_lo_ = box.min / 4;
    brick_hi_ = ceil_div(box.max, 4);
  }
  if (box.empty()) phase_ = Phase::Emit;  // nothing changed: only re-emit (new version)
}

std::shared_ptr<const Octree> ProgressiveBuild::latest() const {
  std::lock_guard lock(published_mutex_);
  return published_;
}

void ProgressiveBuild::publish() {
  auto snapshot = std::make_shared<const Octree>(emission_.octree);
  std::lock_guard lock(published_mutex_);
  published_ = std::move(snapshot);
}

void ProgressiveBuild::plan_reduce() {
  phase_ = Phase::Reduce;
  reduce_level_ = builder_->bricked() ? builder_->max_level() - 3 : -1;
  reduce_lo_ = brick_lo_;
  reduce_hi_ = brick_hi_;
  if (reduce_level_ >= 0) {
    reduce_lo_ = reduce_lo_ / 2;
    reduce_hi_ = glm::min(ceil_div(reduce_hi_, 2), builder_->cells_at(reduce_level_));
    reduce_z_ = reduce_lo_.z;
  }
}

bool ProgressiveBuild::step() {
  if (cancelled() || phase_ == Phase::Done) return false;
  RUBBLE_PROFILE_SCOPE("octree.unit");
  units_.fetch_add(1, std::memory_order_relaxed);
  switch (phase_) {
    case Phase::Bricks: {
      if (!builder_->bricked()) {
        builder_->compute_brick_rows(*reader_, 0, 1);
        plan_reduce();
        break;
      }
      const int ny = brick_hi_.y - brick_lo_.y, nz = brick_hi_.z - brick_lo_.z;
      const int row_voxels = std::max(1, (brick_hi_.x - brick_lo_.x) * 64);
      const int rows_per_unit = std::max(1, static_cast<int>(units_cfg_.voxels_per_unit) / row_voxels);
      const int end = std::min(ny * nz, next_row_ + rows_per_unit);
      for (int r = next_row_; r < end; ++r) {
        const int by = brick_lo_.y + r % ny, bz = brick_lo_.z + r / ny;
        const int row = bz * builder_->brick_counts().y + by;
        builder_->compute_brick_rows(*reader_, row, row + 1, brick_lo_.x, brick_hi_.x);
      }
      next_row_ = end;
      if (next_row_ >= ny * nz) plan_reduce();
      break;
    }
    case Phase::Reduce: {
      if (reduce_level_ < 0) {
        if (previous_ && previous_->complete) {
          // An edit of a complete tree: rewrite a copy of it in place, in one unit (it touches
          // only the nodes above the dirty box), so the GPU copy needs only the written ranges.
          auto edited = std::make_shared<Octree>(*previous_);
          builder_->edit(*edited, *reader_, dirty_);
          {
            std::lock_guard lock(published_mutex_);
            published_ = std::move(edited);
          }
          phase_ = Phase::Done;
          done_.store(true, std::memory_order_release);
          break;
        }
        phase_ = Phase::Emit;
        builder_->begin_emit(emission_, version_, previous_, dirty_);
        publish();
        break;
      }
      const int nx = reduce_hi_.x - reduce_lo_.x, ny = reduce_hi_.y - reduce_lo_.y;
      const int slab = std::max(1, static_cast<int>(units_cfg_.cells_per_unit) / std::max(1, nx * ny));
      const int z_end = std::min(reduce_hi_.z, reduce_z_ + slab);
      builder_->reduce_level(reduce_level_, glm::ivec3(reduce_lo_.x, reduce_lo_.y, reduce_z_),
                             glm::ivec3(reduce_hi_.x, reduce_hi_.y, z_end));
      reduce_z_ = z_end;
      if (reduce_z_ >= reduce_hi_.z) {
        if (--reduce_level_ >= 0) {
          reduce_lo_ = reduce_lo_ / 2;
          reduce_hi_ = glm::min(ceil_div(reduce_hi_, 2), builder_->cells_at(reduce_level_));
          reduce_z_ = reduce_lo_.z;
        }
      }
      break;
    }
    case Phase::Emit: {
      if (emission_.octree.nodes.empty()) {  // incremental build with nothing to recompute
        builder_->begin_emit(emission_, version_, previous_, dirty_);
        publish();
        break;
      }
      const EmitStep s = builder_->emit_step(emission_, *reader_, units_cfg_.nodes_per_unit);
      if (s == EmitStep::Partial) break;
      publish();
      if (s == EmitStep::Complete) {
        phase_ = Phase::Done;
        done_.store(true, std::memory_order_release);
      }
      break;
    }
    case Phase::Done: break;
  }
  return phase_ != Phase::Done;
}

bool ProgressiveBuild::run_until(std::int64_t deadline_ns) {
  while (now_ns() < deadline_ns && step()) {
  }
  return done();
}

void ProgressiveBuild::run_to_completion() {
  while (step()) {
  }
}

}  // namespace rubble::octree
