#include <gtest/gtest.h>
#include <zlib.h>

#include <fstream>

#include "rubble/core/file.hpp"
#include "rubble/core/rng.hpp"
#include "rubble/voxel/raw_io.hpp"
#include "rubble/voxel/volume_stats.hpp"
#include "test_support.hpp"

namespace rubble::voxel {
namespace {

class RawIo : public testing::Test {
 protected:
  void SetUp() override { dir = test::scratch_dir("raw"); }
  void TearDown() override { std::filesystem::remove_all(dir); }
  std::filesystem::path dir;
};

template <class T>
DenseVolume<T> random_volume(glm::ivec3 dims, std::uint64_t seed) {
  auto v = DenseVolume<T>::create(dims, {0.5f, 1.0f, 2.5f}).value();
  Rng rng(seed);
  for (auto& x : v.mutable_data()) x = static_cast<T>(rng.next_u64());
  return v;
}

TEST_F(RawIo, RoundTripsEveryDepthEndianAndCompression) {
  for (int bits : {8, 16})
    for (Endian e : {Endian::Little, Endian::Big})
      for (Compression c : {Compression::None, Compression::Gzip}) {
        const glm::ivec3 dims(13, 7, 5);
        ScalarVolume original = bits == 8 ? ScalarVolume(random_volume<std::uint8_t>(dims, 1))
                                          : ScalarVolume(random_volume<std::uint16_t>(dims, 2));
        RawFormat f;
        f.endian = e;
        f.compression = c;
        const auto path = dir / str("v", bits, int(e), int(c), ".raw");
        ASSERT_TRUE(save_raw(path, original, f));
        // Loading through the sidecar alone gives back the same voxels and spacing.
        auto format = resolve_raw_format(path);
        ASSERT_TRUE(format) << format.error().message;
        EXPECT_EQ(format->dims, dims);
        EXPECT_EQ(format->bits, bits);
        auto loaded = load_raw(path, format.value());
        ASSERT_TRUE(loaded) << loaded.error().message;
        std::visit(
            [&](const auto& a) {
              using V = std::decay_t<decltype(a)>;
              const V& b = std::get<V>(loaded.value());
              ASSERT_TRUE(std::equal(a.data().begin(), a.data().end(), b.data().begin()));
              EXPECT_EQ(b.spacing(), a.spacing());
            },
            original);
      }
}

TEST_F(RawIo, BigEndianBytesAreSwapped) {
  const std::vector<std::uint8_t> bytes = {0x12, 0x34, 0x00, 0xff};
  ASSERT_TRUE(write_file_bytes(dir / "be.raw", bytes));
  RawFormat f;
  f.dims = {2, 1, 1};
  f.bits = 16;
  f.endian = Endian::Big;
  auto v = load_raw(dir / "be.raw", f);
  ASSERT_TRUE(v);
  EXPECT_EQ(std::get<Volume16>(v.value()).get(0, 0, 0), 0x1234);
  EXPECT_EQ(std::get<Volume16>(v.value()).get(1, 0, 0), 0x00ff);
  f.endian = Endian::Little;
  EXPECT_EQ(std::get<Volume16>(load_raw(dir / "be.raw", f).value()).get(0, 0, 0), 0x3412);
}

TEST_F(RawIo, TruncatedAndOversizedFilesNameBothSizes) {
  ASSERT_TRUE(write_file_bytes(dir / "short.raw", std::vector<std::uint8_t>(99, 1)));
  RawFormat f;
  f.dims = {10, 10, 1};
  auto shorter = load_raw(dir / "short.raw", f);
  ASSERT_FALSE(shorter);
  EXPECT_NE(shorter.error().message.find("short.raw: file is truncated: 99 bytes, 100 expected"),
            std::string::npos) << shorter.error().message;
  f.dims = {7, 7, 1};
  auto longer = load_raw(dir / "short.raw", f);
  ASSERT_FALSE(longer);
  EXPECT_NE(longer.error().message.find("oversized: 99 bytes, 49 expected"), std::string::npos);
}

TEST_F(RawIo, GzipTruncatedOversizedAndCorrupt) {
  auto vol = random_volume<std::uint8_t>({16, 16, 16}, 3);
  RawFormat f;
  f.compression = Compression::Gzip;
  ASSERT_TRUE(save_raw(dir / "v.raw.gz", ScalarVolume(vol), f, false));
  f.dims = {16, 16, 17};
  auto more = load_raw(dir / "v.raw.gz", f);
  ASSERT_FALSE(more);
  EXPECT_NE(more.error().message.find("truncated"), std::string::npos) << more.error().message;
  f.dims = {16, 16, 15};
  auto fewer = load_raw(dir / "v.raw.gz", f);
  ASSERT_FALSE(fewer);
  EXPECT_NE(fewer.error().message.find("oversized"), std::string::npos) << fewer.error().message;
  // Cut the compressed stream in half: an error, never a crash.
  auto bytes = read_file_bytes(dir / "v.raw.gz", 1 << 20).value();
  bytes.resize(bytes.size() / 2);
  ASSERT_TRUE(write_file_bytes(dir / "cut.raw.gz", bytes));
  f.dims = {16, 16, 16};
  auto cut = load_raw(dir / "cut.raw.gz", f);
  ASSERT_FALSE(cut);
  EXPECT_NE(cut.error().message.find("cut.raw.gz"), std::string::npos);
}

TEST_F(RawIo, HugeDimensionsAreRefusedBeforeReading) {
  ASSERT_TRUE(write_file_bytes(dir / "tiny.raw", std::vector<std::uint8_t>(8, 1)));
  RawFormat f;
  f.dims = {4096, 4096, 4096};
  auto r = load_raw(dir / "tiny.raw", f);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("memory limit"), std::string::npos);
  f.dims = {100000, 1, 1};
  EXPECT_FALSE(load_raw(dir / "tiny.raw", f));
  f.dims = {2, 2, 2};
  f.bits = 12;
  auto bits = load_raw(dir / "tiny.raw", f);
  ASSERT_FALSE(bits);
  EXPECT_NE(bits.error().message.find("bit depth 12"), std::string::npos);
  f.bits = 8;
  auto missing = load_raw(dir / "missing.raw", f);
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.error().message.find("no such file"), std::string::npos);
}

