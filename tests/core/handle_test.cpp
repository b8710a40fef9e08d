// Handle<Tag>: index + generation, invalid by default, one key for hash maps, and a type of its
// own per tag (a body's handle never passes for an object's id: see also runtime_test.cpp).

#include <gtest/gtest.h>

#include <limits>
#include <type_traits>
#include <unordered_set>

#include "rubble/core/handle.hpp"

namespace rubble {
namespace {

struct AppleTag {};
struct PearTag {};
using Apple = Handle<AppleTag>;
using Pear = Handle<PearTag>;

static_assert(!std::is_convertible_v<Apple, Pear> && !std::is_convertible_v<Pear, Apple>,
              "handles of two tags must not convert into each other");
static_assert(!std::is_constructible_v<Apple, Pear>, "nor be built from one another");

TEST(Handle, ADefaultHandleIsInvalidAndOneWithASlotIsValid) {
  EXPECT_FALSE(Apple{}.valid());
  EXPECT_TRUE((Apple{0, 0}.valid()));
  EXPECT_TRUE((Apple{7, 3}.valid()));
  EXPECT_FALSE((Apple{Apple::kInvalidIndex, 5}.valid()));
}

TEST(Handle, EqualOnlyWhenIndexAndGenerationAreEqual) {
  EXPECT_EQ((Apple{4, 1}), (Apple{4, 1}));
  EXPECT_NE((Apple{4, 1}), (Apple{4, 2}));  // the slot was reused: a stale handle is not the new one
  EXPECT_NE((Apple{4, 1}), (Apple{5, 1}));
  EXPECT_EQ(Apple{}, Apple{});
}

TEST(Handle, KeyHoldsBothHalvesAndComesBack) {
  const std::uint32_t max = std::numeric_limits<std::uint32_t>::max();
  for (const Apple h : {Apple{0, 0}, Apple{1, 0}, Apple{0, 1}, Apple{123, 456}, Apple{max - 1, max}, Apple{}}) {
    EXPECT_EQ(Apple::from_key(h.key()), h);
  }
  EXPECT_EQ((Apple{3, 2}.key()), (std::uint64_t{2} << 32) | 3u);  // generation high, index low
  // Two generations of one slot are two keys.
  std::unordered_set<std::uint64_t> keys;
  for (std::uint32_t g = 0; g < 4; ++g)
    for (std::uint32_t i = 0; i < 4; ++i) keys.insert(Apple{i, g}.key());
  EXPECT_EQ(keys.size(), 16u);
}

}  // namespace
}  // namespace rubble
