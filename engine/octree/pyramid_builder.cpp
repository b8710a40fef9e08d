// OctreeBuilder's pyramid: the voxel pass over the bricks and the reductions level by level
// (emission from it is emit.cpp, in-place edits edit.cpp; progressive_build.cpp cuts them into units).
#include "rubble/octree/pyramid_builder.hpp"

#include <algorithm>
#include <array>

#include <glm/common.hpp>

#include "octree_math.hpp"
#include "rubble/core/parallel.hpp"
#include "rubble/core/profile.hpp"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace rubble::octree {

using namespace detail;

OctreeBuilder::OctreeBuilder(glm::ivec3 dims, const BuildSettings& settings)
    : dims_(dims), max_level_(max_level_for(dims)) {
  RUBBLE_ASSERT(dims.x > 0 && dims.y > 0 && dims.z > 0, "OctreeBuilder needs a non-empty volume");
  RUBBLE_ASSERT(settings.threshold >= 0.0f && settings.threshold <= 1.0f, "threshold must be in 0..1");
  depth_ = settings.depth < 0 ? max_level_ : std::min(settings.depth, max_level_);
  threshold_ = settings.threshold;
  rule_ = settings.rule;
  const bool ranges = rule_ == SubdivisionRule::Exact;
  for (unsigned a = 0; a < 256 && exists_from_ == 256; ++a)
    if (exists_at(a, 1, threshold_)) exists_from_ = a;
  if (!bricked()) {
    small_alpha_.assign(64, 0);
    return;
  }
  const int b = max_level_ - 2;
  level_counts_.resize(static_cast<std::size_t>(b) + 1);
  level_sums_.resize(static_cast<std::size_t>(b));
  if (ranges) level_ranges_.resize(static_cast<std::size_t>(b));
  for (int k = 0; k <= b; ++k) {
    const glm::ivec3 n = ceil_div(dims, 1 << (max_level_ - k));
    level_counts_[static_cast<std::size_t>(k)] = n;
    const std::size_t cells = static_cast<std::size_t>(n.x) * n.y * n.z;
    if (k < b) level_sums_[static_cast<std::size_t>(k)].assign(cells, 0);
    if (k < b && ranges) level_ranges_[static_cast<std::size_t>(k)].assign(cells, 0);
  }
  brick_counts_ = level_counts_.back();
  const std::size_t bricks = static_cast<std::size_t>(brick_counts_.x) * brick_counts_.y * brick_counts_.z;
  brick_sums_.assign(bricks, 0);
  if (ranges) {
    brick_ranges_.assign(bricks, 0);
    // Left uninitialised: only bricks with unequal alphas are written, and only those read.
    brick_bits_.resize(bricks);
    brick_uniform_.resize(bricks);
  }
}

void OctreeBuilder::compute_brick_rows(const AlphaReader& reader, int first, int end) {
  compute_brick_rows(reader, first, end, 0, brick_counts_.x);
}

void OctreeBuilder::compute_brick_rows(const AlphaReader& reader, int first, int end, int bx0, int bx1) {
  RUBBLE_ASSERT(reader.dims() == dims_, "AlphaReader and OctreeBuilder disagree on dims");
  if (!bricked()) {
    reader.read_brick(glm::ivec3(0), small_alpha_.data());
    return;
  }
  std::array<std::uint32_t, 256> sums;
  const bool ranges = !brick_ranges_.empty();
  for (int row = first; row < end; ++row) {
    const int by = row % brick_counts_.y, bz = row / brick_counts_.y;
    for (int x = bx0; x < bx1; x += 256) {
      const int x_end = std::min(bx1, x + 256);
      const std::size_t first_brick = brick_index(x, by, bz);
      BrickRowOutput out;
      out.sums = sums.data();
      if (ranges) {
        out.ranges = brick_ranges_.data() + first_brick;
        out.voxel_bits = brick_bits_.data() + first_brick;
        out.uniform = brick_uniform_.data() + first_brick;
        out.exists_from = exists_from_;
      }
      reader.brick_summaries(x, x_end, by, bz, out);
      std::uint16_t* dst = brick_sums_.data() + first_brick;
      for (int i = 0; i < x_end - x; ++i) dst[i] = static_cast<std::uint16_t>(sums[static_cast<std::size_t>(i)]);
    }
  }
}