TEST(RawSidecar, ParsesAndRejectsWithReasons) {
  auto ok = parse_raw_sidecar(R"({"dims":[3,4,5],"spacing":[1,2,3],"bits":16,"endian":"big","compression":"gzip"})", "a.json");
  ASSERT_TRUE(ok) << ok.error().message;
  EXPECT_EQ(ok->dims, glm::ivec3(3, 4, 5));
  EXPECT_EQ(ok->spacing, glm::vec3(1, 2, 3));
  EXPECT_EQ(ok->bits, 16);
  EXPECT_EQ(ok->endian, Endian::Big);
  EXPECT_EQ(ok->compression, Compression::Gzip);
  auto round = parse_raw_sidecar(raw_sidecar_json(ok.value()), "b.json");
  ASSERT_TRUE(round);
  EXPECT_EQ(round->dims, ok->dims);

  const std::pair<const char*, const char*> bad[] = {
      {"{", "not valid JSON"},
      {"[1,2]", "expected a JSON object"},
      {R"({"spacing":[1,1,1]})", "\"dims\" is missing"},
      {R"({"dims":[3,4]})", "three integers"},
      {R"({"dims":[3,4,0]})", "out of range"},
      {R"({"dims":[3,4,5.5]})", "integers"},
      {R"({"dims":[3,4,5],"bits":12})", "8 or 16"},
      {R"({"dims":[3,4,5],"spacing":[1,-1,1]})", "positive"},
      {R"({"dims":[3,4,5],"spacing":[1,1e-50,1]})", "is 0 in single precision"},
      {R"({"dims":[3,4,5],"endian":"middle"})", "little"},
      {R"({"dims":[3,4,5],"dim":1})", "unknown key \"dim\""},
      {R"({"dims":[3,4,5],"dims":[9,9,9]})", "key \"dims\" appears twice"},  // issue 14: not the last silently
      {R"({"dims":[3,4,5],"spacing":[1e99999,1,1]})", "not valid JSON"},  // found by fuzz_raw_sidecar
  };
  for (const auto& [text, expected] : bad) {
    auto r = parse_raw_sidecar(text, "side.json");
    ASSERT_FALSE(r) << text;
    EXPECT_NE(r.error().message.find("side.json"), std::string::npos);
    EXPECT_NE(r.error().message.find(expected), std::string::npos) << r.error().message;
  }
}

TEST(RawSidecar, FormatFromFileName) {
  auto f = raw_format_from_name("mni152_gm_197x233x189_u8.raw.gz");
  ASSERT_TRUE(f);
  EXPECT_EQ(f->dims, glm::ivec3(197, 233, 189));
  EXPECT_EQ(f->bits, 8);
  EXPECT_EQ(raw_format_from_name("head_256x256x113_u16.raw")->bits, 16);
  EXPECT_EQ(raw_format_from_name("ct-512x512x90-16bit.raw")->bits, 16);
  EXPECT_FALSE(raw_format_from_name("volume.raw"));
  auto none = resolve_raw_format("/tmp/volume-without-dims.raw");
  ASSERT_FALSE(none);
  EXPECT_NE(none.error().message.find("--dims"), std::string::npos);
}

TEST(RawTestData, TheRealBrainVolumeLoads) {
  const auto path = test::testdata_dir() / "raw" / "mni152_gm_197x233x189_u8.raw.gz";
  ASSERT_TRUE(std::filesystem::exists(path)) << "missing shared test data: " << path;
  auto format = resolve_raw_format(path);
  ASSERT_TRUE(format) << format.error().message;
  auto v = load_raw(path, format.value());
  ASSERT_TRUE(v) << v.error().message;
  const VolumeStats s = compute_stats(v.value());
  EXPECT_EQ(dims_of(v.value()), glm::ivec3(197, 233, 189));
  EXPECT_EQ(s.voxels, 197u * 233 * 189);
  EXPECT_EQ(s.min, 0u);
  EXPECT_EQ(s.max, 255u);
  // The data's README: about 22.6 % of the voxels are non-zero.
  EXPECT_NEAR(static_cast<double>(s.nonzero) / static_cast<double>(s.voxels), 0.226, 0.005);
}

}  // namespace
}  // namespace rubble::voxel
