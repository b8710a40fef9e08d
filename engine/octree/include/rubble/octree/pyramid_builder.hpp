#pragma once
// OctreeBuilder, the pyramid builder: the production builder's state, kept between builds so
// that an edit only recomputes what it touched. It holds an alpha-sum pyramid: dense sums over the cells that
// overlap the volume for levels 0..L-2 (2 bytes per 4^3 brick at level L-2, so even a
// 1024^3 volume needs only ~38 MB), and under the exact rule each cell's alpha range (min and
// max, 2 bytes more per cell), which decides uniformity and existence. Nodes are then emitted top-down in breadth-first order
// from the pyramid. Under the exact rule the voxel pass also keeps, for each brick whose alphas
// are not all equal, its voxel bits and sub-cell uniformity (9 bytes), so emission never reads
// a voxel; under the study's rule the two bottom levels of a brick are re-read from its 64
// voxels when its node is emitted.
//
// Work is cut into bounded units (brick rows, pyramid levels, emitted levels) so a
// progressive build can stop and resume between any two of them.

#include <array>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "rubble/core/assert.hpp"
#include "rubble/octree/alpha_reader.hpp"
#include "rubble/octree/full_build.hpp"
#include "rubble/octree/octree.hpp"
#include "rubble/voxel/dirty_box.hpp"

namespace rubble::octree {

// An octree being emitted level by level, with what the emitter needs for the next level: the
// cell of each node of the newest level, its parent and its octant (nodes hold no coordinates).
struct OctreeEmission {
  Octree octree;
  std::vector<glm::ivec3> cells;
  std::vector<std::uint32_t> parents;
  std::vector<std::uint8_t> octants;
  std::uint32_t cursor = 0;  // next node of level ready_level to process
  std::vector<glm::ivec3> next_cells;
  std::vector<std::uint32_t> next_parents;
  std::vector<std::uint8_t> next_octants;
  // Re-emission after an edit: the previous octree, the voxels changed since it was built, and
  // for each node of the current (next) level the same node in the previous octree (kNoOld if
  // none) and whether it was a leaf there. Nodes whose cell misses `dirty` are copied.
  static constexpr std::uint32_t kNoOld = 0xffffffffu;
  std::shared_ptr<const Octree> previous;
  voxel::DirtyBox dirty;
  std::vector<std::uint32_t> old_index, next_old_index;
  std::vector<std::uint8_t> old_leaf, next_old_leaf;
  // When set (build_octree's full builds), a brick level processed whole (no previous octree)
  // is decided in parallel over the pool first, into `decided` (one per node); the nodes and
  // bricks are then written in order on the calling thread.
  bool parallel = false;
  struct BrickDecision {  // OctreeBuilder::NodeDecision without the sums (unused at the brick level)
    std::uint64_t brick = 0;
    std::uint8_t exists = 0, leaf_mask = 0;
    bool subdivided = false, needs_brick = false;
  };
  std::vector<BrickDecision> decided;
};

class TreeEditor;

enum class EmitStep { Partial, LevelDone, Complete };

class OctreeBuilder {
 public:
  OctreeBuilder(glm::ivec3 dims, const BuildSettings& settings);

  glm::ivec3 dims() const { return dims_; }
  int max_level() const { return max_level_; }
  int depth() const { return depth_; }
  float threshold() const { return threshold_; }
  SubdivisionRule rule() const { return rule_; }

  // Cells per axis that overlap the volume at level k (0..L-2); bricks are level L-2.
  glm::ivec3 cells_at(int k) const { return level_counts_[static_cast<std::size_t>(k)]; }
  glm::ivec3 brick_counts() const { return brick_counts_; }
  bool bricked() const { return max_level_ >= 2; }

  // --- the pyramid -------------------------------------------------------------------------
  // Brick rows are the units of the voxel pass: row r is (by, bz) = (r % rows_y, r / rows_y).
  int brick_rows() const { return bricked() ? brick_counts_.y * brick_counts_.z : 1; }
  // Pyramid levels to reduce after the voxel pass: L-3 down to 0.
  int reduce_levels() const { return bricked() ? max_level_ - 2 : 0; }
  // Reads the voxels of brick rows [first, end) (x range [bx0, bx1) of each row).
  void compute_brick_rows(const AlphaReader& reader, int first, int end);
  void compute_brick_rows(const AlphaReader& reader, int first, int end, int bx0, int bx1);
  // Recomputes level k's sums from level k + 1 over cells [lo, hi) (default: all); k < L-2.
  void reduce_level(int k);
  void reduce_level(int k, glm::ivec3 lo, glm::ivec3 hi);
  // The whole pyramid from scratch, in parallel over brick rows and cells.
  void compute_all(const AlphaReader& reader);
  // Recomputes only the bricks `box` touches and their ancestors.
  void update(const AlphaReader& reader, const voxel::DirtyBox& box);

