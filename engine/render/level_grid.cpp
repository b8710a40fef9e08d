#include "rubble/render/level_grid.hpp"

#include <algorithm>
#include <cstring>

#include "rubble/core/assert.hpp"

namespace rubble::render {

int deepest_masked_level(const octree::Octree& tree) {
  return std::min(tree.node_levels - 1, (tree.complete ? tree.depth : tree.ready_level) - 1);
}

int level_grid_level(const octree::Octree& tree, int cap) {
  if (!tree.root_subdivided || tree.nodes.empty()) return 0;
  int level = std::min(cap, deepest_masked_level(tree));
  if (tree.uses_bricks()) level = std::min(level, tree.max_level - 2);
  return std::max(level, 0);
}

namespace {

struct GridFill {
  const octree::Octree& tree;
  int level;  // G
  int side;   // 2^G
  std::vector<glm::uvec2>& cells;

  void fill_box(glm::ivec3 min, int size, glm::uvec2 value) const {
    for (int z = min.z; z < min.z + size; ++z)
      for (int y = min.y; y < min.y + size; ++y)
        for (int x = min.x; x < min.x + size; ++x)
          cells[(static_cast<std::size_t>(z) * side + y) * side + x] = value;
  }

  // The children of `node`, of level node_level + 1, whose cells start at `min` (grid cells).
  void visit(std::uint32_t node_index, int node_level, glm::ivec3 min) const {
    const octree::Node& node = tree.nodes[node_index];
    const int child_level = node_level + 1;
    const int child_cells = 1 << (level - child_level);
    int rank = 0;
    for (int c = 0; c < 8; ++c) {
      const glm::ivec3 cmin = min + glm::ivec3(c & 1, (c >> 1) & 1, (c >> 2) & 1) * child_cells;
      const std::uint32_t bit = 1u << c;
      if ((node.child_mask & bit) == 0) {
        fill_box(cmin, child_cells, glm::uvec2(std::uint32_t(child_level) | std::uint32_t(LevelGridCell::Empty) << 8, 0u));
        continue;
      }
      const std::uint32_t child = node.first_child + static_cast<std::uint32_t>(rank++);
      if ((node.leaf_mask & bit) != 0) {
        fill_box(cmin, child_cells, glm::uvec2(std::uint32_t(child_level) | std::uint32_t(LevelGridCell::Whole) << 8, 0u));
      } else if (child_level == level) {
        glm::uvec2 words;
        static_assert(sizeof(words) == sizeof(octree::Node));
        std::memcpy(&words, &tree.nodes[child], sizeof(words));
        RUBBLE_ASSERT((words.y & 0xffu) != 0u, "level_grid: a node that is not a leaf has children");
        cells[(static_cast<std::size_t>(cmin.z) * side + cmin.y) * side + cmin.x] = words;
      } else {
        visit(child, child_level, cmin);
      }
    }
  }
};

}  // namespace

std::vector<glm::uvec2> level_grid(const octree::Octree& tree, int level) {
  RUBBLE_ASSERT(level >= 1 && level <= level_grid_level(tree, level), "level_grid: no grid at this level for this tree");
  const int side = 1 << level;
  std::vector<glm::uvec2> cells(static_cast<std::size_t>(side) * side * side);
  GridFill{tree, level, side, cells}.visit(0u, 0, glm::ivec3(0));
  return cells;
}

bool has_brick_mask_grid(const octree::Octree& tree) {
  // The grid's cells are the nodes of level L-2 >= 1 (a tree of 4^3 voxels has none below its
  // root); a depth of L has bricks, and level_grid_level is 0 for a root that is not subdivided.
  return tree.max_level >= 3 && tree.complete && tree.depth == tree.max_level &&
         level_grid_level(tree, tree.max_level - 2) == tree.max_level - 2;
}

std::vector<glm::uvec4> brick_mask_grid(const octree::Octree& tree) {
  RUBBLE_ASSERT(has_brick_mask_grid(tree), "brick_mask_grid: the tree is not complete to its voxels with bricks");
  const std::vector<glm::uvec2> nodes = level_grid(tree, tree.max_level - 2);
  std::vector<glm::uvec4> cells(nodes.size());
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const glm::uvec2 node = nodes[i];
    if ((node.y & 0xffu) == 0u) {  // the empty or whole cell above: as the level grid says it
      cells[i] = glm::uvec4(0u, 0u, node.x, 0u);
      continue;
    }
    const std::uint32_t child_mask = node.y & 0xffu, leaves = (node.y >> 8) & 0xffu;
    RUBBLE_ASSERT((child_mask & ~leaves) == 0u || node.x < tree.bricks.size(),
                  "brick_mask_grid: a node of level L-2 indexes a brick the tree does not have");
    const std::uint64_t mask = ((child_mask & ~leaves) != 0u ? tree.bricks[node.x] : 0u) |
                               octree::sub_cells_mask(static_cast<std::uint8_t>(leaves));
    cells[i] = glm::uvec4(static_cast<std::uint32_t>(mask), static_cast<std::uint32_t>(mask >> 32), 0u, 0u);
  }
  return cells;
}

}  // namespace rubble::render
