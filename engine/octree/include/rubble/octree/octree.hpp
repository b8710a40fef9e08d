#pragma once
// The production octree: linear, pointer-free and GPU-ready. The GPU ray caster reads these
// arrays as they are (docs/octree.md, "Layout (what the GPU reads)").
//
// Geometry. A volume of dims (X, Y, Z) sits in the cube of side P = 2^L, L = ceil(log2(max
// dim)), anchored at voxel (0, 0, 0); voxels outside the volume are empty. Level d has cells of
// P / 2^d voxels; level L cells are single voxels.
//
// Meaning. The root always exists. Under the exact rule (the default), a node at level d <
// depth is a leaf when its content is uniform: every voxel of its cell has the same alpha, or
// none is above the threshold; otherwise it is subdivided and a child exists only if one of
// its voxels has alpha above the threshold. So the tree at full depth reproduces the volume
// voxel for voxel: a leaf's average is the alpha of each of its voxels, and a missing child
// holds no voxel above the threshold. Under the 2011 study's rule (`SubdivisionRule::Study`,
// what the seed builders implement) a node is a leaf when its 8 would-be children have the
// same average alpha, and a child exists if its average alpha is above the threshold: lossy,
// and every object with the symmetry of the eight octants collapses into its root. Nodes at
// the requested depth are leaves under both rules. Average alpha is the mean, over the cell's
// P^3/8^d voxels (padding counts as 0), of the transfer function's 8-bit alpha of each voxel.
//
// Layout. `nodes` holds levels 0..node_levels-1 contiguously in breadth-first order
// (`level_begin[d]` is the first node of level d); the children of a node are stored together,
// in octant order (bit i = x | y << 1 | z << 2), and only those that exist. When the tree
// reaches the bottom two levels (depth >= L - 1 and L >= 2), they are packed as bit bricks: a
// node of level L-2 (a 4^3 cell) keeps its child and leaf masks for level L-1, and, if it has
// any subdivided child, `first_child` indexes `bricks`, a 64-bit word with one bit per voxel
// (bit = x | y << 2 | z << 4 within the 4^3 cell) for the level-L nodes that exist.
//
// After an in-place edit (OctreeBuilder::edit) the layout is no longer breadth-first: the
// casters need only that a node's children sit together in octant order at `first_child`, so
// an edit rewrites the nodes whose cells it touches where they are and puts a sibling group
// whose size changed into a free slot of that size (or at the end), leaving the old slot on a
// free list (`OctreeSlack`). `breadth_first` says whether `level_begin` still describes the
// array; `breadth_first_copy` gives the canonical layout (what a full build emits).

#include <array>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

