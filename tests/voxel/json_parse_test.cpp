// The one JSON reader (rubble/voxel/json_parse.hpp): nesting capped at kMaxJsonDepth at the
// bracket that goes too deep, keys given twice refused at any level, and a value at the limit
// still read whole.

#include <gtest/gtest.h>

#include <string>

#include "rubble/voxel/json_parse.hpp"

namespace rubble::voxel {
namespace {

std::string arrays(int n) { return std::string(static_cast<std::size_t>(n), '[') + std::string(static_cast<std::size_t>(n), ']'); }

std::string objects(int n) {
  std::string s;
  for (int i = 0; i < n; ++i) s += "{\"k\":";
  return s + "0" + std::string(static_cast<std::size_t>(n), '}');
}

TEST(JsonParse, NestingUpToTheLimitIsRead) {
  auto a = parse_json_text(arrays(kMaxJsonDepth), "a.json");
  ASSERT_TRUE(a.ok()) << a.error().message;
  auto o = parse_json_text(objects(kMaxJsonDepth), "o.json");
  ASSERT_TRUE(o.ok()) << o.error().message;
  const nlohmann::json* v = &o.value();
  for (int i = 0; i < kMaxJsonDepth; ++i) v = &(*v)["k"];
  EXPECT_EQ(*v, 0);
}

TEST(JsonParse, NestingPastTheLimitIsRefusedNamingIt) {
  for (const std::string& text : {arrays(kMaxJsonDepth + 1), objects(kMaxJsonDepth + 1), std::string(1000000, '['),
                                  "{\"a\": " + std::string(100000, '[') + std::string(100000, ']') + "}"}) {
    const auto r = parse_json_text(text, "deep.json");
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().message, "deep.json: arrays and objects nested more than 128 deep (the limit for every JSON file)");
  }
}

TEST(JsonParse, AKeyTwiceIsRefusedAtAnyLevelButNotAcrossObjects) {
  for (const char* text : {R"({"a": 1, "a": 2})", R"({"x": [{"b": 1}, {"b": 2, "c": {"": 1, "": 2}}]})",
                           R"([{"k": {"k": 1}, "k": 2}])"}) {
    SCOPED_TRACE(text);
    const auto r = parse_json_text(text, "t.json");
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("appears twice in one object"), std::string::npos) << r.error().message;
  }
  // The same key in siblings and in parent and child is fine.
  const auto ok = parse_json_text(R"([{"k": {"k": 1}}, {"k": 2}])", "t.json");
  ASSERT_TRUE(ok.ok()) << ok.error().message;
  EXPECT_EQ(ok.value()[0]["k"]["k"], 1);
  EXPECT_EQ(ok.value()[1]["k"], 2);
}

TEST(JsonParse, SyntaxErrorsAndOverflowAreErrors) {
  for (const char* text : {"", "{", "[1,]", "1e999", "{\"a\": 1} x", "\"\xff\""}) {
    SCOPED_TRACE(text);
    const auto r = parse_json_text(text, "t.json");
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("t.json: not valid JSON"), std::string::npos) << r.error().message;
  }
}

TEST(JsonParse, AMillionObjectsInOneArrayAreRead) {
  std::string text = "[";
  for (int i = 0; i < 1000000; ++i) text += i == 0 ? "{\"a\":1}" : ",{\"a\":1}";
  text += "]";
  const auto r = parse_json_text(text, "many.json");
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r.value().size(), 1000000u);
}

}  // namespace
}  // namespace rubble::voxel
