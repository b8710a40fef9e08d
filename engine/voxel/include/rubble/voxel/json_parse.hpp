#pragma once
// The one way the program reads JSON text (sidecars, transfer functions, scene files, replay
// lines, experiments): any nlohmann exception (syntax, number overflow such as 1e999, ...)
// becomes an Error naming the source, never a crash; a key given twice in one object is an
// error too (the docs call unknown keys errors; a duplicate would silently take the last
// value); and nesting deeper than kMaxJsonDepth is refused at the bracket that goes too deep,
// before anything deeper is built (dump(), copies and error messages recurse: 10^5 nested
// brackets would overflow the stack).
//
// Parsed by SAX into nlohmann's own DOM builder: the callback parser nlohmann offers rescans
// the parent container at every object's end, which made a scene of 10^6 objects quadratic.
// Header-only: its users link nlohmann_json themselves.

#include <cstddef>
#include <string>
#include <string_view>
#include <unordered_set>
#include <vector>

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

}  // namespace rubble::voxel
