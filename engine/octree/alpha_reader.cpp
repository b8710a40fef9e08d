#include "rubble/octree/alpha_reader.hpp"

#include <algorithm>
#include <array>
#include <cstring>

#include <glm/common.hpp>

namespace rubble::octree {

template <class T>
VolumeAlphaReader<T>::VolumeAlphaReader(const voxel::DenseVolume<T>& volume, const AlphaLut& alpha)
    : volume_(volume), alpha_(alpha) {
  RUBBLE_ASSERT(alpha.bits() == 8 * static_cast<int>(sizeof(T)), "AlphaLut bit depth must match the volume");
}

namespace {

// Element-wise min and max of one x row into the running ones: the vectorised part of a row's
// read (no table lookups, no branches).
template <class T>
void min_max_into(T* __restrict mn, T* __restrict mx, const T* __restrict row, int n) {
  for (int i = 0; i < n; ++i) {
    const T v = row[i];
    mn[i] = v < mn[i] ? v : mn[i];
    mx[i] = v > mx[i] ? v : mx[i];
  }
}

// Everything the builder keeps of one brick, from its 64 alphas (padding 0).
void summarise_brick(const std::uint8_t* a, std::size_t b, const BrickRowOutput& out) {
  std::uint32_t sum = 0;
  unsigned lo = 255, hi = 0;
  for (int i = 0; i < 64; ++i) {
    sum += a[i];
    lo = std::min(lo, static_cast<unsigned>(a[i]));
    hi = std::max(hi, static_cast<unsigned>(a[i]));
  }
  out.sums[b] = sum;
  if (out.ranges) out.ranges[b] = static_cast<std::uint16_t>(lo | (hi << 8));
  if (!out.voxel_bits) return;
  std::uint64_t bits = 0;
  for (int i = 0; i < 64; ++i) bits |= static_cast<std::uint64_t>(a[i] >= out.exists_from) << i;
  std::uint8_t uniform = 0;
  for (int s = 0; s < 8; ++s) {
    const int base = (s & 1) * 2 + ((s >> 1) & 1) * 8 + ((s >> 2) & 1) * 32;
    bool same = true;
    for (int v = 1; v < 8; ++v) same = same && a[base + (v & 1) + ((v >> 1) & 1) * 4 + ((v >> 2) & 1) * 16] == a[base];
    uniform = static_cast<std::uint8_t>(uniform | (same ? 1u << s : 0u));
  }
  out.voxel_bits[b] = bits;
  out.uniform[b] = uniform;
}

// One brick row, read once. Pass 1 takes the element-wise value min and max over the row's
// (up to) 16 x rows, so each brick's value range is the min/max of 4 entries; the transfer
// function's alpha range over it decides every brick whose alphas are all equal. Pass 2 looks
// up the alphas of the other bricks only, from cache (their rows were just read).
template <class T>
void row_summaries(const voxel::DenseVolume<T>& volume, const AlphaLut& alpha, int bx0, int bx1, int by, int bz,
                   const BrickRowOutput& out) {
  constexpr int kMaxBricks = 256;
  RUBBLE_ASSERT(bx1 - bx0 <= kMaxBricks && bx0 < bx1, "row_summaries: at most 256 bricks at a time");
  const glm::ivec3 d = volume.dims();
  const std::uint8_t* lut = alpha.table().data();
  const int x0 = bx0 * 4, x1 = std::min(bx1 * 4, d.x), w = x1 - x0;
  const int y0 = by * 4, y1 = std::min(y0 + 4, d.y), z0 = bz * 4, z1 = std::min(z0 + 4, d.z);
  const int ny = y1 - y0;
  // Rows or slices past the volume's edge are padding: alpha 0.
  const bool partial_rows = ny < 4 || z1 - z0 < 4;
  std::array<const T*, 16> rows{};
  int nrows = 0;
  for (int z = z0; z < z1; ++z)
    for (int y = y0; y < y1; ++y) rows[static_cast<std::size_t>(nrows++)] = volume.data().data() + volume.index(x0, y, z);
  std::array<T, 4 * kMaxBricks> mn, mx;
  std::copy(rows[0], rows[0] + w, mn.data());
  std::copy(rows[0], rows[0] + w, mx.data());
  for (int r = 1; r < nrows; ++r) min_max_into(mn.data(), mx.data(), rows[static_cast<std::size_t>(r)], w);
  std::array<std::uint8_t, 64> a;
  for (int b = 0; b < bx1 - bx0; ++b) {
    const int xs = b * 4, xe = std::min(xs + 4, w);
    T vlo = mn[static_cast<std::size_t>(xs)], vhi = mx[static_cast<std::size_t>(xs)];
    for (int x = xs + 1; x < xe; ++x) {
      vlo = std::min(vlo, mn[static_cast<std::size_t>(x)]);
      vhi = std::max(vhi, mx[static_cast<std::size_t>(x)]);
    }
    const std::uint16_t range = alpha.alpha_range(vlo, vhi);
    const unsigned alo = range & 0xffu, ahi = range >> 8;
    const bool partial = partial_rows || xe - xs < 4;
    if (alo == ahi && (alo == 0 || !partial)) {
      // Every voxel has alpha `alo` (a brick at the edge only when that is 0, like its padding).
      out.sums[b] = 64u * alo;
      if (out.ranges) out.ranges[b] = static_cast<std::uint16_t>(alo | (alo << 8));
      continue;
    }
    if (partial) a.fill(0);
    for (int r = 0; r < nrows; ++r) {
      const T* row = rows[static_cast<std::size_t>(r)];
      std::uint8_t* dst = a.data() + 4 * (r % ny) + 16 * (r / ny);
      for (int x = xs; x < xe; ++x) dst[x - xs] = lut[row[x]];
    }
    summarise_brick(a.data(), static_cast<std::size_t>(b), out);
  }
}

}  // namespace

template <class T>
void VolumeAlphaReader<T>::brick_summaries(int bx0, int bx1, int by, int bz, const BrickRowOutput& out) const {
  row_summaries(volume_, alpha_, bx0, bx1, by, bz, out);
}

template <class T>
void VolumeAlphaReader<T>::read_brick(glm::ivec3 brick, std::uint8_t* out) const {
  const glm::ivec3 d = volume_.dims();
  const glm::ivec3 o = brick * 4;
  std::memset(out, 0, 64);
  const T* data = volume_.data().data();
  const std::uint8_t* lut = alpha_.table().data();
  const glm::ivec3 hi = glm::min(o + 4, d);
  for (int z = o.z; z < hi.z; ++z)
    for (int y = o.y; y < hi.y; ++y) {
      const T* row = data + volume_.index(0, y, z);
      for (int x = o.x; x < hi.x; ++x) out[(x - o.x) + 4 * (y - o.y) + 16 * (z - o.z)] = lut[row[x]];
    }
}

template class VolumeAlphaReader<std::uint8_t>;
template class VolumeAlphaReader<std::uint16_t>;

}  // namespace rubble::octree
