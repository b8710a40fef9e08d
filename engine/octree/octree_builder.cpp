#include "octree_math.hpp"
#include "rubble/octree/octree_builder.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>

#include <glm/common.hpp>

#include "rubble/core/profile.hpp"

namespace rubble::octree {
namespace {

using namespace detail;



}  // namespace

OctreeBuilder::OctreeBuilder(glm::ivec3 dims, const BuildSettings& settings)
    : dims_(dims), max_level_(max_level_for(dims)) {
  RUBBLE_ASSERT(dims.x > 0 && dims.y > 0 && dims.z > 0, "OctreeBuilder needs a non-empty volume");
  depth_ = settings.depth < 0 ? max_level_ : std::min(settings.depth, max_level_);
  threshold_ = settings.threshold;
  if (!bricked()) {
    small_alpha_.assign(64, 0);
    return;
  }
  const int b = max_level_ - 2;
  brick_counts_ = ceil_div(dims, 4);
  level_counts_.resize(static_cast<std::size_t>(b) + 1);
  level_sums_.resize(static_cast<std::size_t>(b) + 1);
  for (int k = 0; k <= b; ++k) {
    const glm::ivec3 n = ceil_div(dims, 1 << (max_level_ - k));
    level_counts_[static_cast<std::size_t>(k)] = n;
    level_sums_[static_cast<std::size_t>(k)].assign(static_cast<std::size_t>(n.x) * n.y * n.z, 0);
  }
  const std::size_t bricks = static_cast<std::size_t>(brick_counts_.x) * brick_counts_.y * brick_counts_.z;
  sub_sums_.assign(bricks * 8, 0);
  uniform_mask_.assign(bricks, 0xff);
  voxel_bits_.assign(bricks, 0);
}

void OctreeBuilder::compute_brick_rows(const AlphaReader& reader, int first, int end) {
  compute_brick_rows(reader, first, end, 0, brick_counts_.x);
}

void OctreeBuilder::compute_brick_rows(const AlphaReader& reader, int first, int end, int bx0, int bx1) {
  RUBBLE_ASSERT(reader.dims() == dims_, "AlphaReader and OctreeBuilder disagree on dims");
  if (!bricked()) {
    reader.read_bricks(0, 1, 0, 0, small_alpha_.data());
    return;
  }
  std::vector<std::uint8_t> alphas(static_cast<std::size_t>(bx1 - bx0) * 64);
  std::vector<std::uint64_t>& brick_sums = level_sums_.back();
  const double voxel_threshold = static_cast<double>(threshold_) * 255.0;
  for (int row = first; row < end; ++row) {
    const int by = row % brick_counts_.y, bz = row / brick_counts_.y;
    reader.read_bricks(bx0, bx1, by, bz, alphas.data());
    for (int bx = bx0; bx < bx1; ++bx) {
      const std::uint8_t* a = alphas.data() + static_cast<std::size_t>(bx - bx0) * 64;
      std::array<std::uint32_t, 8> sub{};
      std::uint64_t bits = 0;
      std::uint8_t uniform = 0xff;
      for (int i = 0; i < 64; ++i) {
        const int sub_cell = ((i >> 1) & 1) | (((i >> 3) & 1) << 1) | (((i >> 5) & 1) << 2);
        sub[static_cast<std::size_t>(sub_cell)] += a[i];
        if (static_cast<double>(a[i]) > voxel_threshold) bits |= std::uint64_t{1} << i;
      }
      // A sub-cell is uniform when its 8 alphas equal its first one.
      for (int s = 0; s < 8; ++s) {
        const int base = (s & 1) * 2 + ((s >> 1) & 1) * 8 + ((s >> 2) & 1) * 32;
        const std::uint8_t first_alpha = a[base];
        for (int v = 0; v < 8; ++v) {
          const int idx = base + (v & 1) + ((v >> 1) & 1) * 4 + ((v >> 2) & 1) * 16;
          if (a[idx] != first_alpha) {
            uniform = static_cast<std::uint8_t>(uniform & ~(1u << s));
            break;
          }
        }
      }
      const std::size_t bi = brick_index(bx, by, bz);
      std::uint64_t total = 0;
      for (int s = 0; s < 8; ++s) {
        sub_sums_[bi * 8 + static_cast<std::size_t>(s)] = static_cast<std::uint16_t>(sub[static_cast<std::size_t>(s)]);
        total += sub[static_cast<std::size_t>(s)];
      }
      brick_sums[bi] = total;
      uniform_mask_[bi] = uniform;
      voxel_bits_[bi] = bits;
    }
  }
}

void OctreeBuilder::reduce_level(int k) {
  reduce_level(k, glm::ivec3(0), level_counts_[static_cast<std::size_t>(k)]);
}

void OctreeBuilder::reduce_level(int k, glm::ivec3 lo, glm::ivec3 hi) {
  RUBBLE_ASSERT(bricked() && k >= 0 && k < max_level_ - 2, "reduce_level: no such pyramid level");
  const glm::ivec3 child_n = level_counts_[static_cast<std::size_t>(k) + 1];
  const std::vector<std::uint64_t>& child = level_sums_[static_cast<std::size_t>(k) + 1];
  std::vector<std::uint64_t>& sums = level_sums_[static_cast<std::size_t>(k)];
  for (int z = lo.z; z < hi.z; ++z)
    for (int y = lo.y; y < hi.y; ++y)
      for (int x = lo.x; x < hi.x; ++x) {
        std::uint64_t s = 0;
        for (int i = 0; i < 8; ++i) {
          const glm::ivec3 c = glm::ivec3(x, y, z) * 2 + octant_offset(i);
          if (c.x < child_n.x && c.y < child_n.y && c.z < child_n.z)
            s += child[(static_cast<std::size_t>(c.z) * child_n.y + c.y) * child_n.x + c.x];
        }
        sums[cell_index(k, {x, y, z})] = s;
      }
}

void OctreeBuilder::compute_all(const AlphaReader& reader) {
  RUBBLE_PROFILE_SCOPE("octree.pyramid");
  if (!bricked()) {
    compute_brick_rows(reader, 0, 1);
    return;
  }
  tbb::parallel_for(tbb::blocked_range<int>(0, brick_rows(), 4), [&](const tbb::blocked_range<int>& r) {
    compute_brick_rows(reader, r.begin(), r.end());
  });
  for (int k = max_level_ - 3; k >= 0; --k) {
    const glm::ivec3 n = level_counts_[static_cast<std::size_t>(k)];
    tbb::parallel_for(tbb::blocked_range<int>(0, n.z), [&](const tbb::blocked_range<int>& r) {
      reduce_level(k, glm::ivec3(0, 0, r.begin()), glm::ivec3(n.x, n.y, r.end()));
    });
  }
}

void OctreeBuilder::update(const AlphaReader& reader, const voxel::DirtyBox& dirty) {
  RUBBLE_PROFILE_SCOPE("octree.update");
  const voxel::DirtyBox box = dirty.clamped(dims_);
  if (box.empty()) return;
  if (!bricked()) {
    compute_brick_rows(reader, 0, 1);
    return;
  }
  glm::ivec3 lo = box.min / 4;
  glm::ivec3 hi = ceil_div(box.max, 4);
  for (int bz = lo.z; bz < hi.z; ++bz)
    for (int by = lo.y; by < hi.y; ++by) {
      const int row = bz * brick_counts_.y + by;
      compute_brick_rows(reader, row, row + 1, lo.x, hi.x);
    }
  for (int k = max_level_ - 3; k >= 0; --k) {
    lo = lo / 2;
    hi = ceil_div(hi, 2);
    reduce_level(k, lo, glm::min(hi, level_counts_[static_cast<std::size_t>(k)]));
  }
}

std::uint64_t OctreeBuilder::cell_sum(int k, glm::ivec3 cell) const {
  if (!bricked()) {
    const int size = 1 << (max_level_ - k);
    std::uint64_t s = 0;
    for (int z = 0; z < size; ++z)
      for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
          const glm::ivec3 v = cell * size + glm::ivec3(x, y, z);
          s += small_alpha_[static_cast<std::size_t>(v.x + 4 * v.y + 16 * v.z)];
        }
    return s;
  }
  const int b = max_level_ - 2;
  if (k <= b) return in_level(k, cell) ? level_sums_[static_cast<std::size_t>(k)][cell_index(k, cell)] : 0;
  RUBBLE_ASSERT(k == b + 1, "cell_sum: voxel-level sums are not kept (use the voxel bits)");
  const glm::ivec3 brick = cell / 2;
  if (brick.x >= brick_counts_.x || brick.y >= brick_counts_.y || brick.z >= brick_counts_.z) return 0;
  const glm::ivec3 o = cell - brick * 2;
  return sub_sums_[brick_index(brick.x, brick.y, brick.z) * 8 + static_cast<std::size_t>(o.x | (o.y << 1) | (o.z << 2))];
}

}  // namespace rubble::octree
