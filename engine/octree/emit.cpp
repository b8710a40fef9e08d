// Top-down, breadth-first emission of the octree's nodes from the builder's pyramid.

#include <algorithm>
#include <array>

#include <glm/vector_relational.hpp>

#include "rubble/core/parallel.hpp"
#include "rubble/core/profile.hpp"
#include "octree_math.hpp"
#include "rubble/octree/pyramid_builder.hpp"

namespace rubble::octree {
namespace {

using namespace detail;

// The bottom two levels of one 4^3 brick, from its 64 alphas.
struct BrickDetail {
  std::array<std::uint64_t, 8> sub_sums{};  // the 2^3 sub-cells (level L-1)
  std::uint8_t uniform = 0xff;              // bit i: sub-cell i's 8 alphas are equal
  std::uint64_t voxel_bits = 0;             // bit = voxel above the threshold
};

BrickDetail brick_detail(const AlphaReader& reader, glm::ivec3 brick, float threshold) {
  std::array<std::uint8_t, 64> a;
  reader.read_brick(brick, a.data());
  BrickDetail b;
  for (int i = 0; i < 64; ++i) {
    const int sub = ((i >> 1) & 1) | (((i >> 3) & 1) << 1) | (((i >> 5) & 1) << 2);
    b.sub_sums[static_cast<std::size_t>(sub)] += a[static_cast<std::size_t>(i)];
    if (exists_at(a[static_cast<std::size_t>(i)], 1, threshold)) b.voxel_bits |= std::uint64_t{1} << i;
  }
  for (int s = 0; s < 8; ++s) {
    const int base = (s & 1) * 2 + ((s >> 1) & 1) * 8 + ((s >> 2) & 1) * 32;
    for (int v = 1; v < 8; ++v) {
      const int idx = base + (v & 1) + ((v >> 1) & 1) * 4 + ((v >> 2) & 1) * 16;
      if (a[static_cast<std::size_t>(idx)] != a[static_cast<std::size_t>(base)]) {
        b.uniform = static_cast<std::uint8_t>(b.uniform & ~(1u << s));
        break;
      }
    }
  }
  return b;
}


// Parent `parent` gets child `octant` as a leaf.
void mark_leaf_child(Octree& out, std::uint32_t parent, std::uint8_t octant) {
  Node& p = out.nodes[parent];
  p.leaf_mask = static_cast<std::uint8_t>(p.leaf_mask | bit8(octant));
}

// A subdivided node of the brick level: its sub-cells (level L-1) and, when one of them is
// subdivided, its brick word. `Decision` is NodeDecision or OctreeEmission::BrickDecision.
template <class Decision>
void write_brick_node(Octree& out, Node& node, const Decision& dec) {
  node.child_mask = dec.exists;
  node.leaf_mask = dec.leaf_mask;
  node.first_child = kNoBrick;
  if (dec.needs_brick) {
    node.first_child = static_cast<std::uint32_t>(out.bricks.size());
    out.bricks.push_back(dec.brick);
  }
}

// Writes a brick level decided in parallel (nodes [begin, begin + decided.size()), no previous
// tree) in order: the same nodes, bricks and parent leaf bits as emit_step's general loop,
// without its per-node tests for a previous tree, the root and the level's kind.
void write_decided_bricks(Octree& out, std::uint32_t begin, const std::vector<OctreeEmission::BrickDecision>& decided,
                          const std::vector<std::uint32_t>& parents, const std::vector<std::uint8_t>& octants) {
  for (std::size_t i = 0; i < decided.size(); ++i) {
    const OctreeEmission::BrickDecision& b = decided[i];
    Node& node = out.nodes[begin + i];
    if (b.subdivided) {
      write_brick_node(out, node, b);
    } else {
      node.child_mask = 0;
      node.leaf_mask = 0;
      node.first_child = kNoBrick;
      mark_leaf_child(out, parents[i], octants[i]);
    }
  }
}

}  // namespace

void OctreeBuilder::child_summaries(int k, glm::ivec3 parent, std::array<std::uint64_t, 8>& sums,
                                    std::array<std::uint16_t, 8>& ranges) const {
  const glm::ivec3 n = level_counts_[static_cast<std::size_t>(k)];
  const glm::ivec3 c = parent * 2;
  const bool from_bricks = k == max_level_ - 2;
  const std::uint16_t* rg = from_bricks ? brick_ranges_.data() : level_ranges_[static_cast<std::size_t>(k)].data();
  const std::size_t base = (static_cast<std::size_t>(c.z) * n.y + c.y) * n.x + c.x;
  const std::size_t sy = static_cast<std::size_t>(n.x), sz = static_cast<std::size_t>(n.x) * n.y;
  const bool inside = c.x + 1 < n.x && c.y + 1 < n.y && c.z + 1 < n.z;
  for (int i = 0; i < 8; ++i) {
    const int ox = i & 1, oy = (i >> 1) & 1, oz = (i >> 2) & 1;
    if (!inside && (c.x + ox >= n.x || c.y + oy >= n.y || c.z + oz >= n.z)) {
      sums[static_cast<std::size_t>(i)] = 0;  // outside the volume
      ranges[static_cast<std::size_t>(i)] = 0;
      continue;
    }
    const std::size_t ci = base + static_cast<std::size_t>(ox) + oy * sy + oz * sz;
    sums[static_cast<std::size_t>(i)] = from_bricks ? brick_sums_[ci] : level_sums_[static_cast<std::size_t>(k)][ci];
    ranges[static_cast<std::size_t>(i)] = rg[ci];
  }
}

OctreeEmission::BrickDecision OctreeBuilder::decide_brick(int d, glm::ivec3 cell) const {
  // A cell outside the volume has range 0 (cell_range): never subdivided.
  if (cell.x >= brick_counts_.x || cell.y >= brick_counts_.y || cell.z >= brick_counts_.z) return {};
  const std::size_t i = brick_index(cell.x, cell.y, cell.z);
  const std::uint16_t range = brick_ranges_[i];
  const unsigned lo = range & 0xffu, hi = range >> 8;
  // A leaf when uniform (one alpha) or when no voxel is above the threshold.
  if (!(d < depth_ && lo != hi && hi >= exists_from_)) return {};
  // The kept bits: no voxel is read again.
  const std::uint64_t voxels = brick_bits_[i];
  return subdivided_brick(sub_cells_any(voxels), brick_uniform_[i], voxels);
}

OctreeEmission::BrickDecision OctreeBuilder::subdivided_brick(std::uint8_t exists, std::uint8_t uniform,
                                                              std::uint64_t voxels) const {
  // An existing sub-cell is subdivided (its voxels go to the brick word) unless it is
  // uniform or the tree stops above the voxels.
  const std::uint8_t subdivided_cells = depth_ >= max_level_ ? static_cast<std::uint8_t>(exists & ~uniform) : 0;
  return {voxels & sub_cells_mask(subdivided_cells), exists, static_cast<std::uint8_t>(exists & ~subdivided_cells), true,
          subdivided_cells != 0};
}


OctreeBuilder::NodeDecision OctreeBuilder::decide(int d, glm::ivec3 cell, bool brick_level,
                                                  const AlphaReader& reader) const {
  if (rule_ == SubdivisionRule::Exact && brick_level && bricked()) {
    NodeDecision r;
    r.set_brick(decide_brick(d, cell));
    return r;
  }
  // The 8 would-be children: their alpha sums (for the averages) and which exist; whether
  // this node is subdivided.
  NodeDecision r;
  std::array<std::uint64_t, 8>& sums = r.sums;
  std::uint8_t exists = 0;
  BrickDetail detail;
  bool subdivided = false;
  const std::uint64_t child_voxels = d < max_level_ ? cell_voxels(max_level_, d + 1) : 1;
  if (rule_ == SubdivisionRule::Exact) {
    // A leaf when uniform (one alpha) or when no voxel is above the threshold.
    const std::uint16_t range = cell_range(d, cell);
    const unsigned lo = range & 0xffu, hi = range >> 8;
    subdivided = d < depth_ && lo != hi && hi >= exists_from_;
    if (subdivided && !bricked()) {
      for (int i = 0; i < 8; ++i) {
        const glm::ivec3 c = cell * 2 + octant_offset(i);
        sums[static_cast<std::size_t>(i)] = cell_sum(d + 1, c);
        if ((cell_range(d + 1, c) >> 8) >= exists_from_) exists |= bit8(i);
      }
    } else if (subdivided) {
      std::array<std::uint16_t, 8> ranges;
      child_summaries(d + 1, cell, sums, ranges);
      for (int i = 0; i < 8; ++i)
        if ((ranges[static_cast<std::size_t>(i)] >> 8) >= exists_from_) exists |= bit8(i);
    }
  } else {
    if (brick_level && d < depth_) {
      detail = brick_detail(reader, cell, threshold_);
      sums = detail.sub_sums;
    } else if (d < depth_) {
      for (int i = 0; i < 8; ++i) sums[static_cast<std::size_t>(i)] = cell_sum(d + 1, cell * 2 + octant_offset(i));
    }
    subdivided = d < depth_ && !std::all_of(sums.begin(), sums.end(), [&](std::uint64_t s) { return s == sums[0]; });
    for (int i = 0; i < 8; ++i)
      if (exists_at(sums[static_cast<std::size_t>(i)], child_voxels, threshold_)) exists |= bit8(i);
  }
  r.subdivided = subdivided;
  r.exists = exists;
  if (subdivided && brick_level) r.set_brick(subdivided_brick(exists, detail.uniform, detail.voxel_bits));
  return r;
}

Node OctreeBuilder::root_node(bool& filled) const {
  Node root;
  root.average = average_unorm16(cell_sum(0, glm::ivec3(0)), cell_voxels(max_level_, 0));
  filled = rule_ == SubdivisionRule::Exact ? exists_at(cell_range(0, glm::ivec3(0)) >> 8, 1, threshold_)
                                           : root.average > static_cast<std::uint32_t>(threshold_ * 65535.0f);
  return root;
}

void OctreeBuilder::begin_emit(OctreeEmission& e, std::uint64_t volume_version) const {
  Octree& out = e.octree;
  out = Octree{};
  out.dims = dims_;
  out.max_level = max_level_;
  out.depth = depth_;
  out.threshold = threshold_;
  out.rule = rule_;
  out.volume_version = volume_version;
  out.node_levels = out.uses_bricks() ? max_level_ - 1 : depth_ + 1;
  out.layout_serial = next_layout_serial();
  out.nodes.push_back(root_node(out.root_filled));
  out.level_begin = {0, 1};
  out.ready_level = 0;
  out.complete = false;
  e.cells.assign(1, glm::ivec3(0));
  e.parents.assign(1, 0);
  e.octants.assign(1, 0);
  e.cursor = 0;
  e.next_cells.clear();
  e.next_parents.clear();
  e.next_octants.clear();
  e.previous = nullptr;
  e.dirty = {};
  e.old_index.clear();
  e.old_leaf.clear();
  e.next_old_index.clear();
  e.next_old_leaf.clear();
}

void OctreeBuilder::begin_emit(OctreeEmission& e, std::uint64_t volume_version, std::shared_ptr<const Octree> previous,
                               const voxel::DirtyBox& dirty) const {
  begin_emit(e, volume_version);
  if (!previous) return;
  RUBBLE_ASSERT(previous->complete && previous->dims == dims_ && previous->depth == depth_ &&
                    previous->threshold == threshold_ && previous->rule == rule_,
                "begin_emit: the previous octree must be complete and built with the same settings");
  e.previous = std::move(previous);
  e.dirty = dirty.clamped(dims_);
  e.old_index.assign(1, 0);
  e.old_leaf.assign(1, e.previous->root_subdivided ? 0 : 1);
}

bool OctreeBuilder::emit_next_level(OctreeEmission& e, const AlphaReader& reader) const {
  EmitStep step;
  while ((step = emit_step(e, reader, 0xffffffffu)) == EmitStep::Partial) {
  }
  return step == EmitStep::LevelDone;
}

namespace {

// Whether a cell of `cell_size` voxels at `cell` misses the voxels changed since the previous
// octree (all of it when nothing changed).
bool cell_unchanged(glm::ivec3 cell, int cell_size, const voxel::DirtyBox& dirty) {
  const glm::ivec3 lo = cell * cell_size;
  return dirty.empty() || glm::any(glm::greaterThanEqual(lo, dirty.max)) ||
         glm::any(glm::lessThanEqual(lo + cell_size, dirty.min));
}

// Node j (of level d starting at `begin`) as node `old` of the previous octree was, nothing
// under its cell having changed: the node copied and its old children queued (at the brick
// level, its brick copied).
void copy_unchanged_node(OctreeEmission& e, std::uint32_t begin, std::uint32_t j, std::uint32_t old, int d,
                         bool brick_level) {
  Octree& out = e.octree;
  const Octree& prev = *e.previous;
  const glm::ivec3 cell = e.cells[j - begin];
  const Node& o = prev.nodes[old];
  const bool leaf = e.old_leaf[j - begin] != 0;
  Node& node = out.nodes[j];
  node.child_mask = o.child_mask;
  node.leaf_mask = o.leaf_mask;
  node.first_child = brick_level ? kNoBrick : 0;
  if (d == 0) out.root_subdivided = !leaf;
  else if (leaf) mark_leaf_child(out, e.parents[j - begin], e.octants[j - begin]);
  if (leaf) return;
  if (brick_level) {
    if (o.first_child != kNoBrick) {
      node.first_child = static_cast<std::uint32_t>(out.bricks.size());
      out.bricks.push_back(prev.bricks[o.first_child]);
    }
    return;
  }
  node.first_child = static_cast<std::uint32_t>(out.nodes.size());
  const std::uint8_t mask = o.child_mask, leaves = o.leaf_mask;
  std::uint32_t oc = o.first_child;
  for (int i = 0; i < 8; ++i) {
    if (!(mask & bit8(i))) continue;
    Node child;
    child.average = prev.nodes[oc].average;
    out.nodes.push_back(child);
    e.next_cells.push_back(cell * 2 + octant_offset(i));
    e.next_parents.push_back(j);
    e.next_octants.push_back(static_cast<std::uint8_t>(i));
    e.next_old_index.push_back(oc++);
    e.next_old_leaf.push_back((leaves & bit8(i)) ? 1 : 0);
  }
}

// The children of a decided, subdivided node j (cell `cell`) appended as the next level's
// nodes, in octant order, with their averages from `sums` (cells of 2^child_shift voxels) and,
// re-emitting, the same children in the previous octree (old_node: the node there, if it was
// subdivided).
void push_children(OctreeEmission& e, std::uint32_t j, glm::ivec3 cell, std::uint8_t child_mask,
                   const std::array<std::uint64_t, 8>& sums, int child_shift, const Node* old_node) {
  Octree& out = e.octree;
  for (int i = 0; i < 8; ++i) {
    if (!(child_mask & bit8(i))) continue;
    Node child;
    child.average = average_unorm16_pow2(sums[static_cast<std::size_t>(i)], child_shift);
    out.nodes.push_back(child);
    e.next_cells.push_back(cell * 2 + octant_offset(i));
    e.next_parents.push_back(j);
    e.next_octants.push_back(static_cast<std::uint8_t>(i));
    if (e.previous) {
      if (old_node && (old_node->child_mask & bit8(i))) {
        const int rank = __builtin_popcount(old_node->child_mask & (bit8(i) - 1u));
        e.next_old_index.push_back(old_node->first_child + static_cast<std::uint32_t>(rank));
        e.next_old_leaf.push_back((old_node->leaf_mask & bit8(i)) ? 1 : 0);
      } else {
        e.next_old_index.push_back(OctreeEmission::kNoOld);
        e.next_old_leaf.push_back(0);
      }
    }
  }
}

// Level d is written: the next level's nodes become the current ones.
void start_next_level(OctreeEmission& e, int d) {
  Octree& out = e.octree;
  out.level_begin.push_back(static_cast<std::uint32_t>(out.nodes.size()));
  out.ready_level = d + 1;
  std::swap(e.cells, e.next_cells);
  std::swap(e.parents, e.next_parents);
  std::swap(e.octants, e.next_octants);
  std::swap(e.old_index, e.next_old_index);
  std::swap(e.old_leaf, e.next_old_leaf);
  e.next_cells.clear();
  e.next_parents.clear();
  e.next_octants.clear();
  e.next_old_index.clear();
  e.next_old_leaf.clear();
}

}  // namespace

void OctreeBuilder::decide_brick_level(OctreeEmission& e, const AlphaReader& reader, int d) const {
  const Octree& out = e.octree;
  const std::uint32_t begin = out.level_begin[static_cast<std::size_t>(d)];
  const std::uint32_t end = out.level_begin[static_cast<std::size_t>(d) + 1];
  constexpr std::uint32_t kPrefetchAhead = 8;
  e.decided.resize(end - begin);
  parallel_for(0, static_cast<int>(end - begin), 512, [&](int first, int last) {
    for (int i = first; i < last; ++i) {
      // The kept summaries of a brick level node are cache misses (bricks at places the row
      // order of the voxel pass did not leave in cache): ask for them some nodes ahead.
      if (rule_ == SubdivisionRule::Exact && i + static_cast<int>(kPrefetchAhead) < last)
        prefetch_brick(e.cells[static_cast<std::size_t>(i) + kPrefetchAhead]);
      const glm::ivec3 cell = e.cells[static_cast<std::size_t>(i)];
      if (rule_ == SubdivisionRule::Exact) {
        e.decided[static_cast<std::size_t>(i)] = decide_brick(d, cell);
        continue;
      }
      const NodeDecision dec = decide(d, cell, true, reader);
      e.decided[static_cast<std::size_t>(i)] = {dec.brick, dec.exists, dec.leaf_mask, dec.subdivided, dec.needs_brick};
    }
  });
}

EmitStep OctreeBuilder::emit_step(OctreeEmission& e, const AlphaReader& reader, std::uint32_t max_nodes) const {
  RUBBLE_PROFILE_SCOPE("octree.emit");
  Octree& out = e.octree;
  if (out.complete) return EmitStep::Complete;
  const int d = out.ready_level;
  const bool brick_level = out.uses_bricks() && d == max_level_ - 2;
  const bool last_level = brick_level || d + 1 >= out.node_levels;
  const std::uint32_t begin = out.level_begin[static_cast<std::size_t>(d)];
  const std::uint32_t end = out.level_begin[static_cast<std::size_t>(d) + 1];
  const int child_shift = d < max_level_ ? 3 * (max_level_ - d - 1) : 0;  // child cells hold 2^child_shift voxels

  const std::uint32_t stop = end - begin - e.cursor > max_nodes ? begin + e.cursor + max_nodes : end;
  const Octree* prev = e.previous.get();
  const int cell_size = 1 << (max_level_ - d);
  // The brick level's decisions (most of the nodes, each reading its brick's kept bits at a
  // place the breadth-first order does not predict) in parallel, when the level goes whole.
  constexpr std::uint32_t kParallelNodes = 2048;
  if (e.parallel && brick_level && !prev && e.cursor == 0 && stop == end && end - begin >= kParallelNodes) {
    decide_brick_level(e, reader, d);
    // The brick level is the last: the tree is complete once it is written.
    write_decided_bricks(out, begin, e.decided, e.parents, e.octants);
    e.cursor = 0;
    out.complete = true;
    return EmitStep::Complete;
  }
  for (std::uint32_t j = begin + e.cursor; j < stop; ++j) {
    const glm::ivec3 cell = e.cells[j - begin];
    const std::uint32_t old = prev ? e.old_index[j - begin] : OctreeEmission::kNoOld;
    if (old != OctreeEmission::kNoOld && cell_unchanged(cell, cell_size, e.dirty)) {
      copy_unchanged_node(e, begin, j, old, d, brick_level);
      continue;
    }
    const NodeDecision dec = decide(d, cell, brick_level, reader);
    Node& node = out.nodes[j];
    node.child_mask = 0;
    node.leaf_mask = 0;
    node.first_child = brick_level ? kNoBrick : 0;
    if (d == 0) {
      out.root_subdivided = dec.subdivided;
    } else if (!dec.subdivided) {
      mark_leaf_child(out, e.parents[j - begin], e.octants[j - begin]);
    }
    if (!dec.subdivided) continue;
    node.child_mask = dec.exists;
    if (brick_level) {
      // The children are the brick's 2^3 sub-cells (level L-1); theirs are its voxels.
      write_brick_node(out, node, dec);
      continue;
    }
    // Level d + 1 follows level d in the array, children in octant order.
    node.first_child = static_cast<std::uint32_t>(out.nodes.size());
    // The same children in the previous octree, if this node existed there and was subdivided.
    const Node* old_node = (prev && old != OctreeEmission::kNoOld && !e.old_leaf[j - begin]) ? &prev->nodes[old] : nullptr;
    // By value: `node` dangles once children are pushed.
    push_children(e, j, cell, node.child_mask, dec.sums, child_shift, old_node);
  }
  e.cursor = stop - begin;
  if (stop < end) return EmitStep::Partial;
  e.cursor = 0;
  if (last_level) {
    out.complete = true;
    return EmitStep::Complete;
  }
  start_next_level(e, d);
  return EmitStep::LevelDone;
}

Octree OctreeBuilder::emit(const AlphaReader& reader) const { return emit(reader, nullptr, {}); }

Octree OctreeBuilder::emit(const AlphaReader& reader, std::shared_ptr<const Octree> previous,
                           const voxel::DirtyBox& dirty) const {
  OctreeEmission e;
  begin_emit(e, reader.version(), std::move(previous), dirty);
  while (emit_next_level(e, reader)) {
  }
  return std::move(e.octree);
}

}  // namespace rubble::octree