#if defined(__SSE2__)
namespace {

// 4 cells of the level above the bricks from their 4 x 8 bricks: the sums and alpha ranges
// of children [cx, cx + 8) of each of the 4 child rows, all inside the grid. The same values as
// reduce_level's loop: a sum of 8 brick sums, the min of their mins and the max of their maxes.
void reduce_from_bricks4(const std::uint16_t* sums16, const std::uint16_t* ranges16, const std::array<std::size_t, 4>& row,
                         std::size_t cx, std::uint64_t* sums_out, std::uint16_t* ranges_out) {
  const __m128i ones = _mm_set1_epi16(1);
  __m128i s = _mm_setzero_si128(), mn = _mm_set1_epi8(-1), mx = _mm_setzero_si128();
  for (const std::size_t r : row) {
    const __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(sums16 + r + cx));
    s = _mm_add_epi32(s, _mm_madd_epi16(v, ones));  // pairs; a brick's sum <= 64 * 255 fits int16
    const __m128i g = _mm_loadu_si128(reinterpret_cast<const __m128i*>(ranges16 + r + cx));
    mn = _mm_min_epu8(mn, g);
    mx = _mm_max_epu8(mx, g);
  }
  const __m128i zero = _mm_setzero_si128();
  _mm_storeu_si128(reinterpret_cast<__m128i*>(sums_out), _mm_unpacklo_epi32(s, zero));
  _mm_storeu_si128(reinterpret_cast<__m128i*>(sums_out + 2), _mm_unpackhi_epi32(s, zero));
  // Dword c holds cell c's two children: min over its bytes 0 and 2, max over bytes 1 and 3.
  mn = _mm_min_epu8(mn, _mm_srli_epi32(mn, 16));
  mx = _mm_max_epu8(mx, _mm_srli_epi32(mx, 16));
  __m128i rg = _mm_or_si128(_mm_and_si128(mn, _mm_set1_epi32(0xff)), _mm_and_si128(mx, _mm_set1_epi32(0xff00)));
  // The low words of the 4 dwords into the low 8 bytes.
  rg = _mm_shufflelo_epi16(rg, _MM_SHUFFLE(3, 1, 2, 0));
  rg = _mm_shufflehi_epi16(rg, _MM_SHUFFLE(3, 1, 2, 0));
  rg = _mm_shuffle_epi32(rg, _MM_SHUFFLE(3, 1, 2, 0));
  _mm_storel_epi64(reinterpret_cast<__m128i*>(ranges_out), rg);
}

}  // namespace
#endif

void OctreeBuilder::reduce_level(int k) {
  reduce_level(k, glm::ivec3(0), level_counts_[static_cast<std::size_t>(k)]);
}

