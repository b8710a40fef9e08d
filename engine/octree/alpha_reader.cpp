#include "rubble/octree/alpha_reader.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <cstring>

#include <glm/common.hpp>

#include "octree_math.hpp"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#if defined(__GNUC__) && defined(__x86_64__)
#include <immintrin.h>
#endif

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
__attribute__((noinline)) void min_max_into(T* __restrict mn, T* __restrict mx, const T* __restrict row, int n) {
  for (int i = 0; i < n; ++i) {
    const T v = row[i];
    mn[i] = v < mn[i] ? v : mn[i];
    mx[i] = v > mx[i] ? v : mx[i];
  }
}

// Per brick b < nb: the min and max of entries 4b .. min(4b + 4, w) - 1.
template <class T>
void brick_min_max(const T* mn, const T* mx, int w, int nb, T* blo, T* bhi) {
  int b = 0;
#if defined(__SSE2__)
  if constexpr (sizeof(T) == 1) {
    // 16 bytes = 4 bricks: reduce each dword's 4 bytes into its low byte.
    for (; 4 * b + 16 <= w; b += 4) {
      __m128i lo = _mm_loadu_si128(reinterpret_cast<const __m128i*>(mn + 4 * b));
      __m128i hi = _mm_loadu_si128(reinterpret_cast<const __m128i*>(mx + 4 * b));
      lo = _mm_min_epu8(lo, _mm_srli_epi32(lo, 8));
      hi = _mm_max_epu8(hi, _mm_srli_epi32(hi, 8));
      lo = _mm_min_epu8(lo, _mm_srli_epi32(lo, 16));
      hi = _mm_max_epu8(hi, _mm_srli_epi32(hi, 16));
      alignas(16) std::uint32_t l[4], h[4];
      _mm_store_si128(reinterpret_cast<__m128i*>(l), lo);
      _mm_store_si128(reinterpret_cast<__m128i*>(h), hi);
      for (int i = 0; i < 4; ++i) {
        blo[b + i] = static_cast<T>(l[i] & 0xffu);
        bhi[b + i] = static_cast<T>(h[i] & 0xffu);
      }
    }
  }
#endif
  for (; b < nb; ++b) {
    const int xs = 4 * b, xe = std::min(xs + 4, w);
    T lo = mn[xs], hi = mx[xs];
    for (int x = xs + 1; x < xe; ++x) {
      lo = std::min(lo, mn[x]);
      hi = std::max(hi, mx[x]);
    }
    blo[b] = lo;
    bhi[b] = hi;
  }
}

#if defined(__SSE2__)
// The min over the 64 bytes of lo[0..3] | the max over those of hi[0..3] << 8.
std::uint16_t min_max_of(const __m128i* lo, const __m128i* hi) {
  __m128i mn = _mm_min_epu8(_mm_min_epu8(lo[0], lo[1]), _mm_min_epu8(lo[2], lo[3]));
  __m128i mx = _mm_max_epu8(_mm_max_epu8(hi[0], hi[1]), _mm_max_epu8(hi[2], hi[3]));
  mn = _mm_min_epu8(mn, _mm_srli_si128(mn, 8));
  mx = _mm_max_epu8(mx, _mm_srli_si128(mx, 8));
  mn = _mm_min_epu8(mn, _mm_srli_si128(mn, 4));
  mx = _mm_max_epu8(mx, _mm_srli_si128(mx, 4));
  mn = _mm_min_epu8(mn, _mm_srli_si128(mn, 2));
  mx = _mm_max_epu8(mx, _mm_srli_si128(mx, 2));
  mn = _mm_min_epu8(mn, _mm_srli_si128(mn, 1));
  mx = _mm_max_epu8(mx, _mm_srli_si128(mx, 1));
  const unsigned l = static_cast<unsigned>(_mm_cvtsi128_si32(mn)) & 0xffu;
  const unsigned h = static_cast<unsigned>(_mm_cvtsi128_si32(mx)) & 0xffu;
  return static_cast<std::uint16_t>(l | (h << 8));
}

