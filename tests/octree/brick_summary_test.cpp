// The voxel pass decides bricks from their value range through the transfer function's alpha
// range (AlphaLut::alpha_range) and keeps each mixed brick's voxel bits for emission. These
// tests hold it to a per-voxel reference on the inputs that can go wrong: bricks whose values
// straddle a transfer-function step or the threshold, non-monotone alpha, 16-bit data through
// a window, partial bricks at the edges of non-power-of-two volumes, and the 197x233x189 brain.

#include <gtest/gtest.h>

#include <limits>

#include "decode_check.hpp"
#include "octree_test_volumes.hpp"
#include "rubble/octree/alpha_reader.hpp"
#include "rubble/octree/full_build.hpp"
#include "rubble/octree/inspect.hpp"
#include "rubble/octree/pyramid_builder.hpp"
#include "rubble/voxel/raw_io.hpp"
#include "test_support.hpp"

namespace rubble::octree {
namespace {

// Sub-cell (2^3) of voxel i = x | y << 2 | z << 4 of a brick, and the first voxel of sub-cell s.
int detail_sub_cell(int i) { return ((i >> 1) & 1) | (((i >> 3) & 1) << 1) | (((i >> 5) & 1) << 2); }
int first_of(int s) { return (s & 1) * 2 + ((s >> 1) & 1) * 8 + ((s >> 2) & 1) * 32; }

// Alpha 0 below 100, 1 from 101: a step two values wide.
AlphaLut step_lut8() {
  auto tf = voxel::TransferFunction::from_points({{0.0f, glm::vec4(0.0f)},
                                                  {100.0f, glm::vec4(0.0f)},
                                                  {101.0f, glm::vec4(1.0f)},
                                                  {255.0f, glm::vec4(1.0f)}});
  return AlphaLut::from_transfer_function8(tf.value());
}

// Alpha high at both ends and 0 in the middle: a value range can span a hole.
AlphaLut notch_lut8() {
  auto tf = voxel::TransferFunction::from_points({{0.0f, glm::vec4(1.0f)},
                                                  {90.0f, glm::vec4(1.0f)},
                                                  {120.0f, glm::vec4(0.0f)},
                                                  {140.0f, glm::vec4(0.0f)},
                                                  {170.0f, glm::vec4(0.6f)},
                                                  {255.0f, glm::vec4(0.6f)}});
  return AlphaLut::from_transfer_function8(tf.value());
}

// 16-bit: window 1000..3000 onto the step above.
AlphaLut step_lut16() {
  auto tf = voxel::TransferFunction::from_points({{0.0f, glm::vec4(0.0f)},
                                                  {100.0f, glm::vec4(0.0f)},
                                                  {101.0f, glm::vec4(1.0f)},
                                                  {255.0f, glm::vec4(1.0f)}},
                                                 {1000.0f, 3000.0f});
  return AlphaLut::from_transfer_function16(tf.value());
}

TEST(BrickSummary, AlphaRangeMatchesTheTable) {
  Rng rng(3);
  for (const AlphaLut& lut : {step_lut8(), notch_lut8(), AlphaLut::solid8(), test::ramp_lut(), step_lut16()}) {
    const auto n = static_cast<std::uint32_t>(lut.table().size());
    for (int i = 0; i < 4000; ++i) {
      std::uint32_t lo = static_cast<std::uint32_t>(rng.uniform_int(0, n - 1));
      // Short and long runs, the whole table included.
      std::uint32_t hi = i % 3 == 0 ? std::min(n - 1, lo + static_cast<std::uint32_t>(rng.uniform_int(0, 5)))
                                    : static_cast<std::uint32_t>(rng.uniform_int(0, n - 1));
      if (i == 0) lo = 0, hi = n - 1;
      if (hi < lo) std::swap(lo, hi);
      unsigned mn = 255, mx = 0;
      for (std::uint32_t v = lo; v <= hi; ++v) {
        mn = std::min<unsigned>(mn, lut(v));
        mx = std::max<unsigned>(mx, lut(v));
      }
      ASSERT_EQ(lut.alpha_range(lo, hi), mn | (mx << 8)) << lo << ".." << hi << " of " << n;
    }
  }
}

// Values that straddle `edge` brick by brick: each brick gets a random base near the edge and a
// random spread, some bricks constant, some one voxel off.
template <class T>
voxel::DenseVolume<T> straddling(glm::ivec3 dims, int edge, int spread, std::uint64_t seed) {
  auto v = voxel::DenseVolume<T>::create(dims).value();
  Rng rng(seed);
  auto data = v.mutable_data();
  const glm::ivec3 bricks = (dims + 3) / 4;
  std::vector<int> base(static_cast<std::size_t>(bricks.x) * bricks.y * bricks.z), kind(base.size());
  for (std::size_t i = 0; i < base.size(); ++i) {
    base[i] = edge + static_cast<int>(rng.uniform_int(-spread, spread));
    kind[i] = static_cast<int>(rng.uniform_int(0, 3));  // 0 constant, 1 one voxel off, 2-3 noisy
  }
  for (int z = 0; z < dims.z; ++z)
    for (int y = 0; y < dims.y; ++y)
      for (int x = 0; x < dims.x; ++x) {
        const std::size_t b = (static_cast<std::size_t>(z / 4) * bricks.y + y / 4) * bricks.x + x / 4;
        int value = base[b];
        if (kind[b] == 1 && (x & 3) == 1 && (y & 3) == 2 && (z & 3) == 3) value += 1;
        if (kind[b] >= 2) value += static_cast<int>(rng.uniform_int(-2, 2));
        data[v.index(x, y, z)] = static_cast<T>(std::clamp(value, 0, static_cast<int>(std::numeric_limits<T>::max())));
      }
  return v;
}

// Bricks a test saw with unequal alphas (mixed) and with one alpha (decided by the value range).
struct Seen {
  std::size_t mixed = 0, decided = 0;
};

// Every brick's summary against its 64 alphas read one by one.
void expect_summaries_match(const AlphaReader& reader, float threshold, Seen& seen) {
  const glm::ivec3 bricks = (reader.dims() + 3) / 4;
  unsigned exists_from = 256;
  for (unsigned a = 0; a < 256 && exists_from == 256; ++a)
    if (exists_at(a, 1, threshold)) exists_from = a;
  const auto n = static_cast<std::size_t>(bricks.x);
  std::vector<std::uint32_t> sums(n);
  std::vector<std::uint16_t> ranges(n);
  std::vector<std::uint64_t> bits(n);
  std::vector<std::uint8_t> uniform(n);
  std::size_t& mixed = seen.mixed;
  std::size_t& decided = seen.decided;
  std::size_t wrong = 0;
  for (int bz = 0; bz < bricks.z; ++bz)
    for (int by = 0; by < bricks.y; ++by) {
      std::fill(bits.begin(), bits.end(), 0x5a5a5a5a5a5a5a5aull);  // "not written"
      // Uneven chunks, so that chunk starts other than 0 are exercised.
      for (int bx0 = 0; bx0 < bricks.x;) {
        const int bx1 = std::min(bricks.x, bx0 + 1 + (bx0 % 5));
        BrickRowOutput out{sums.data() + bx0, ranges.data() + bx0, bits.data() + bx0, uniform.data() + bx0, exists_from};
        reader.brick_summaries(bx0, bx1, by, bz, out);
        bx0 = bx1;
      }
      for (int bx = 0; bx < bricks.x; ++bx) {
        std::array<std::uint8_t, 64> a;
        reader.read_brick({bx, by, bz}, a.data());
        std::uint32_t sum = 0;
        unsigned lo = 255, hi = 0;
        std::uint64_t want_bits = 0;
        for (int i = 0; i < 64; ++i) {
          sum += a[static_cast<std::size_t>(i)];
          lo = std::min<unsigned>(lo, a[static_cast<std::size_t>(i)]);
          hi = std::max<unsigned>(hi, a[static_cast<std::size_t>(i)]);
          if (exists_at(a[static_cast<std::size_t>(i)], 1, threshold)) want_bits |= std::uint64_t{1} << i;
        }
        const auto b = static_cast<std::size_t>(bx);
        bool ok = sums[b] == sum && ranges[b] == (lo | (hi << 8));
        if (lo != hi) {
          ++mixed;
          std::uint8_t want_uniform = 0;
          for (int s = 0; s < 8; ++s) {
            bool same = true;
            for (int i = 0; i < 64; ++i)
              if (detail_sub_cell(i) == s && a[static_cast<std::size_t>(i)] != a[static_cast<std::size_t>(first_of(s))])
                same = false;
            if (same) want_uniform = static_cast<std::uint8_t>(want_uniform | (1u << s));
          }
          ok = ok && bits[b] == want_bits && uniform[b] == want_uniform;
        } else {
          ++decided;
        }
        if (!ok && ++wrong <= 3)
          ADD_FAILURE() << "brick (" << bx << "," << by << "," << bz << "): sum " << sums[b] << " want " << sum
                        << ", range " << ranges[b] << " want " << (lo | (hi << 8)) << ", bits " << bits[b] << " want "
                        << want_bits;
      }
    }
  EXPECT_EQ(wrong, 0u);
}

// The inputs are meant to be hard: both kinds of brick occur.
void expect_both_kinds(const Seen& seen) {
  EXPECT_GT(seen.mixed, 0u);
  EXPECT_GT(seen.decided, 0u);
}

// The tree decodes to the volume voxel for voxel (the exact rule's meaning).
template <class T>
void expect_reproduces(const voxel::DenseVolume<T>& v, const AlphaLut& lut, float threshold) {
  const Octree tree = build_octree(v, lut, {-1, threshold, SubdivisionRule::Exact});
  EXPECT_EQ(test::count_misdecoded(v, lut, tree), 0u);
  const glm::ivec3 d = v.dims();
  // An incremental update over the whole volume gives the same tree as the full build.
  OctreeBuilder builder(d, {-1, threshold, SubdivisionRule::Exact});
  const VolumeAlphaReader<T> reader(v, lut);
  builder.update(reader, voxel::DirtyBox{glm::ivec3(0), d});
  const Octree updated = builder.emit(reader);
  EXPECT_TRUE(updated.nodes == tree.nodes);
  EXPECT_TRUE(updated.bricks == tree.bricks);
}

TEST(BrickSummary, BricksStraddlingTheTransferFunctionStep8Bit) {
  Seen seen;
  for (glm::ivec3 dims : {glm::ivec3(64), glm::ivec3(13, 7, 9), glm::ivec3(37, 41, 3), glm::ivec3(1, 1, 70)}) {
    SCOPED_TRACE(voxel::dims_string(dims));
    const auto v = straddling<std::uint8_t>(dims, 100, 3, static_cast<std::uint64_t>(dims.x * 7 + dims.z));
    for (const AlphaLut& lut : {step_lut8(), test::ramp_lut()}) {
      const VolumeAlphaReader<std::uint8_t> reader(v, lut);
      for (float threshold : {0.0f, 0.3f, 0.39f}) {
        expect_summaries_match(reader, threshold, seen);
        expect_reproduces(v, lut, threshold);
      }
    }
  }
  expect_both_kinds(seen);
}

TEST(BrickSummary, NonMonotoneTransferFunction) {
  Seen seen;
  // Values 80..180 span the notch (alpha 0 at 120..140) between two opaque ranges.
  for (int edge : {100, 130, 160}) {
    const auto v = straddling<std::uint8_t>({29, 31, 30}, edge, 25, static_cast<std::uint64_t>(edge));
    const AlphaLut lut = notch_lut8();
    const VolumeAlphaReader<std::uint8_t> reader(v, lut);
    for (float threshold : {0.0f, 0.5f}) {
      expect_summaries_match(reader, threshold, seen);
      expect_reproduces(v, lut, threshold);
    }
  }
  expect_both_kinds(seen);
}

// Tables whose alphas the voxel pass computes from the values instead of looking them up:
// the identity (the ramp) and two-valued ones, here with an alpha other than 0 for value 0.
TEST(BrickSummary, IdentityAndTwoValuedTablesWithoutLookups) {
  auto tf = voxel::TransferFunction::from_points({{0.0f, glm::vec4(0.4f)}, {1.0f, glm::vec4(1.0f)}, {255.0f, glm::vec4(1.0f)}});
  ASSERT_TRUE(tf.ok());
  const AlphaLut opaque_zero = AlphaLut::from_transfer_function8(tf.value());
  ASSERT_TRUE(opaque_zero.two_valued());
  ASSERT_NE(opaque_zero(0), 0);
  // And one where value 0 is the more opaque: at threshold 0.5 only the zeros exist.
  auto inverted_tf = voxel::TransferFunction::from_points({{0.0f, glm::vec4(1.0f)}, {1.0f, glm::vec4(0.2f)}, {255.0f, glm::vec4(0.2f)}});
  ASSERT_TRUE(inverted_tf.ok());
  const AlphaLut inverted = AlphaLut::from_transfer_function8(inverted_tf.value());
  ASSERT_TRUE(inverted.two_valued());
  ASSERT_GT(inverted(0), inverted(1));
  ASSERT_TRUE(test::ramp_lut().identity());
  ASSERT_TRUE(AlphaLut::solid8().two_valued());
  Seen seen;
  for (glm::ivec3 dims : {glm::ivec3(64), glm::ivec3(71, 9, 13), glm::ivec3(81, 10, 9)}) {
    SCOPED_TRACE(voxel::dims_string(dims));
    const auto v = straddling<std::uint8_t>(dims, 1, 2, static_cast<std::uint64_t>(dims.x + dims.y));
    for (const AlphaLut& lut : {opaque_zero, inverted, AlphaLut::solid8(), test::ramp_lut()}) {
      const VolumeAlphaReader<std::uint8_t> reader(v, lut);
      for (float threshold : {0.0f, 0.5f}) {
        expect_summaries_match(reader, threshold, seen);
        expect_reproduces(v, lut, threshold);
      }
    }
  }
  expect_both_kinds(seen);
}

TEST(BrickSummary, SixteenBitDataThroughAWindow) {
  Seen seen;
  // The step sits at about 1000 + 100.5 / 255 * 2000 = 1788; straddle it, and the window's ends.
  for (int edge : {1788, 1000, 3000}) {
    const auto v = straddling<std::uint16_t>({45, 22, 19}, edge, 12, static_cast<std::uint64_t>(edge));
    const AlphaLut lut = step_lut16();
    const VolumeAlphaReader<std::uint16_t> reader(v, lut);
    expect_summaries_match(reader, 0.0f, seen);
    expect_reproduces(v, lut, 0.0f);
  }
  expect_both_kinds(seen);
}

TEST(BrickSummary, TheBrain197x233x189) {
  Seen seen;
  auto brain = voxel::load_raw(test::testdata_dir() / "raw" / "mni152_gm_197x233x189_u8.raw.gz",
                               {{197, 233, 189}, glm::vec3(1.0f), 8, voxel::Endian::Little, voxel::Compression::Auto});
  ASSERT_TRUE(brain.ok()) << brain.error().message;
  const auto& v = std::get<voxel::Volume8>(brain.value());
  const AlphaLut lut = test::ramp_lut();
  const VolumeAlphaReader<std::uint8_t> reader(v, lut);
  expect_summaries_match(reader, 0.0f, seen);
  expect_reproduces(v, lut, 0.0f);
  expect_reproduces(v, step_lut8(), 0.0f);
  expect_both_kinds(seen);
}

// build_octree keeps its builder between calls of the same shape: a build after another
// volume of the same dims (denser, then emptier) must give the tree a fresh builder gives.
TEST(BrickSummary, KeptBuilderGivesTheTreeOfAFreshOne) {
  const AlphaLut lut = step_lut8();
  const glm::ivec3 dims(45, 30, 33);
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    for (float threshold : {0.0f, 0.3f}) {
      const auto dense = straddling<std::uint8_t>(dims, 100, 3, seed);
      const auto sparse = test::random_blobs(dims, seed, 2);
      for (const voxel::Volume8* v : {&dense, &sparse, &dense}) {
        const BuildSettings s{-1, threshold, SubdivisionRule::Exact};
        const Octree kept = build_octree(*v, lut, s);
        OctreeBuilder fresh(dims, s);
        const VolumeAlphaReader<std::uint8_t> reader(*v, lut);
        fresh.compute_all(reader);
        const Octree want = fresh.emit(reader);
        EXPECT_TRUE(kept.nodes == want.nodes);
        EXPECT_TRUE(kept.bricks == want.bricks);
        EXPECT_EQ(kept.root_subdivided, want.root_subdivided);
      }
      // A build of another shape in between replaces the kept builder.
      (void)build_octree(test::random_blobs({9, 9, 9}, seed), lut, {});
    }
  }
}

}  // namespace
}  // namespace rubble::octree
