#include "rubble/octree/octree.hpp"

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>

#include "octree_math.hpp"
#include "rubble/core/assert.hpp"

namespace rubble::octree {

int max_level_for(glm::ivec3 dims) {
  const int largest = std::max({dims.x, dims.y, dims.z, 1});
  int level = 0;
  while ((1 << level) < largest) ++level;
  return level;
}

std::uint16_t average_unorm16(std::uint64_t alpha_sum, std::uint64_t count) {
  // alpha_sum / (255 * count) in 0..1, scaled to 0..65535 with rounding, in integers so every
  // builder gets the same value.
  // Sums stay below 255 * 2^36 (4096^3 cube), so these fit in 64 bits.
  if (std::has_single_bit(count)) return detail::average_unorm16_pow2(alpha_sum, std::countr_zero(count));
  const std::uint64_t num = alpha_sum * 65535u * 2u + 255u * count;
  const std::uint64_t den = 255u * count * 2u;
  return static_cast<std::uint16_t>(num / den);
}

std::uint64_t next_layout_serial() {
  static std::atomic<std::uint64_t> serial{0};
  return serial.fetch_add(1, std::memory_order_relaxed) + 1;
}

std::size_t OctreeEdit::upload_bytes() const {
  std::size_t bytes = 0;
  for (const IndexRange& r : node_ranges) bytes += r.count * sizeof(Node);
  for (const IndexRange& r : brick_ranges) bytes += r.count * sizeof(std::uint64_t);
  return bytes;
}

const Octree& breadth_first_view(const Octree& tree, Octree& scratch) {
  if (tree.breadth_first) return tree;
  scratch = breadth_first_copy(tree);
  return scratch;
}

Octree breadth_first_copy(const Octree& t) {
  RUBBLE_ASSERT(t.complete && !t.nodes.empty(), "breadth_first_copy: the octree must be complete");
  Octree out;
  out.dims = t.dims;
  out.max_level = t.max_level;
  out.depth = t.depth;
  out.threshold = t.threshold;
  out.rule = t.rule;
  out.root_subdivided = t.root_subdivided;
  out.root_filled = t.root_filled;
  out.volume_version = t.volume_version;
  out.node_levels = t.node_levels;
  out.ready_level = t.ready_level;
  out.complete = true;
  out.layout_serial = next_layout_serial();
  out.nodes.reserve(t.nodes.size() - t.slack.free_nodes);
  out.bricks.reserve(t.bricks.size() - t.slack.free_bricks.size());
  out.nodes.push_back(t.nodes[0]);
  out.level_begin = {0, 1};
  // The nodes of the current level in `t`, and whether each is subdivided.
  std::vector<std::uint32_t> cur{0}, next;
  std::vector<std::uint8_t> cur_sub{static_cast<std::uint8_t>(t.root_subdivided ? 1 : 0)}, next_sub;
  for (int d = 0;; ++d) {
    const bool brick_level = t.uses_bricks() && d == t.max_level - 2;
    const bool last = brick_level || d + 1 >= t.node_levels;
    const std::uint32_t base = out.level_begin[static_cast<std::size_t>(d)];
    for (std::size_t k = 0; k < cur.size(); ++k) {
      const Node old = t.nodes[cur[k]];
      const std::size_t j = base + k;
      if (brick_level) {
        if (old.first_child != kNoBrick) {
          out.nodes[j].first_child = static_cast<std::uint32_t>(out.bricks.size());
          out.bricks.push_back(t.bricks[old.first_child]);
        }
        continue;
      }
      if (!cur_sub[k] || last) {
        out.nodes[j].first_child = 0;
        continue;
      }
      out.nodes[j].first_child = static_cast<std::uint32_t>(out.nodes.size());
      std::uint32_t c = old.first_child;
      for (int i = 0; i < 8; ++i) {
        if (!(old.child_mask & (1u << i))) continue;
        out.nodes.push_back(t.nodes[c]);
        next.push_back(c++);
        next_sub.push_back((old.leaf_mask & (1u << i)) ? 0 : 1);
      }
    }
    if (last) break;
    out.level_begin.push_back(static_cast<std::uint32_t>(out.nodes.size()));
    std::swap(cur, next);
    std::swap(cur_sub, next_sub);
    next.clear();
    next_sub.clear();
  }
  return out;
}

const char* subdivision_rule_name(SubdivisionRule rule) {
  return rule == SubdivisionRule::Study ? "study" : "exact";
}

}  // namespace rubble::octree