void OctreeBuilder::reduce_level(int k, glm::ivec3 lo, glm::ivec3 hi) {
  RUBBLE_ASSERT(bricked() && k >= 0 && k < max_level_ - 2, "reduce_level: no such pyramid level");
  const glm::ivec3 child_n = level_counts_[static_cast<std::size_t>(k) + 1];
  const bool from_bricks = k + 1 == max_level_ - 2;
  const std::uint64_t* child64 = from_bricks ? nullptr : level_sums_[static_cast<std::size_t>(k) + 1].data();
  const std::uint16_t* child16 = brick_sums_.data();
  std::vector<std::uint64_t>& sums = level_sums_[static_cast<std::size_t>(k)];
  const bool ranges = rule_ == SubdivisionRule::Exact;
  const std::uint16_t* child_ranges =
      !ranges ? nullptr : from_bricks ? brick_ranges_.data() : level_ranges_[static_cast<std::size_t>(k) + 1].data();
  std::uint16_t* ranges_out = ranges ? level_ranges_[static_cast<std::size_t>(k)].data() : nullptr;
  for (int z = lo.z; z < hi.z; ++z)
    for (int y = lo.y; y < hi.y; ++y) {
      // The 4 child rows (y, z offsets) under this row of cells; a row past the edge is padding.
      std::array<std::size_t, 4> row{};
      int nrows = 0;
      for (int r = 0; r < 4; ++r) {
        const int cy = 2 * y + (r & 1), cz = 2 * z + (r >> 1);
        if (cy < child_n.y && cz < child_n.z)
          row[static_cast<std::size_t>(nrows++)] = (static_cast<std::size_t>(cz) * child_n.y + cy) * child_n.x;
      }
      const bool rows_padded = nrows < 4;
      const std::size_t ni0 = cell_index(k, {0, y, z});
      int x = lo.x;
#if defined(__SSE2__)
      // From the bricks with all 4 rows and both children of each cell inside: 4 cells at a
      // time (SSE2, reduce_from_bricks4), the rest below.
      if (from_bricks && ranges && !rows_padded)
        for (; x + 4 <= hi.x && 2 * x + 8 <= child_n.x; x += 4) {
          const std::size_t ni = ni0 + static_cast<std::size_t>(x);
          reduce_from_bricks4(child16, child_ranges, row, static_cast<std::size_t>(2 * x), sums.data() + ni, ranges_out + ni);
        }
#endif
      for (; x < hi.x; ++x) {
        const int cx = 2 * x;
        const bool pair = cx + 1 < child_n.x;  // else the odd child is padding
        std::uint64_t s = 0;
        unsigned mn = rows_padded || !pair ? 0u : 255u, mx = 0;
        for (int r = 0; r < nrows; ++r) {
          const std::size_t ci = row[static_cast<std::size_t>(r)] + static_cast<std::size_t>(cx);
          s += from_bricks ? child16[ci] : child64[ci];
          if (pair) s += from_bricks ? child16[ci + 1] : child64[ci + 1];
          if (ranges) {
            mn = std::min(mn, static_cast<unsigned>(child_ranges[ci] & 0xffu));
            mx = std::max(mx, static_cast<unsigned>(child_ranges[ci] >> 8));
            if (pair) {
              mn = std::min(mn, static_cast<unsigned>(child_ranges[ci + 1] & 0xffu));
              mx = std::max(mx, static_cast<unsigned>(child_ranges[ci + 1] >> 8));
            }
          }
        }
        const std::size_t ni = ni0 + static_cast<std::size_t>(x);
        sums[ni] = s;
        if (ranges) ranges_out[ni] = static_cast<std::uint16_t>(mn | (mx << 8));
      }
    }
}

void OctreeBuilder::compute_all(const AlphaReader& reader) {
  RUBBLE_PROFILE_SCOPE("octree.pyramid");
  if (!bricked()) {
    compute_brick_rows(reader, 0, 1);
    return;
  }
  // Work below kSerialBricks bricks (a 40^3 volume) costs less than handing it to the pool: it
  // runs on the calling thread. 64^3 (fuel) took 0.085 ms on one thread and
  // 0.069 ms on two (five rounds alternating, 2026-12-20).
  constexpr std::size_t kSerialBricks = 1024;
  // A pyramid level reads 8 children a cell, far less than a brick's 64 voxels.
  constexpr std::size_t kSerialChildren = 4096;
  const std::size_t bricks = static_cast<std::size_t>(brick_counts_.x) * brick_counts_.y * brick_counts_.z;
  if (bricks <= kSerialBricks)
    compute_brick_rows(reader, 0, brick_rows());
  else
    parallel_for(0, brick_rows(), 8, [&](int first, int end) { compute_brick_rows(reader, first, end); });
  for (int k = max_level_ - 3; k >= 0; --k) {
    const glm::ivec3 n = level_counts_[static_cast<std::size_t>(k)];
    if (static_cast<std::size_t>(n.x) * n.y * n.z * 8 <= kSerialChildren) {
      reduce_level(k);
      continue;
    }
    parallel_for(0, n.z, 1, [&](int z0, int z1) {
      reduce_level(k, glm::ivec3(0, 0, z0), glm::ivec3(n.x, n.y, z1));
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

OctreeBuilder::SmallCell OctreeBuilder::small_cell(int k, glm::ivec3 cell) const {
  // L < 2: the whole cube is at most 2^3 voxels, all in small_alpha_ (padding there is 0).
  const int size = 1 << (max_level_ - k);
  SmallCell c;
  for (int z = 0; z < size; ++z)
    for (int y = 0; y < size; ++y)
      for (int x = 0; x < size; ++x) {
        const glm::ivec3 v = cell * size + glm::ivec3(x, y, z);
        const unsigned a = small_alpha_[static_cast<std::size_t>(v.x + 4 * v.y + 16 * v.z)];
        c.sum += a;
        c.lo = std::min(c.lo, a);
        c.hi = std::max(c.hi, a);
      }
  return c;
}

}  // namespace rubble::octree