  // --- emission ----------------------------------------------------------------------------
  // Starts a new octree: level 0 present.
  void begin_emit(OctreeEmission& out, std::uint64_t volume_version) const;
  // Same, reusing `previous` (complete, same dims and settings) for every node whose cell
  // misses `dirty`, which must hold every voxel changed since `previous` was built.
  void begin_emit(OctreeEmission& out, std::uint64_t volume_version, std::shared_ptr<const Octree> previous,
                  const voxel::DirtyBox& dirty) const;
  // `reader` must read the same voxels the pyramid was computed from.
  // Processes level ready_level: fills its child masks (and its parents' leaf bits) and
  // appends level ready_level + 1 (or the bricks). Returns false once the octree is complete.
  bool emit_next_level(OctreeEmission& out, const AlphaReader& reader) const;
  // Processes at most `max_nodes` nodes of level ready_level: the bounded unit of progressive
  // builds. LevelDone: level ready_level + 1 is now present (ready_level was advanced).
  EmitStep emit_step(OctreeEmission& out, const AlphaReader& reader, std::uint32_t max_nodes) const;
  // begin_emit + emit_next_level until done.
  Octree emit(const AlphaReader& reader) const;
  Octree emit(const AlphaReader& reader, std::shared_ptr<const Octree> previous, const voxel::DirtyBox& dirty) const;

  // In place after `update(reader, dirty)`: rewrites the nodes and bricks of `tree` (complete,
  // built with these settings from the volume before the edit, `dirty` holding every voxel
  // changed since) whose cells touch `dirty`; a sibling group whose size changes moves to a
  // free slot of its size or to the end of `nodes`, its old slot goes to `tree.slack`; when the
  // slack passes a quarter of the arrays the tree is laid out again (breadth_first_copy). The
  // decoded tree is the full rebuild's. Returns what was written (also kept in tree.last_edit).
  // Costs what the box touches: nodes on the paths to it, not the whole array.
  const OctreeEdit& edit(Octree& tree, const AlphaReader& reader, const voxel::DirtyBox& dirty) const;

  // Sum of 8-bit alphas over the cell of level k at `cell` (0 outside the volume); k <= L-2,
  // or any k when L < 2.
  std::uint64_t cell_sum(int k, glm::ivec3 cell) const;
  // Alpha range of the same cell as min | max << 8 (padding counts as 0; a cell outside the
  // volume is 0 | 0); exact rule only.
  std::uint16_t cell_range(int k, glm::ivec3 cell) const;
  // A hint: this brick's kept summaries (range, voxel bits, uniformity) will be read soon
  // (exact rule only).
  void prefetch_brick(glm::ivec3 brick) const;

 private:
  friend class TreeEditor;  // edit.cpp's walk
  // One node's emission decision from the pyramid: whether it is subdivided, which children
  // exist and their alpha sums; at the brick level its sub-cells' leaf bits and brick word.
  struct NodeDecision {
    std::array<std::uint64_t, 8> sums{};
    std::uint8_t exists = 0;
    bool subdivided = false;
    std::uint8_t leaf_mask = 0;    // brick level only
    bool needs_brick = false;      // brick level only: a sub-cell is subdivided
    std::uint64_t brick = 0;
    // The brick level's fields from a BrickDecision (the sums are not used there).
    void set_brick(const OctreeEmission::BrickDecision& b) {
      subdivided = b.subdivided;
      exists = b.exists;
      leaf_mask = b.leaf_mask;
      needs_brick = b.needs_brick;
      brick = b.brick;
    }
  };
  NodeDecision decide(int d, glm::ivec3 cell, bool brick_level, const AlphaReader& reader) const;
  // The same for an existing node of the brick level d = L-2 under the exact rule, from the
  // kept summaries alone (no sums: the brick level's children carry no averages of their own).
  OctreeEmission::BrickDecision decide_brick(int d, glm::ivec3 cell) const;
  // Every node of brick level d decided over the pool into e.decided (a whole level, no
  // previous octree).
  void decide_brick_level(OctreeEmission& e, const AlphaReader& reader, int d) const;
  // A subdivided brick-level node, either rule: its sub-cells' leaf bits and brick word from
  // which sub-cells exist, which are uniform and the brick's voxel bits.
  OctreeEmission::BrickDecision subdivided_brick(std::uint8_t exists, std::uint8_t uniform, std::uint64_t voxels) const;
  // The alpha sums and ranges of the 8 children (level k) of a cell of level k - 1, k <= L-2,
  // bricked, exact rule: cell_sum and cell_range of each, from one base index.
  void child_summaries(int k, glm::ivec3 parent, std::array<std::uint64_t, 8>& sums,
                       std::array<std::uint16_t, 8>& ranges) const;
  // The root node (its average) and whether it is filled drawn as one block.
  Node root_node(bool& filled) const;

