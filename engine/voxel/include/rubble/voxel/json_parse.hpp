#pragma once
// The one way the program reads JSON (sidecars, transfer functions, scene files, replay lines,
// experiments, sessions): parse_json_text turns text into a document, JsonReader reads its
// values, each checked where it is read, so that every error names the file and the JSON path.
//
// parse_json_text: any nlohmann exception (syntax, number overflow such as 1e999, ...)
// becomes an Error naming the source, never a crash; a key given twice in one object is an
// error too (the docs call unknown keys errors; a duplicate would silently take the last
// value); and nesting deeper than kMaxJsonDepth is refused at the bracket that goes too deep,
// before anything deeper is built (dump(), copies and error messages recurse: 10^5 nested
// brackets would overflow the stack).
//
// Parsed by SAX into nlohmann's own DOM builder: the callback parser nlohmann offers rescans
// the parent container at every object's end, which made a scene of 10^6 objects quadratic.
// Header-only: its users link nlohmann_json themselves.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_set>
#include <vector>

#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

#include "rubble/core/result.hpp"

namespace rubble::voxel {

// Arrays and objects inside one another, at most (serde_json's default; no file of ours
// comes near: a scene nests 5 deep).
inline constexpr int kMaxJsonDepth = 128;

namespace json_detail {

// nlohmann's DOM builder plus the checks: depth and keys given twice.
class CheckedDomBuilder {
 public:
  using json = nlohmann::json;
  explicit CheckedDomBuilder(json& root) : dom_(root, true) {}

  bool null() { return dom_.null(); }
  bool boolean(bool v) { return dom_.boolean(v); }
  bool number_integer(json::number_integer_t v) { return dom_.number_integer(v); }
  bool number_unsigned(json::number_unsigned_t v) { return dom_.number_unsigned(v); }
  bool number_float(json::number_float_t v, const json::string_t& s) { return dom_.number_float(v, s); }
  bool string(json::string_t& v) { return dom_.string(v); }
  bool binary(json::binary_t& v) { return dom_.binary(v); }
  bool start_object(std::size_t n) {
    if (!deeper()) return false;
    keys_.emplace_back();
    return dom_.start_object(n);
  }
  bool key(json::string_t& k) {
    if (!keys_.back().insert(k).second) {
      duplicate_ = k;
      has_duplicate_ = true;
      return false;
    }
    return dom_.key(k);
  }
  bool end_object() {
    keys_.pop_back();
    --depth_;
    return dom_.end_object();
  }
  bool start_array(std::size_t n) { return deeper() && dom_.start_array(n); }
  bool end_array() {
    --depth_;
    return dom_.end_array();
  }
  template <class Exception>
  bool parse_error(std::size_t at, const std::string& token, const Exception& e) {
    return dom_.parse_error(at, token, e);  // throws e
  }

  bool too_deep() const { return too_deep_; }
  bool has_duplicate() const { return has_duplicate_; }
  const std::string& duplicate() const { return duplicate_; }

 private:
  bool deeper() {
    if (++depth_ <= kMaxJsonDepth) return true;
    too_deep_ = true;
    return false;
  }
  nlohmann::detail::json_sax_dom_parser<json> dom_;
  std::vector<std::unordered_set<std::string>> keys_;  // the keys of each object being read
  int depth_ = 0;
  bool too_deep_ = false, has_duplicate_ = false;
  std::string duplicate_;
};

}  // namespace json_detail

inline Result<nlohmann::json> parse_json_text(std::string_view text, std::string_view source) {
  nlohmann::json root;
  json_detail::CheckedDomBuilder builder(root);
  try {
    if (nlohmann::json::sax_parse(text.begin(), text.end(), &builder)) return root;
  } catch (const nlohmann::json::exception& e) {
    return make_error(source, ": not valid JSON (", e.what(), ")");
  }
  if (builder.too_deep())
    return make_error(source, ": arrays and objects nested more than ", kMaxJsonDepth,
                      " deep (the limit for every JSON file)");
  if (builder.has_duplicate())
    return make_error(source, ": key \"", builder.duplicate(), "\" appears twice in one object (each key once)");
  return make_error(source, ": not valid JSON");
}

//-----------------------------------------------------------------------------
// Reading the values of a parsed document
//-----------------------------------------------------------------------------

namespace json_read {

using nlohmann::json;

// The value as the file wrote it, short enough for a message (never throws on bad UTF-8).
inline std::string shown(const json& j) {
  std::string s = j.dump(-1, ' ', false, json::error_handler_t::replace);
  if (s.size() > 60) s = s.substr(0, 57) + "...";
  return s;
}

inline std::string join(const std::vector<std::string_view>& names) {
  std::string out;
  for (std::string_view n : names) out += std::string(out.empty() ? "" : ", ") + std::string(n);
  return out;
}

// Reads the values of one JSON document, naming the file and the JSON path in every error.
class JsonReader {
 public:
  explicit JsonReader(std::string_view source) : source_(source) {}

  template <class... Parts>
  Error fail(const std::string& path, const Parts&... parts) const {
    return make_error(source_, ": ", path, ": ", parts...);
  }

  // The object at `path` must hold only these keys.
  Result<void> only_keys(const json& obj, const std::string& path, const std::vector<std::string_view>& known) const {
    if (!obj.is_object()) return fail(path.empty() ? "(top level)" : path, "expected an object, got ", shown(obj));
    for (const auto& [key, value] : obj.items())
      if (std::find(known.begin(), known.end(), key) == known.end())
        return fail(child(path, key), "unknown key (known: ", join(known), ")");
    return success();
  }

  static std::string child(const std::string& path, std::string_view key) {
    return path.empty() ? std::string(key) : path + "." + std::string(key);
  }