namespace rubble::octree {

// 8 bytes: the GPU reads it as a uvec2.
struct Node {
  std::uint32_t first_child = 0;  // index of the first child in `nodes` (or in `bricks`, at level L-2)
  std::uint8_t child_mask = 0;    // bit i: child i exists
  std::uint8_t leaf_mask = 0;     // bit i: child i exists and is not subdivided
  std::uint16_t average = 0;      // average alpha as unorm16 (0..65535 = 0..1)
  bool operator==(const Node&) const = default;
};
static_assert(sizeof(Node) == 8, "Node must stay 8 bytes: the GPU reads it as a uvec2");

inline constexpr std::uint32_t kNoBrick = 0xffffffffu;

// Unused slots left in `nodes` and `bricks` by in-place edits, for the next edits to reuse:
// free_groups[s] holds the first index of free runs of s nodes (1..8), free_bricks free
// brick words. Free slots hold stale data the casters never reach.
struct OctreeSlack {
  std::array<std::vector<std::uint32_t>, 9> free_groups;
  std::vector<std::uint32_t> free_bricks;
  std::size_t free_nodes = 0;  // sum over free_groups of s * size
  bool operator==(const OctreeSlack&) const = default;
};

// A run [first, first + count) of `nodes` or `bricks`.
struct IndexRange {
  std::uint32_t first = 0;
  std::uint32_t count = 0;
  bool operator==(const IndexRange&) const = default;
};

// What an in-place edit (OctreeBuilder::edit) wrote, so that a copy of the tree before it (a
// GPU buffer) is brought up to date by these ranges alone: sorted, disjoint, runs less than
// kRangeGap elements apart merged (one upload call instead of two for a few bytes more).
struct OctreeEdit {
  static constexpr std::uint32_t kRangeGap = 32;
  std::uint64_t base_serial = 0;  // `layout_serial` of the tree that was edited
  std::vector<IndexRange> node_ranges, brick_ranges;
  std::size_t nodes_written = 0, bricks_written = 0;  // elements changed (before merging ranges)
  bool compacted = false;  // the slack grew too large: the tree was laid out again, all of it written
  std::size_t upload_bytes() const;
};

// When a node is a leaf and when a child exists (see the header comment).
enum class SubdivisionRule : std::uint8_t {
  Exact = 0,  // leaf iff uniform; child iff one of its voxels is above the threshold
  Study = 1,  // the 2011 study's: leaf iff the 8 children's averages are equal; child iff its average is above
};
// "exact" / "study".
const char* subdivision_rule_name(SubdivisionRule rule);

struct Octree {
  glm::ivec3 dims{0};        // the volume's dims
  int max_level = 0;         // L: levels 0..L exist in principle, P = 1 << L
  int depth = 0;             // the requested depth, 0..L (nodes at this level are leaves)
  float threshold = 0.0f;    // alpha in 0..1 above which a voxel (exact) or a child's average (study) counts
  SubdivisionRule rule = SubdivisionRule::Exact;
  bool root_subdivided = false;
  // Whether the root, drawn as one block, holds content: one of its voxels above the threshold
  // (exact) or its average above it (study). It decides a root that is a leaf (uniform, or cut
  // at depth 0) and the root of a progressive build before its children are published.
  bool root_filled = false;
  std::uint64_t volume_version = 0;  // the edit version of the volume this was built from
  int node_levels = 0;       // levels held in `nodes` (min(depth, L-2) + 1, or depth + 1 without bricks)
  // Progress of a progressive build: nodes of levels 0..ready_level are present; those above
  // ready_level also have their child masks. Draw a node of level ready_level as a block of
  // its average. `complete` means every level and brick is there.
  int ready_level = -1;
  bool complete = false;
  std::vector<std::uint32_t> level_begin;  // node_levels + 1 entries
  std::vector<Node> nodes;
  std::vector<std::uint64_t> bricks;
  // False once an in-place edit moved a sibling group: `level_begin` is then stale (the
  // children/brick indices are right; walk from the root, or take breadth_first_copy).
  bool breadth_first = true;
  OctreeSlack slack;
  // Names this layout: a new value for every emission and edit (copies keep it), so a holder
  // of a copy (the GPU) can tell whether `last_edit` applies to what it holds.
  std::uint64_t layout_serial = 0;
  // Set by the edit that made this tree (base_serial 0 otherwise).
  OctreeEdit last_edit;

  int side() const { return 1 << max_level; }
  bool uses_bricks() const { return max_level >= 2 && depth >= max_level - 1; }
  std::size_t bytes() const {
    return nodes.size() * sizeof(Node) + bricks.size() * sizeof(std::uint64_t) +
           level_begin.size() * sizeof(std::uint32_t);
  }
};

// The same tree in the canonical breadth-first layout (nodes, bricks and level_begin as a
// full build emits them, no slack); `tree` must be complete.
Octree breadth_first_copy(const Octree& tree);
// `tree` itself when it is breadth-first, else its breadth_first_copy made in `scratch`: for
// readers of the canonical layout (files, replay hashes) that need no copy of a fresh build.
const Octree& breadth_first_view(const Octree& tree, Octree& scratch);

// A fresh value for Octree::layout_serial (never 0).
std::uint64_t next_layout_serial();

// The voxels of a brick's 2^3 sub-cells (octants) set in `cells` (bit i: sub-cell i), as a brick
// word: the bits of a node of level L-2's leaves of level L-1. Without a loop; checked against
// the loop over the sub-cells at compile time (octree_math.hpp).
constexpr std::uint64_t sub_cells_mask(std::uint8_t cells) {
  const std::uint64_t c = cells;
  std::uint64_t t = (c & 0x03u) | ((c & 0x0cu) << 6) | ((c & 0x30u) << 28) | ((c & 0xc0u) << 34);  // bits 0,1,8,9,32,33,40,41
  t = (t & 0x0000010100000101ull) | ((t & 0x0000020200000202ull) << 1);  // bits 0,2,8,10,32,34,40,42
  t |= t << 1;
  t |= t << 4;
  return t | (t << 16);
}

// L for a volume: ceil(log2(largest dim)), 0 for 1x1x1.
int max_level_for(glm::ivec3 dims);

// Alpha as unorm16 from a sum of 8-bit alphas over `count` voxels (rounded to nearest).
std::uint16_t average_unorm16(std::uint64_t alpha_sum, std::uint64_t count);

// Whether a cell with this alpha sum over `count` voxels exists at this threshold. Shared by
// every builder, so that they agree bit for bit.
inline bool exists_at(std::uint64_t alpha_sum, std::uint64_t count, float threshold) {
  return static_cast<double>(alpha_sum) > static_cast<double>(threshold) * 255.0 * static_cast<double>(count);
}

}  // namespace rubble::octree