// The element-wise min and max over the 16 rows of bytes [x, x + 64), as 4 x 16 bytes.
void rows_min_max64(const std::array<const std::uint8_t*, 16>& rows, int x, __m128i* lo, __m128i* hi) {
  for (int k = 0; k < 4; ++k) lo[k] = hi[k] = _mm_loadu_si128(reinterpret_cast<const __m128i*>(rows[0] + x + 16 * k));
  for (std::size_t r = 1; r < 16; ++r)
    for (int k = 0; k < 4; ++k) {
      const __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(rows[r] + x + 16 * k));
      lo[k] = _mm_min_epu8(lo[k], v);
      hi[k] = _mm_max_epu8(hi[k], v);
    }
}

#if defined(__GNUC__) && defined(__x86_64__)
// The same with 32-byte loads, for CPUs that have AVX2 (chosen at run time: the build targets
// baseline x86-64). Half the loads and min/max of the SSE2 loop, which is most of a sparse
// volume's voxel pass.
__attribute__((target("avx2"))) void rows_min_max64_avx2(const std::array<const std::uint8_t*, 16>& rows, int x,
                                                          __m128i* lo, __m128i* hi) {
  __m256i l0 = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(rows[0] + x));
  __m256i l1 = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(rows[0] + x + 32));
  __m256i h0 = l0, h1 = l1;
  for (std::size_t r = 1; r < 16; ++r) {
    const __m256i v0 = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(rows[r] + x));
    const __m256i v1 = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(rows[r] + x + 32));
    l0 = _mm256_min_epu8(l0, v0);
    h0 = _mm256_max_epu8(h0, v0);
    l1 = _mm256_min_epu8(l1, v1);
    h1 = _mm256_max_epu8(h1, v1);
  }
  lo[0] = _mm256_castsi256_si128(l0);
  lo[1] = _mm256_extracti128_si256(l0, 1);
  lo[2] = _mm256_castsi256_si128(l1);
  lo[3] = _mm256_extracti128_si256(l1, 1);
  hi[0] = _mm256_castsi256_si128(h0);
  hi[1] = _mm256_extracti128_si256(h0, 1);
  hi[2] = _mm256_castsi256_si128(h1);
  hi[3] = _mm256_extracti128_si256(h1, 1);
}
// Read during static initialisation, possibly before the runtime's own CPU detection has run:
// __builtin_cpu_init first, as GCC's manual asks of code that runs in constructors.
bool cpu_has_avx2() {
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2");
}
const bool kCpuHasAvx2 = cpu_has_avx2();
std::atomic<bool> g_use_avx2{kCpuHasAvx2};
#endif

// 16 bricks of a full brick row of 8-bit values (64 voxels of x from `x`, all 16 rows): each
// row is read once into registers, nothing is stored until the end. Gives each brick's value
// min and max (blo/bhi[0..15]) and those of the 16 together.
void brick_ranges16(const std::array<const std::uint8_t*, 16>& rows, int x, std::uint8_t* blo, std::uint8_t* bhi,
                    unsigned& chunk_lo, unsigned& chunk_hi) {
  __m128i lo[4], hi[4];
#if defined(__GNUC__) && defined(__x86_64__)
  if (g_use_avx2.load(std::memory_order_relaxed))
    rows_min_max64_avx2(rows, x, lo, hi);
  else
#endif
    rows_min_max64(rows, x, lo, hi);
  const std::uint16_t range = min_max_of(lo, hi);
  chunk_lo = range & 0xffu;
  chunk_hi = range >> 8;
  // Each dword is one brick's 4 x entries: reduce it into its low byte, then pack the 16 bytes.
  const __m128i low = _mm_set1_epi32(0xff);
  for (int k = 0; k < 4; ++k) {
    lo[k] = _mm_min_epu8(lo[k], _mm_srli_epi32(lo[k], 8));
    hi[k] = _mm_max_epu8(hi[k], _mm_srli_epi32(hi[k], 8));
    lo[k] = _mm_and_si128(_mm_min_epu8(lo[k], _mm_srli_epi32(lo[k], 16)), low);
    hi[k] = _mm_and_si128(_mm_max_epu8(hi[k], _mm_srli_epi32(hi[k], 16)), low);
  }
  const __m128i pl = _mm_packus_epi16(_mm_packs_epi32(lo[0], lo[1]), _mm_packs_epi32(lo[2], lo[3]));
  const __m128i ph = _mm_packus_epi16(_mm_packs_epi32(hi[0], hi[1]), _mm_packs_epi32(hi[2], hi[3]));
  _mm_storeu_si128(reinterpret_cast<__m128i*>(blo), pl);
  _mm_storeu_si128(reinterpret_cast<__m128i*>(bhi), ph);
}

