#include "octree_math.hpp"
#include "rubble/octree/inspect.hpp"

#include <algorithm>

#include <glm/common.hpp>

#include "rubble/core/assert.hpp"

namespace rubble::octree {
namespace {

using namespace detail;


void visit_node(const Octree& t, std::uint32_t index, int level, glm::ivec3 cell, bool subdivided,
                const std::function<void(const NodeRecord&)>& visit) {
  const Node& n = t.nodes[index];
  visit({level, cell, subdivided, n.average});
  if (!subdivided || (!t.complete && level >= t.ready_level)) return;
  const bool brick_level = t.uses_bricks() && level == t.max_level - 2;
  std::uint32_t child = n.first_child;
  for (int i = 0; i < 8; ++i) {
    if (!(n.child_mask & (1u << i))) continue;
    const glm::ivec3 c = cell * 2 + octant_offset(i);
    const bool child_sub = !(n.leaf_mask & (1u << i));
    if (!brick_level) {
      visit_node(t, child++, level + 1, c, child_sub, visit);
      continue;
    }
    visit({level + 1, c, child_sub, -1});
    if (!child_sub) continue;
    const std::uint64_t bits = t.bricks[n.first_child];
    for (int v = 0; v < 8; ++v) {
      const glm::ivec3 o = octant_offset(v);
      const glm::ivec3 local = octant_offset(i) * 2 + o;  // voxel within the 4^3 brick
      if (bits & (std::uint64_t{1} << (local.x | (local.y << 2) | (local.z << 4))))
        visit({level + 2, c * 2 + o, false, -1});
    }
  }
}

void collect_seed(const SeedNode& n, glm::ivec3 cell, int blank_from, std::vector<NodeRecord>& out) {
  const int avg = n.level >= blank_from ? -1 : average_unorm16(n.alpha_sum, static_cast<std::uint64_t>(n.width) * static_cast<std::uint64_t>(n.width) * static_cast<std::uint64_t>(n.width));
  out.push_back({n.level, cell, n.subdivided, avg});
  for (int i = 0; i < 8; ++i)
    if (n.children[static_cast<std::size_t>(i)])
      collect_seed(*n.children[static_cast<std::size_t>(i)], cell * 2 + octant_offset(i), blank_from, out);
}

}  // namespace

void for_each_node(const Octree& tree, const std::function<void(const NodeRecord&)>& visit) {
  if (tree.nodes.empty()) return;
  visit_node(tree, 0, 0, glm::ivec3(0), tree.root_subdivided, visit);
}

void for_each_filled_leaf(const Octree& tree, const std::function<void(const NodeRecord&)>& visit) {
  for_each_node(tree, [&](const NodeRecord& r) {
    // Every node but the root exists because it holds content.
    if (!r.subdivided && (r.level > 0 || tree.root_filled)) visit(r);
  });
}

std::vector<std::int32_t> decode_leaves(const Octree& tree) {
  RUBBLE_ASSERT(tree.complete, "decode_leaves needs a complete octree");
  const glm::ivec3 d = tree.dims;
  std::vector<std::int32_t> out(static_cast<std::size_t>(d.x) * d.y * d.z, kEmptyVoxel);
  for_each_filled_leaf(tree, [&](const NodeRecord& r) {
    const int size = tree.side() >> r.level;
    const glm::ivec3 lo = r.cell * size, hi = glm::min(lo + size, d);
    const std::int32_t value = r.average < 0 ? kBrickVoxel : r.average;
    for (int z = lo.z; z < hi.z; ++z)
      for (int y = lo.y; y < hi.y; ++y)
        for (int x = lo.x; x < hi.x; ++x) out[(static_cast<std::size_t>(z) * d.y + y) * d.x + x] = value;
  });
  return out;
}

std::vector<std::uint8_t> drawn_voxels(const Octree& tree) {
  const glm::ivec3 d = tree.dims;
  std::vector<std::uint8_t> out(static_cast<std::size_t>(d.x) * d.y * d.z, 0);
  for_each_node(tree, [&](const NodeRecord& r) {
    const bool block = !tree.complete && r.level == tree.ready_level;
    if (r.subdivided && !block) return;
    if (r.level == 0 && !tree.root_filled) return;  // every other node exists because it holds content
    const int size = tree.side() >> r.level;
    const glm::ivec3 lo = r.cell * size, hi = glm::min(lo + size, d);
    for (int z = lo.z; z < hi.z; ++z)
      for (int y = lo.y; y < hi.y; ++y)
        for (int x = lo.x; x < hi.x; ++x) out[(static_cast<std::size_t>(z) * d.y + y) * d.x + x] = 1;
  });
  return out;
}

std::vector<NodeRecord> node_records(const Octree& tree) {
  std::vector<NodeRecord> out;
  for_each_node(tree, [&](const NodeRecord& r) { out.push_back(r); });
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<NodeRecord> node_records(const SeedOctree& tree, int blank_from_level) {
  std::vector<NodeRecord> out;
  if (tree.root) collect_seed(*tree.root, glm::ivec3(0), blank_from_level, out);
  std::sort(out.begin(), out.end());
  return out;
}

UploadRange upload_range(const Octree& before, const Octree& after) {
  const auto first_difference = [](const auto& a, const auto& b) {
    const std::size_t n = std::min(a.size(), b.size());
    std::size_t i = 0;
    while (i < n && a[i] == b[i]) ++i;
    return i;
  };
  UploadRange r;
  r.first_node = first_difference(before.nodes, after.nodes);
  r.first_brick = first_difference(before.bricks, after.bricks);
  r.bytes = (after.nodes.size() - r.first_node) * sizeof(Node) + (after.bricks.size() - r.first_brick) * sizeof(std::uint64_t);
  return r;
}

}  // namespace rubble::octree