  std::size_t brick_index(int bx, int by, int bz) const {
    return (static_cast<std::size_t>(bz) * brick_counts_.y + by) * brick_counts_.x + bx;
  }
  std::size_t cell_index(int k, glm::ivec3 c) const {
    const glm::ivec3 n = level_counts_[static_cast<std::size_t>(k)];
    return (static_cast<std::size_t>(c.z) * n.y + c.y) * n.x + c.x;
  }
  struct SmallCell {
    std::uint64_t sum = 0;
    unsigned lo = 255, hi = 0;
  };
  SmallCell small_cell(int k, glm::ivec3 cell) const;  // L < 2 only
  bool in_level(int k, glm::ivec3 c) const {
    const glm::ivec3 n = level_counts_[static_cast<std::size_t>(k)];
    return c.x < n.x && c.y < n.y && c.z < n.z;
  }

  glm::ivec3 dims_;
  int max_level_;
  int depth_;
  float threshold_;
  SubdivisionRule rule_;
  glm::ivec3 brick_counts_{0};                 // bricks (level L-2 cells) overlapping the volume
  std::vector<glm::ivec3> level_counts_;       // cells per axis overlapping the volume, levels 0..L-2
  std::vector<std::vector<std::uint64_t>> level_sums_;  // levels 0..L-3
  std::vector<std::uint16_t> brick_sums_;      // level L-2: at most 64 * 255
  // Exact rule only: alpha min | max << 8 per cell, levels 0..L-3 and the bricks.
  std::vector<std::vector<std::uint16_t>> level_ranges_;
  std::vector<std::uint16_t> brick_ranges_;
  // Exact rule only, per brick, written for those whose alphas are not all equal: the voxels
  // above the threshold (bit x | y << 2 | z << 4) and which of its 2^3 sub-cells have 8 equal
  // alphas, so that emission never reads the brick again. Not zeroed (DefaultInit), so a
  // sparse volume never touches most of their pages.
  template <class T>
  struct DefaultInit : std::allocator<T> {
    template <class U>
    struct rebind {
      using other = DefaultInit<U>;
    };
    template <class U>
    void construct(U* p) noexcept {
      ::new (static_cast<void*>(p)) U;
    }
    template <class U, class... Args>
    void construct(U* p, Args&&... args) {
      ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
    }
  };
  std::vector<std::uint64_t, DefaultInit<std::uint64_t>> brick_bits_;
  std::vector<std::uint8_t, DefaultInit<std::uint8_t>> brick_uniform_;
  unsigned exists_from_ = 256;  // the smallest alpha above the threshold (256: none)
  std::vector<std::uint8_t> small_alpha_;      // L < 2 only: the alphas of the (at most 8) voxels
};

// Inline: emission asks these for each of a node's 8 children.
inline std::uint64_t OctreeBuilder::cell_sum(int k, glm::ivec3 cell) const {
  if (!bricked()) return small_cell(k, cell).sum;
  const int b = max_level_ - 2;
  RUBBLE_ASSERT(k <= b, "cell_sum: levels below the bricks are read from the voxels");
  if (!in_level(k, cell)) return 0;
  if (k == b) return brick_sums_[brick_index(cell.x, cell.y, cell.z)];
  return level_sums_[static_cast<std::size_t>(k)][cell_index(k, cell)];
}

inline void OctreeBuilder::prefetch_brick(glm::ivec3 brick) const {
  const std::size_t i = brick_index(brick.x, brick.y, brick.z);
  __builtin_prefetch(brick_bits_.data() + i);
  __builtin_prefetch(brick_uniform_.data() + i);
  __builtin_prefetch(brick_ranges_.data() + i);
}

inline std::uint16_t OctreeBuilder::cell_range(int k, glm::ivec3 cell) const {
  RUBBLE_ASSERT(rule_ == SubdivisionRule::Exact, "cell_range: ranges are kept under the exact rule only");
  if (!bricked()) {
    const SmallCell c = small_cell(k, cell);
    return static_cast<std::uint16_t>(c.lo | (c.hi << 8));
  }
  const int b = max_level_ - 2;
  RUBBLE_ASSERT(k <= b, "cell_range: levels below the bricks are read from the voxels");
  if (!in_level(k, cell)) return 0;
  if (k == b) return brick_ranges_[brick_index(cell.x, cell.y, cell.z)];
  return level_ranges_[static_cast<std::size_t>(k)][cell_index(k, cell)];
}

}  // namespace rubble::octree