// The 4 bricks at bytes [x, x + 16) of the 16 rows of a full brick row of 8-bit data, each as
// its 4 z slices (out[k][z]: brick k's rows 4z .. 4z + 3, 4 bytes each, as summarise_slices
// takes them): per slice, a 4x4 transpose of dwords. Replaces 16 4-byte loads a brick.
void block_slices(const std::array<const std::uint8_t*, 16>& rows, int x, __m128i (*out)[4]) {
  for (std::size_t z = 0; z < 4; ++z) {
    const __m128i r0 = _mm_loadu_si128(reinterpret_cast<const __m128i*>(rows[4 * z] + x));
    const __m128i r1 = _mm_loadu_si128(reinterpret_cast<const __m128i*>(rows[4 * z + 1] + x));
    const __m128i r2 = _mm_loadu_si128(reinterpret_cast<const __m128i*>(rows[4 * z + 2] + x));
    const __m128i r3 = _mm_loadu_si128(reinterpret_cast<const __m128i*>(rows[4 * z + 3] + x));
    const __m128i t0 = _mm_unpacklo_epi32(r0, r1), t1 = _mm_unpacklo_epi32(r2, r3);  // bricks 0, 1
    const __m128i t2 = _mm_unpackhi_epi32(r0, r1), t3 = _mm_unpackhi_epi32(r2, r3);  // bricks 2, 3
    out[0][z] = _mm_unpacklo_epi64(t0, t1);
    out[1][z] = _mm_unpackhi_epi64(t0, t1);
    out[2][z] = _mm_unpacklo_epi64(t2, t3);
    out[3][z] = _mm_unpackhi_epi64(t2, t3);
  }
}
#endif

// Everything the builder keeps of one brick, from its 64 alphas (padding 0).
#if defined(__SSE2__)
// SSE2 (every x86-64): the brick is four 16-byte z slices of 4x4 voxels. Sum by psadbw,
// min/max by pminub/pmaxub, voxel bits by one compare and movemask a slice, and sub-cell
// uniformity from equal neighbours along x (bytes i, i ^ 1), y (dwords, i ^ 4) and z (slices).
// `v` holds the 4 slices in registers (built there by row_summaries: loading 16 bytes just
// stored as 4 words would stall on store forwarding).
// `known_range` >= 0: the brick's alpha range, already known exactly (no reduction needed).
void summarise_slices(const __m128i* v, std::size_t b, const BrickRowOutput& out, int known_range = -1) {
  const __m128i zero = _mm_setzero_si128();
  __m128i sad = _mm_add_epi64(_mm_add_epi64(_mm_sad_epu8(v[0], zero), _mm_sad_epu8(v[1], zero)),
                              _mm_add_epi64(_mm_sad_epu8(v[2], zero), _mm_sad_epu8(v[3], zero)));
  sad = _mm_add_epi64(sad, _mm_srli_si128(sad, 8));
  out.sums[b] = static_cast<std::uint32_t>(_mm_cvtsi128_si32(sad));
  if (out.ranges) out.ranges[b] = known_range >= 0 ? static_cast<std::uint16_t>(known_range) : min_max_of(v, v);
  if (!out.voxel_bits) return;
  std::uint64_t bits = 0;
  if (out.exists_from <= 255) {
    const __m128i e = _mm_set1_epi8(static_cast<char>(out.exists_from));
    for (int k = 0; k < 4; ++k) {
      const __m128i ge = _mm_cmpeq_epi8(_mm_max_epu8(v[k], e), v[k]);  // v >= e, unsigned
      bits |= static_cast<std::uint64_t>(static_cast<unsigned>(_mm_movemask_epi8(ge)) & 0xffffu) << (16 * k);
    }
  }
  __m128i same[4];
  for (int k = 0; k < 4; ++k) {
    const __m128i xs = _mm_or_si128(_mm_slli_epi16(v[k], 8), _mm_srli_epi16(v[k], 8));
    const __m128i ys = _mm_shuffle_epi32(v[k], _MM_SHUFFLE(2, 3, 0, 1));
    same[k] = _mm_and_si128(_mm_cmpeq_epi8(v[k], xs), _mm_cmpeq_epi8(v[k], ys));
  }
  std::uint8_t uniform = 0;
  for (int sz = 0; sz < 2; ++sz) {
    const __m128i all = _mm_and_si128(_mm_and_si128(same[2 * sz], same[2 * sz + 1]),
                                      _mm_cmpeq_epi8(v[2 * sz], v[2 * sz + 1]));
    const unsigned m = static_cast<unsigned>(_mm_movemask_epi8(all));
    for (int sy = 0; sy < 2; ++sy)
      for (int sx = 0; sx < 2; ++sx) {
        const unsigned cell = 0x33u << (2 * sx + 8 * sy);
        if ((m & cell) == cell) uniform = static_cast<std::uint8_t>(uniform | (1u << (sx | (sy << 1) | (sz << 2))));
      }
  }
  out.voxel_bits[b] = bits;
  out.uniform[b] = uniform;
}