  const json* find(const json& obj, std::string_view key) const {
    const auto it = obj.find(key);
    return it == obj.end() ? nullptr : &*it;
  }

  Result<const json*> required(const json& obj, const std::string& path, std::string_view key) const {
    const json* v = find(obj, key);
    if (!v) return fail(child(path, key), "missing (required)");
    return v;
  }

  Result<double> number(const json& v, const std::string& path, double lo, double hi) const {
    if (!v.is_number()) return fail(path, "expected a number in [", lo, ", ", hi, "], got ", shown(v));
    const double x = v.get<double>();
    if (!std::isfinite(x) || x < lo || x > hi) return fail(path, "expected a number in [", lo, ", ", hi, "], got ", shown(v));
    return x;
  }
  Result<double> number(const json& obj, const std::string& path, std::string_view key, double lo, double hi,
                        std::optional<double> fallback = std::nullopt) const {
    const json* v = find(obj, key);
    if (!v) {
      if (fallback) return *fallback;
      return fail(child(path, key), "missing (required): a number in [", lo, ", ", hi, "]");
    }
    return number(*v, child(path, key), lo, hi);
  }

  // A whole number in [lo, hi]: 1.7, 1.0 and 1e3 are not integers, and a number past the
  // 64-bit range (2^64-1 read as unsigned) is out of range, never wrapped.
  Result<std::int64_t> integer64(const json& obj, const std::string& path, std::string_view key, std::int64_t lo,
                                 std::int64_t hi, std::optional<std::int64_t> fallback = std::nullopt) const {
    const json* v = find(obj, key);
    const std::string p = child(path, key);
    if (!v) {
      if (fallback) return *fallback;
      return fail(p, "missing (required): an integer in [", lo, ", ", hi, "]");
    }
    const bool fits = v->is_number_integer() &&
                      (!v->is_number_unsigned() || (hi >= 0 && v->get<std::uint64_t>() <= static_cast<std::uint64_t>(hi)));
    if (!fits || v->get<std::int64_t>() < lo || v->get<std::int64_t>() > hi)
      return fail(p, "expected an integer in [", lo, ", ", hi, "], got ", shown(*v));
    return v->get<std::int64_t>();
  }
  Result<int> integer(const json& obj, const std::string& path, std::string_view key, int lo, int hi,
                      std::optional<int> fallback = std::nullopt) const {
    RUBBLE_TRY(const std::int64_t v, integer64(obj, path, key, lo, hi, fallback));
    return static_cast<int>(v);
  }
  // A whole number in [0, 2^64-1] (a seed).
  Result<std::uint64_t> unsigned64(const json& obj, const std::string& path, std::string_view key,
                                   std::uint64_t fallback) const {
    const json* v = find(obj, key);
    if (!v) return fallback;
    if (!v->is_number_integer() || (!v->is_number_unsigned() && v->get<std::int64_t>() < 0))
      return fail(child(path, key), "expected an integer in [0, 18446744073709551615], got ", shown(*v));
    return v->get<std::uint64_t>();
  }

  Result<std::string> string(const json& obj, const std::string& path, std::string_view key,
                             std::optional<std::string> fallback = std::nullopt) const {
    const json* v = find(obj, key);
    const std::string p = child(path, key);
    if (!v) {
      if (fallback) return *fallback;
      return fail(p, "missing (required): a string");
    }
    if (!v->is_string()) return fail(p, "expected a string, got ", shown(*v));
    return v->get<std::string>();
  }

  Result<bool> boolean(const json& obj, const std::string& path, std::string_view key, bool fallback) const {
    const json* v = find(obj, key);
    if (!v) return fallback;
    if (!v->is_boolean()) return fail(child(path, key), "expected true or false, got ", shown(*v));
    return v->get<bool>();
  }

  // [x, y, z] of finite numbers within +-limit.
  Result<glm::dvec3> vec3(const json& obj, const std::string& path, std::string_view key, double limit,
                          std::optional<glm::dvec3> fallback = std::nullopt) const {
    const json* v = find(obj, key);
    const std::string p = child(path, key);
    if (!v) {
      if (fallback) return *fallback;
      return fail(p, "missing (required): [x, y, z] in metres");
    }
    if (!v->is_array() || v->size() != 3) return fail(p, "expected [x, y, z], got ", shown(*v));
    glm::dvec3 out;
    for (int i = 0; i < 3; ++i) {
      const json& c = (*v)[static_cast<std::size_t>(i)];
      if (!c.is_number() || !std::isfinite(c.get<double>()) || std::abs(c.get<double>()) > limit)
        return fail(p, "expected [x, y, z] of finite numbers within +-", limit, ", got ", shown(*v));
      out[i] = c.get<double>();
    }
    return out;
  }

  // [x, y, z] of integers in 1..hi.
  Result<glm::ivec3> dims(const json& obj, const std::string& path, std::string_view key, int hi) const {
    RUBBLE_TRY(const json* v, required(obj, path, key));
    const std::string p = child(path, key);
    const auto bad = [&] { return fail(p, "expected [x, y, z] of integers in 1..", hi, ", got ", shown(*v)); };
    if (!v->is_array() || v->size() != 3) return bad();
    glm::ivec3 out;
    for (int i = 0; i < 3; ++i) {
      const json& c = (*v)[static_cast<std::size_t>(i)];
      if (!c.is_number_integer() || c.get<std::int64_t>() < 1 || c.get<std::int64_t>() > hi) return bad();
      out[i] = static_cast<int>(c.get<std::int64_t>());
    }
    return out;
  }

 private:
  std::string source_;
};

}  // namespace json_read

using json_read::JsonReader;

}  // namespace rubble::voxel
