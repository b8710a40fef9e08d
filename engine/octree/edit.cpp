// In-place re-emission after an edit (OctreeBuilder::edit): only the nodes whose cells touch
// the dirty box are visited and rewritten; sibling groups that change size move to free slots.

#include <algorithm>

#include <glm/vector_relational.hpp>

#include "octree_math.hpp"
#include "rubble/core/profile.hpp"
#include "rubble/octree/pyramid_builder.hpp"

namespace rubble::octree {
namespace {

using namespace detail;

// Rank of child i among the children in `mask` (its offset from first_child).
inline std::uint32_t rank_of(std::uint8_t mask, int i) {
  return static_cast<std::uint32_t>(__builtin_popcount(mask & (bit8(i) - 1u)));
}

// Sorted, disjoint runs from sorted writes; runs closer than `gap` are merged.
std::vector<IndexRange> merge_ranges(const std::vector<IndexRange>& writes, std::uint32_t gap) {
  std::vector<IndexRange> out;
  for (const IndexRange& w : writes) {
    if (!out.empty() && w.first <= out.back().first + out.back().count + gap) {
      const std::uint32_t end = std::max(out.back().first + out.back().count, w.first + w.count);
      out.back().count = end - out.back().first;
    } else {
      out.push_back(w);
    }
  }
  return out;
}

}  // namespace

// The recursive walk; a class so the allocation state and the write log travel together.
class TreeEditor {
 public:
  TreeEditor(const OctreeBuilder& builder, Octree& tree, const AlphaReader& reader, const voxel::DirtyBox& box,
             std::vector<IndexRange>& node_writes, std::vector<IndexRange>& brick_writes)
      : b_(builder), t_(tree), reader_(reader), box_(box), node_writes_(node_writes), brick_writes_(brick_writes) {}

  bool moved() const { return moved_; }

  // Node j (level d, `cell`) touches the box. It holds what it held before the edit
  // (`was_subdivided`), or, if it is new, a node without children; its average is already
  // right. Rewrites it and what is below it; returns whether it is subdivided now.
  bool refresh(std::uint32_t j, int d, glm::ivec3 cell, bool was_subdivided, const OctreeBuilder::NodeDecision& dec);

  OctreeBuilder::NodeDecision decide(int d, glm::ivec3 cell) const {
    return b_.decide(d, cell, brick_level(d), reader_);
  }

 private:
  bool brick_level(int d) const { return t_.uses_bricks() && d == t_.max_level - 2; }
  bool touches(int d, glm::ivec3 cell) const {
    const int size = 1 << (t_.max_level - d);
    const glm::ivec3 lo = cell * size;
    return !(glm::any(glm::greaterThanEqual(lo, box_.max)) || glm::any(glm::lessThanEqual(lo + size, box_.min)));
  }
  void write_node(std::uint32_t j, const Node& n) {
    if (t_.nodes[j] == n) return;
    t_.nodes[j] = n;
    node_writes_.push_back({j, 1});
  }
  std::uint32_t alloc_group(int size) {
    std::vector<std::uint32_t>& free = t_.slack.free_groups[static_cast<std::size_t>(size)];
    moved_ = true;
    if (!free.empty()) {
      const std::uint32_t at = free.back();
      free.pop_back();
      t_.slack.free_nodes -= static_cast<std::size_t>(size);
      return at;
    }
    const auto at = static_cast<std::uint32_t>(t_.nodes.size());
    t_.nodes.resize(t_.nodes.size() + static_cast<std::size_t>(size));
    return at;
  }
  void free_group(std::uint32_t first, int size) {
    if (size == 0) return;
    moved_ = true;
    t_.slack.free_groups[static_cast<std::size_t>(size)].push_back(first);
    t_.slack.free_nodes += static_cast<std::size_t>(size);
  }
  std::uint32_t alloc_brick() {
    moved_ = true;
    if (!t_.slack.free_bricks.empty()) {
      const std::uint32_t at = t_.slack.free_bricks.back();
      t_.slack.free_bricks.pop_back();
      return at;
    }
    t_.bricks.push_back(0);
    return static_cast<std::uint32_t>(t_.bricks.size() - 1);
  }
  void free_brick(std::uint32_t at) {
    moved_ = true;
    t_.slack.free_bricks.push_back(at);
  }
  // Gives back every slot below node j (level d).
  void free_below(std::uint32_t j, int d, bool subdivided) {
    const Node n = t_.nodes[j];
    if (brick_level(d)) {
      if (n.first_child != kNoBrick) free_brick(n.first_child);
      return;
    }
    if (!subdivided || d + 1 >= t_.node_levels) return;
    for (int i = 0; i < 8; ++i)
      if (n.child_mask & bit8(i)) free_below(n.first_child + rank_of(n.child_mask, i), d + 1, !(n.leaf_mask & bit8(i)));
    free_group(n.first_child, __builtin_popcount(n.child_mask));
  }