// The same summary under a two-valued table (alpha a0 where the value is 0, a1 != a0
// elsewhere) from the brick's values `v`: the alphas follow the non-zero bits, so the sum is a
// popcount, a sub-cell is uniform iff its 8 bits agree, and a voxel is above the threshold
// where its value's alpha is (a0 may be the larger). `range` is the brick's alpha range.
void summarise_two_valued(const __m128i* v, std::size_t b, const BrickRowOutput& out, std::uint16_t range, unsigned a0,
                          unsigned a1) {
  const __m128i zero = _mm_setzero_si128();
  std::uint64_t nonzero = 0;
  for (int k = 0; k < 4; ++k)
    nonzero |= static_cast<std::uint64_t>(~static_cast<unsigned>(_mm_movemask_epi8(_mm_cmpeq_epi8(v[k], zero))) & 0xffffu)
               << (16 * k);
  const unsigned n1 = detail::popcount64(nonzero);
  out.sums[b] = n1 * a1 + (64u - n1) * a0;
  if (out.ranges) out.ranges[b] = range;
  if (!out.voxel_bits) return;
  out.voxel_bits[b] = (a0 >= out.exists_from ? ~nonzero : 0) | (a1 >= out.exists_from ? nonzero : 0);
  out.uniform[b] = static_cast<std::uint8_t>(~(detail::sub_cells_any(nonzero) & detail::sub_cells_any(~nonzero)));
}

void summarise_brick(const std::uint8_t* a, std::size_t b, const BrickRowOutput& out) {
  __m128i v[4];
  for (int k = 0; k < 4; ++k) v[k] = _mm_loadu_si128(reinterpret_cast<const __m128i*>(a + 16 * k));
  summarise_slices(v, b, out);
}
#else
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
#endif

constexpr int kMaxBricks = 256;  // bricks one row_summaries call takes

// One brick row of a volume: its (up to) 16 x rows, row r = y + ny * z, and how its alphas
// are read.
template <class T>
struct BrickRow {
  std::array<const T*, 16> rows{};
  int nrows = 0;
  int ny = 0;              // rows a slice
  int w = 0;               // voxels along x
  int nb = 0;              // bricks
  int y_end = 0;           // the first y past the row
  bool partial_rows = false;  // rows or slices past the volume's edge: padding, alpha 0
  const std::uint8_t* lut = nullptr;
  bool two_valued = false;   // 8-bit values under a two-valued table
  bool from_values = false;  // 8-bit values whose alphas follow from the values themselves
  int fused = 0;  // bricks [0, fused) read 16 at a time, with their group's alpha range
};

