#include "rubble/core/assert.hpp"
#include "rubble/render/octree_lookup.hpp"

#include <algorithm>
#include <bit>

namespace rubble::render {

OctreeCell lookup_octree_cell(const octree::Octree& tree, glm::ivec3 v, int draw_level) {
  RUBBLE_ASSERT(!tree.nodes.empty(), "an octree always has its root");
  const int L = tree.max_level;
  const int limit = std::min(draw_level, tree.depth);
  const octree::Node* n = &tree.nodes[0];
  if (!tree.root_subdivided || limit <= 0) {
    const bool filled = tree.root_filled || (tree.root_subdivided && limit <= 0);
    return {filled, L};
  }
  const bool bricks = tree.uses_bricks();
  for (int level = 0; level < L; ++level) {
    const int cs = L - level - 1;
    const unsigned bit = static_cast<unsigned>(((v.x >> cs) & 1) | (((v.y >> cs) & 1) << 1) | (((v.z >> cs) & 1) << 2));
    if ((n->child_mask & (1u << bit)) == 0) return {false, cs};
    const bool child_is_leaf = (n->leaf_mask & (1u << bit)) != 0 || level + 1 >= limit;
    if (bricks && level == L - 2) {
      if (child_is_leaf) return {true, 1};
      const std::uint64_t word = tree.bricks[n->first_child];
      const unsigned vb = static_cast<unsigned>((v.x & 3) | ((v.y & 3) << 2) | ((v.z & 3) << 4));
      return {((word >> vb) & 1u) != 0, 0};
    }
    if (child_is_leaf) return {true, cs};
    n = &tree.nodes[n->first_child + static_cast<std::uint32_t>(std::popcount(static_cast<unsigned>(n->child_mask & ((1u << bit) - 1u))))];
  }
  return {true, 0};
}

}  // namespace rubble::render
