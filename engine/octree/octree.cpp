#include "rubble/octree/octree.hpp"

#include <algorithm>
#include <cmath>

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
  const std::uint64_t num = alpha_sum * 65535u * 2u + 255u * count;
  const std::uint64_t den = 255u * count * 2u;
  return static_cast<std::uint16_t>(num / den);
}

const char* subdivision_rule_name(SubdivisionRule rule) {
  return rule == SubdivisionRule::Study ? "study" : "exact";
}

}  // namespace rubble::octree