template <class T>
BrickRow<T> brick_row(const voxel::DenseVolume<T>& volume, const AlphaLut& alpha, int bx0, int bx1, int by, int bz) {
  const glm::ivec3 d = volume.dims();
  BrickRow<T> r;
  r.lut = alpha.table().data();
  r.two_valued = sizeof(T) == 1 && !alpha.identity() && alpha.two_valued();
  r.from_values = sizeof(T) == 1 && (alpha.identity() || r.two_valued);
  const int x0 = bx0 * 4, x1 = std::min(bx1 * 4, d.x);
  r.w = x1 - x0;
  const int y0 = by * 4, z0 = bz * 4, z1 = std::min(z0 + 4, d.z);
  r.y_end = std::min(y0 + 4, d.y);
  r.ny = r.y_end - y0;
  r.partial_rows = r.ny < 4 || z1 - z0 < 4;
  for (int z = z0; z < z1; ++z)
    for (int y = y0; y < r.y_end; ++y) r.rows[static_cast<std::size_t>(r.nrows++)] = volume.data().data() + volume.index(x0, y, z);
  r.nb = bx1 - bx0;
  return r;
}

// The next brick row's rows (y + 4), which the pass reads after this one: asked for now so
// that they arrive while this row is summarised.
template <class T>
void prefetch_next_brick_row(const BrickRow<T>& r, glm::ivec3 d) {
  constexpr int kAheadY = 4;  // one brick row; 8 measured no different
  if (r.y_end + kAheadY > d.y) return;
  for (int i = 0; i < r.nrows; ++i)
    for (int x = 0; x < r.w * static_cast<int>(sizeof(T)); x += 64)
      __builtin_prefetch(reinterpret_cast<const char*>(r.rows[static_cast<std::size_t>(i)] + kAheadY * d.x) + x);
}

// The value ranges of bricks [r.fused, r.nb): the element-wise min/max over the rows, then each
// brick's of its 4 entries (padding past the row's end is left out).
template <class T>
void tail_value_ranges(const voxel::DenseVolume<T>& volume, const BrickRow<T>& r, T* blo, T* bhi) {
  const int xs = 4 * r.fused, wr = r.w - xs;
  std::array<T, 4 * kMaxBricks> mn, mx;
  bool done = false;
#if defined(__SSE2__)
  if constexpr (sizeof(T) == 1) {
    // A tail of at most 32 values (the x edge of a row of full bricks, e.g. brain's last 5,
    // menger's 17): one or two 16-byte loads a row instead of a call each. The bytes past w
    // belong to the next row or slice and are left out by brick_min_max; the last row's
    // loads must stay inside the volume.
    // (Compared as offsets: a pointer past the end of the array would be undefined.)
    const std::size_t last_row = static_cast<std::size_t>(r.rows[static_cast<std::size_t>(r.nrows - 1)] - volume.data().data());
    const int chunks = (wr + 15) / 16;
    if (chunks <= 2 && last_row + static_cast<std::size_t>(xs + 16 * chunks) <= volume.data().size()) {
      for (int c = 0; c < chunks; ++c) {
        const int o = xs + 16 * c;
        __m128i lo = _mm_loadu_si128(reinterpret_cast<const __m128i*>(r.rows[0] + o)), hi = lo;
        for (int i = 1; i < r.nrows; ++i) {
          const __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(r.rows[static_cast<std::size_t>(i)] + o));
          lo = _mm_min_epu8(lo, v);
          hi = _mm_max_epu8(hi, v);
        }
        _mm_storeu_si128(reinterpret_cast<__m128i*>(mn.data() + 16 * c), lo);
        _mm_storeu_si128(reinterpret_cast<__m128i*>(mx.data() + 16 * c), hi);
      }
      done = true;
    }
  }
#endif
  if (!done) {
    std::copy(r.rows[0] + xs, r.rows[0] + r.w, mn.data());
    std::copy(r.rows[0] + xs, r.rows[0] + r.w, mx.data());
    for (int i = 1; i < r.nrows; ++i) min_max_into(mn.data(), mx.data(), r.rows[static_cast<std::size_t>(i)] + xs, wr);
  }
  brick_min_max(mn.data(), mx.data(), wr, r.nb - r.fused, blo + r.fused, bhi + r.fused);
}