  const OctreeBuilder& b_;
  Octree& t_;
  const AlphaReader& reader_;
  voxel::DirtyBox box_;
  std::vector<IndexRange>& node_writes_;
  std::vector<IndexRange>& brick_writes_;
  bool moved_ = false;
};

bool TreeEditor::refresh(std::uint32_t j, int d, glm::ivec3 cell, bool was_subdivided,
                         const OctreeBuilder::NodeDecision& dec) {
  const bool bricks_here = brick_level(d);
  const Node old = t_.nodes[j];
  Node n = old;
  n.child_mask = 0;
  n.leaf_mask = 0;
  if (!dec.subdivided) {
    free_below(j, d, was_subdivided);
    n.first_child = bricks_here ? kNoBrick : 0;
    write_node(j, n);
    return false;
  }
  n.child_mask = dec.exists;
  if (bricks_here) {
    n.leaf_mask = dec.leaf_mask;
    const bool had = old.first_child != kNoBrick;
    if (dec.needs_brick) {
      n.first_child = had ? old.first_child : alloc_brick();
      if (!had || t_.bricks[n.first_child] != dec.brick) {
        t_.bricks[n.first_child] = dec.brick;
        brick_writes_.push_back({n.first_child, 1});
      }
    } else {
      if (had) free_brick(old.first_child);
      n.first_child = kNoBrick;
    }
    write_node(j, n);
    return true;
  }
  // Not the last level: a subdivided node has d < depth.
  const std::uint8_t old_mask = was_subdivided ? old.child_mask : 0;
  const std::uint8_t new_mask = dec.exists;
  const bool child_bricks = brick_level(d + 1);
  std::uint32_t first = was_subdivided ? old.first_child : 0;
  // (Study rule) a node newly subdivided with no child: a full build would point first_child
  // where its level's next group starts, so the array is no longer the canonical one.
  if (new_mask == 0 && !was_subdivided) moved_ = true;
  if (new_mask != old_mask) {
    // Children that are gone give back their slots; the group moves to a slot of its new size.
    for (int i = 0; i < 8; ++i)
      if ((old_mask & ~new_mask) & bit8(i))
        free_below(old.first_child + rank_of(old_mask, i), d + 1, !(old.leaf_mask & bit8(i)));
    const int count = __builtin_popcount(new_mask);
    first = count > 0 ? alloc_group(count) : 0;
    for (int i = 0; i < 8; ++i) {
      if (!(new_mask & bit8(i))) continue;
      Node child;
      child.first_child = child_bricks ? kNoBrick : 0;
      if (old_mask & bit8(i)) child = t_.nodes[old.first_child + rank_of(old_mask, i)];
      t_.nodes[first + rank_of(new_mask, i)] = child;
    }
    free_group(old.first_child, __builtin_popcount(old_mask));
    if (count > 0) node_writes_.push_back({first, static_cast<std::uint32_t>(count)});
  }
  n.first_child = first;
  const std::uint64_t child_voxels = cell_voxels(t_.max_level, d + 1);
  for (int i = 0; i < 8; ++i) {
    if (!(new_mask & bit8(i))) continue;
    const std::uint32_t c = first + rank_of(new_mask, i);
    const glm::ivec3 child_cell = cell * 2 + octant_offset(i);
    const bool existed = (old_mask & bit8(i)) != 0;
    const bool old_leaf = existed && (old.leaf_mask & bit8(i));
    if (existed && !touches(d + 1, child_cell)) {  // untouched: the same subtree
      if (old_leaf) n.leaf_mask = static_cast<std::uint8_t>(n.leaf_mask | bit8(i));
      continue;
    }
    Node child = t_.nodes[c];
    // Its children (or brick) are read next, after its decision: start loading them now.
    if (existed && !old_leaf) {
      if (child_bricks) {
        if (child.first_child != kNoBrick) __builtin_prefetch(&t_.bricks[child.first_child]);
      } else {
        __builtin_prefetch(&t_.nodes[child.first_child]);
      }
    }
    child.average = average_unorm16(dec.sums[static_cast<std::size_t>(i)], child_voxels);
    write_node(c, child);
    const OctreeBuilder::NodeDecision child_dec = decide(d + 1, child_cell);
    if (!refresh(c, d + 1, child_cell, existed && !old_leaf, child_dec))
      n.leaf_mask = static_cast<std::uint8_t>(n.leaf_mask | bit8(i));
  }
  write_node(j, n);
  return true;
}

const OctreeEdit& OctreeBuilder::edit(Octree& tree, const AlphaReader& reader, const voxel::DirtyBox& dirty) const {
  RUBBLE_PROFILE_SCOPE("octree.edit");
  RUBBLE_ASSERT(tree.complete && tree.dims == dims_ && tree.depth == depth_ && tree.threshold == threshold_ &&
                    tree.rule == rule_,
                "OctreeBuilder::edit: the tree must be complete and built with the same settings");
  OctreeEdit& report = tree.last_edit;
  report = OctreeEdit{};
  report.base_serial = tree.layout_serial;
  tree.layout_serial = next_layout_serial();
  tree.volume_version = reader.version();
  const voxel::DirtyBox box = dirty.clamped(dims_);
  if (box.empty()) return report;

  std::vector<IndexRange> node_writes, brick_writes;
  node_writes.reserve(512);
  brick_writes.reserve(256);
  TreeEditor editor(*this, tree, reader, box, node_writes, brick_writes);
  bool filled = false;
  Node root = tree.nodes[0];
  root.average = root_node(filled).average;
  tree.root_filled = filled;
  if (!(root == tree.nodes[0])) {
    tree.nodes[0] = root;
    node_writes.push_back({0, 1});
  }
  tree.root_subdivided = editor.refresh(0, 0, glm::ivec3(0), tree.root_subdivided, editor.decide(0, glm::ivec3(0)));
  if (editor.moved()) tree.breadth_first = false;

  const std::size_t slack_bricks = tree.slack.free_bricks.size();
  if (tree.slack.free_nodes * 4 > tree.nodes.size() + 256 || slack_bricks * 4 > tree.bricks.size() + 256) {
    // Too much of the arrays is free: lay the tree out again (every element is written).
    const std::uint64_t base = report.base_serial;
    tree = breadth_first_copy(tree);
    OctreeEdit& again = tree.last_edit;
    again.base_serial = base;
    again.compacted = true;
    again.nodes_written = tree.nodes.size();
    again.bricks_written = tree.bricks.size();
    again.node_ranges = {{0, static_cast<std::uint32_t>(tree.nodes.size())}};
    if (!tree.bricks.empty()) again.brick_ranges = {{0, static_cast<std::uint32_t>(tree.bricks.size())}};
    return again;
  }
  // Distinct elements written (a node can be written twice: its average, then its masks).
  const auto by_first = [](const IndexRange& a, const IndexRange& b) { return a.first < b.first; };
  std::sort(node_writes.begin(), node_writes.end(), by_first);
  std::sort(brick_writes.begin(), brick_writes.end(), by_first);
  const std::vector<IndexRange> nodes = merge_ranges(node_writes, 0), bricks = merge_ranges(brick_writes, 0);
  for (const IndexRange& w : nodes) report.nodes_written += w.count;
  for (const IndexRange& w : bricks) report.bricks_written += w.count;
  report.node_ranges = merge_ranges(nodes, OctreeEdit::kRangeGap);
  report.brick_ranges = merge_ranges(bricks, OctreeEdit::kRangeGap);
  return report;
}

}  // namespace rubble::octree
