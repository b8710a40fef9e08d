#include <gtest/gtest.h>

#include <cmath>

#include "rubble/voxel/transfer_function.hpp"
#include "test_support.hpp"

namespace rubble::voxel {
namespace {

TEST(TransferFunction, PassesThroughItsControlPointsAndStaysInRange) {
  auto tf = TransferFunction::from_points({{0, {0, 0, 0, 0}},
                                           {60, {1, 0, 0, 0.9f}},
                                           {61, {0, 1, 0, 0.0f}},
                                           {200, {0, 0, 1, 1.0f}},
                                           {255, {1, 1, 1, 0.2f}}});
  ASSERT_TRUE(tf) << tf.error().message;
  EXPECT_FLOAT_EQ(tf->table()[60].a, 0.9f);
  EXPECT_FLOAT_EQ(tf->table()[61].a, 0.0f);
  EXPECT_FLOAT_EQ(tf->table()[200].b, 1.0f);
  for (const glm::vec4& c : tf->table())
    for (int k = 0; k < 4; ++k) {
      ASSERT_TRUE(std::isfinite(c[k]));
      ASSERT_GE(c[k], 0.0f);
      ASSERT_LE(c[k], 1.0f);
    }
}

TEST(TransferFunction, MonotoneBetweenMonotonePointsAndFlatWhereFlat) {
  auto tf = TransferFunction::from_points({{0, {0, 0, 0, 0}}, {50, {0, 0, 0, 0}},
                                           {100, {1, 1, 1, 0.5f}}, {255, {1, 1, 1, 1}}});
  ASSERT_TRUE(tf);
  for (int i = 0; i <= 50; ++i) EXPECT_EQ(tf->alpha(static_cast<std::uint8_t>(i)), 0.0f) << i;
  for (int i = 51; i < 256; ++i) EXPECT_GE(tf->table()[i].a, tf->table()[i - 1].a) << i;
  // Before the first point and after the last, the end values hold.
  auto mid = TransferFunction::from_points({{100, {0, 0, 0, 0.25f}}, {150, {0, 0, 0, 0.75f}}});
  ASSERT_TRUE(mid);
  EXPECT_FLOAT_EQ(mid->alpha(0), 0.25f);
  EXPECT_FLOAT_EQ(mid->alpha(255), 0.75f);
}

TEST(TransferFunction, ConstantZeroAndOneEverywhere) {
  auto zero = TransferFunction::from_points({{0, {0, 0, 0, 0}}});
  auto one = TransferFunction::from_points({{128, {1, 1, 1, 1}}});
  ASSERT_TRUE(zero && one);
  for (int i = 0; i < 256; ++i) {
    EXPECT_EQ(zero->alpha(static_cast<std::uint8_t>(i)), 0.0f);
    EXPECT_EQ(one->alpha(static_cast<std::uint8_t>(i)), 1.0f);
  }
}

TEST(TransferFunction, SixteenBitDataMapsThroughTheWindow) {
  auto tf = TransferFunction::from_points({{0, {0, 0, 0, 0}}, {255, {1, 1, 1, 1}}}, {1000, 2000});
  ASSERT_TRUE(tf);
  EXPECT_EQ(tf->index_of(0), 0);
  EXPECT_EQ(tf->index_of(1000), 0);
  EXPECT_EQ(tf->index_of(1500), 128);
  EXPECT_EQ(tf->index_of(2000), 255);
  EXPECT_EQ(tf->index_of(65535), 255);
  EXPECT_FLOAT_EQ(tf->alpha16(65535), 1.0f);
}

TEST(TransferFunction, BadControlPointsAreRefusedWithReasons) {
  auto unsorted = TransferFunction::from_points({{10, {0, 0, 0, 0}}, {5, {0, 0, 0, 1}}});
  ASSERT_FALSE(unsorted);
  EXPECT_NE(unsorted.error().message.find("sorted"), std::string::npos);
  auto repeated = TransferFunction::from_points({{10, {0, 0, 0, 0}}, {10, {0, 0, 0, 1}}});
  EXPECT_FALSE(repeated);
  auto nan_x = TransferFunction::from_points({{NAN, {0, 0, 0, 0}}});
  ASSERT_FALSE(nan_x);
  EXPECT_NE(nan_x.error().message.find("x must be a number"), std::string::npos);
  auto nan_a = TransferFunction::from_points({{0, {0, 0, 0, NAN}}});
  ASSERT_FALSE(nan_a);
  EXPECT_NE(nan_a.error().message.find("channel a"), std::string::npos);
  EXPECT_FALSE(TransferFunction::from_points({{300, {0, 0, 0, 0}}}));
  EXPECT_FALSE(TransferFunction::from_points({{0, {0, 0, 0, 1.5f}}}));
  EXPECT_FALSE(TransferFunction::from_points({}));
  EXPECT_FALSE(TransferFunction::from_points({{0, {0, 0, 0, 0}}}, {5, 5}));
}

TEST(TransferFunction, JsonRoundTripAndParseErrors) {
  auto tf = TransferFunction::from_points({{0, {0, 0, 0, 0}}, {90, {0.2f, 0.4f, 0.6f, 0.3f}},
                                           {255, {1, 1, 1, 1}}}, {0, 4095});
  ASSERT_TRUE(tf);
  const auto dir = test::scratch_dir("tf");
  ASSERT_TRUE(save_transfer_function(dir / "tf.json", tf.value()));
  auto back = load_transfer_function(dir / "tf.json");
  ASSERT_TRUE(back) << back.error().message;
  for (std::size_t i = 0; i < 256; ++i)
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(back->table()[i][k], tf->table()[i][k], 1e-6f);
  EXPECT_EQ(back->window().hi, 4095.0f);
  std::filesystem::remove_all(dir);

  const std::pair<const char*, const char*> bad[] = {
      {"nope", "not valid JSON"},
      {"2e1111111111111111111111111111", "not valid JSON"},  // found by fuzz_transfer_function
      {R"({"pts": []})", "\"points\""},
      {R"({"points": []})", "non-empty"},
      {R"({"points": [{"x": 0}]})", "point 0 must be"},
      {R"({"points": [{"x": 0, "rgba": [0,0,0,"a"]}]})", "non-numeric"},
      {R"({"points": [{"x": 9, "rgba": [0,0,0,0]}, {"x": 3, "rgba": [0,0,0,0]}]})", "sorted"},
      {R"({"points": [{"x": 0, "rgba": [0,0,0,0]}], "window": [3]})", "[lo, hi]"},
      {R"({"points": [{"x": 0, "rgba": [0,0,0,0]}], "colour": 1})", "unknown key"},
      // Issue 14: keys inside a point are checked too, and a key given twice is an error.
      {R"({"points": [{"x": 0, "rgba": [0,0,0,0], "alpha": 1}]})", "point 0: unknown key \"alpha\" (known: x, rgba)"},
      {R"({"points": [{"x": 0, "x": 9, "rgba": [0,0,0,0]}]})", "key \"x\" appears twice"},
  };
  for (const auto& [text, expected] : bad) {
    auto r = parse_transfer_function(text, "tf.json");
    ASSERT_FALSE(r) << text;
    EXPECT_NE(r.error().message.find("tf.json"), std::string::npos);
    EXPECT_NE(r.error().message.find(expected), std::string::npos) << r.error().message;
  }
}

}  // namespace
}  // namespace rubble::voxel