// Pass 1: each brick's value range into blo/bhi. Full rows of 8-bit data go 16 bricks at a time
// (each brick row read once, in registers): bricks [0, r.fused) come with the alpha range of
// their group of 16 in group_range, which decides a group of empty space or solid interior at
// once.
template <class T>
void brick_value_ranges(const voxel::DenseVolume<T>& volume, const AlphaLut& alpha, BrickRow<T>& r, T* blo, T* bhi,
                        std::uint16_t* group_range) {
  r.fused = 0;
#if defined(__SSE2__)
  if constexpr (sizeof(T) == 1) {
    if (!r.partial_rows)
      for (; 4 * r.fused + 64 <= r.w; r.fused += 16) {
        unsigned glo, ghi;
        brick_ranges16(r.rows, 4 * r.fused, blo + r.fused, bhi + r.fused, glo, ghi);
        group_range[r.fused / 16] = alpha.alpha_range(glo, ghi);
      }
  }
#else
  (void)alpha;
  (void)group_range;
#endif
  if (r.fused < r.nb) tail_value_ranges(volume, r, blo, bhi);
}

#if defined(__SSE2__)
// The slices of the block of 4 bricks last transposed (block_slices), kept for its bricks.
struct BlockSlices {
  int block = -1;
  __m128i v[4][4];
};
#else
struct BlockSlices {};
#endif

// Pass 2 for brick b (x in [xs, xe) of the row) whose alphas are not all one value: its alphas
// looked up from cache (its rows were just read), or its values taken as they are where they
// decide, and summarised. `range` is its alpha range.
template <class T>
void summarise_mixed_brick(const BrickRow<T>& r, int b, int xs, int xe, std::uint16_t range, BlockSlices& cache,
                           const BrickRowOutput& out) {
  const std::uint8_t* lut = r.lut;
  if (!r.partial_rows && xe - xs == 4) {
#if defined(__SSE2__)
    // Slice z (16 bytes) is rows 4z .. 4z + 3, 4 alphas each.
    __m128i v[4];
    bool have_slices = false;
    if constexpr (sizeof(T) == 1) {
      if (r.from_values && b < r.fused) {
        // Bricks of the fused groups, values as they are: their slices come from the
        // transpose of their block of 4 (once per block that has a brick to summarise).
        if (b / 4 != cache.block) {
          cache.block = b / 4;
          block_slices(r.rows, 16 * cache.block, cache.v);
        }
        for (int z = 0; z < 4; ++z) v[z] = cache.v[b % 4][z];
        have_slices = true;
      }
    }
    for (int z = 0; z < 4 && !have_slices; ++z) {
      std::array<int, 4> words;
      for (int y = 0; y < 4; ++y) {
        const T* row = r.rows[static_cast<std::size_t>(4 * z + y)] + xs;
        if constexpr (sizeof(T) == 1) {
          if (r.from_values) {
            std::memcpy(&words[static_cast<std::size_t>(y)], row, 4);  // the values, for now
            continue;
          }
        }
        words[static_cast<std::size_t>(y)] = static_cast<int>(lut[row[0]] | (lut[row[1]] << 8) | (lut[row[2]] << 16) |
                                                          (static_cast<std::uint32_t>(lut[row[3]]) << 24));
      }
      v[z] = _mm_set_epi32(words[3], words[2], words[1], words[0]);
    }
    if (r.two_valued) {
      summarise_two_valued(v, static_cast<std::size_t>(b), out, range, lut[0], lut[1]);
      return;
    }
    // Alphas computed from the values have the range alpha_range gave: the values' min and
    // max are voxels of this brick, and the table maps [vlo, vhi] onto exactly the alphas
    // those and the values between them can take here (all of them under identity; lut[0]
    // iff vlo is 0 and lut[1] iff vhi is not, under two values).
    summarise_slices(v, static_cast<std::size_t>(b), out, r.from_values ? static_cast<int>(range) : -1);
    return;
#else
    (void)cache;
    (void)range;
#endif
  }
  std::array<std::uint8_t, 64> a;
  if (!r.partial_rows && xe - xs == 4) {
    // 16 rows of 4: row i = y + 4z is a[4i .. 4i + 3].
    for (int i = 0; i < 16; ++i) {
      const T* row = r.rows[static_cast<std::size_t>(i)] + xs;
      std::uint8_t* dst = a.data() + 4 * i;
      dst[0] = lut[row[0]];
      dst[1] = lut[row[1]];
      dst[2] = lut[row[2]];
      dst[3] = lut[row[3]];
    }
  } else {
    a.fill(0);
    for (int i = 0; i < r.nrows; ++i) {
      const T* row = r.rows[static_cast<std::size_t>(i)];
      std::uint8_t* dst = a.data() + 4 * (i % r.ny) + 16 * (i / r.ny);
      for (int x = xs; x < xe; ++x) dst[x - xs] = lut[row[x]];
    }
  }
  summarise_brick(a.data(), static_cast<std::size_t>(b), out);
}

// One brick row, read once. Pass 1 gives each brick's value range: for full rows of 8-bit data
// 16 bricks at a time in registers (brick_ranges16), else from the element-wise value min and
// max over the row's (up to) 16 x rows, each brick's the min/max of 4 entries. The transfer
// function's alpha range over it decides every brick whose alphas are all equal (a group of 16
// at once where the group's range does). Pass 2 looks up the alphas of the other bricks only,
// from cache (their rows were just read).
template <class T>
void row_summaries(const voxel::DenseVolume<T>& volume, const AlphaLut& alpha, int bx0, int bx1, int by, int bz,
                   const BrickRowOutput& out) {
  RUBBLE_ASSERT(bx1 - bx0 <= kMaxBricks && bx0 < bx1, "row_summaries: at most 256 bricks at a time");
  BrickRow<T> r = brick_row(volume, alpha, bx0, bx1, by, bz);
  prefetch_next_brick_row(r, volume.dims());
  std::array<T, kMaxBricks> blo, bhi;
  std::array<std::uint16_t, kMaxBricks / 16> group_range;
  brick_value_ranges(volume, alpha, r, blo.data(), bhi.data(), group_range.data());
  BlockSlices cache;
  // Runs of bricks with the same value range (empty space) share one alpha_range lookup.
  T last_lo = blo[0], last_hi = bhi[0];
  std::uint16_t range = alpha.alpha_range(last_lo, last_hi);
  for (int b = 0; b < r.nb; ++b) {
    if (b < r.fused && b % 16 == 0) {
      const std::uint16_t g = group_range[static_cast<std::size_t>(b / 16)];
      if ((g & 0xffu) == (g >> 8)) {
        // 16 full bricks whose voxels all have alpha `g & 0xff`.
        const unsigned alo = g & 0xffu;
        std::fill_n(out.sums + b, 16, 64u * alo);
        if (out.ranges) std::fill_n(out.ranges + b, 16, static_cast<std::uint16_t>(alo | (alo << 8)));
        b += 15;
        continue;
      }
    }
    const int xs = b * 4, xe = std::min(xs + 4, r.w);
    const T vlo = blo[static_cast<std::size_t>(b)], vhi = bhi[static_cast<std::size_t>(b)];
    if (vlo != last_lo || vhi != last_hi) {
      last_lo = vlo;
      last_hi = vhi;
      range = alpha.alpha_range(vlo, vhi);
    }
    const unsigned alo = range & 0xffu, ahi = range >> 8;
    const bool partial = r.partial_rows || xe - xs < 4;
    if (alo == ahi && (alo == 0 || !partial)) {
      // Every voxel has alpha `alo` (a brick at the edge only when that is 0, like its padding).
      out.sums[b] = 64u * alo;
      if (out.ranges) out.ranges[b] = static_cast<std::uint16_t>(alo | (alo << 8));
      continue;
    }
    summarise_mixed_brick(r, b, xs, xe, range, cache, out);
  }
}

}  // namespace

void set_voxel_pass_simd(VoxelPassSimd simd) {
#if defined(__SSE2__) && defined(__GNUC__) && defined(__x86_64__)
  g_use_avx2.store(simd == VoxelPassSimd::Best && kCpuHasAvx2);
#else
  (void)simd;
#endif
}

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
