#pragma once
// JsonReader: reads the values of one JSON document (a scene, a replay line, an experiment),
// every value checked where it is read, so that each error names the file and the JSON path.
// The one way the program reads the JSON files users write.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

#include "rubble/core/result.hpp"
#include "rubble/voxel/json_parse.hpp"
#include "scenes/scene_file.hpp"

namespace rubble::scenes::json_read {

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

  // A file named by the scene: absolute, else next to the scene file, else in the data dir.
  Result<std::filesystem::path> file(const json& obj, const std::string& path, std::string_view key,
                                     const ScenePaths& paths) const {
    RUBBLE_TRY(const std::string name, string(obj, path, key));
    if (name.empty()) return fail(child(path, key), "expected a file name, got an empty string");
    const std::filesystem::path f(name);
    if (f.is_absolute()) {
      if (!std::filesystem::is_regular_file(f)) return fail(child(path, key), "'", name, "' not found");
      return f;
    }
    for (const std::filesystem::path& dir : {paths.scene_dir, paths.data_dir})
      if (!dir.empty() && std::filesystem::is_regular_file(dir / f)) return dir / f;
    // The one error where the test data's folder matters, so the hint to move it is here.
    const bool no_data = !paths.data_dir.empty() && !std::filesystem::is_directory(paths.data_dir);
    return fail(child(path, key), "'", name, "' not found (looked in ", paths.scene_dir.string(), " and ",
                paths.data_dir.string(), no_data ? ", which does not exist" : "",
                "; the test data's folder is set with --data or $RUBBLE_DATA)");
  }

 private:
  std::string source_;
};

inline Result<json> parse_json(std::string_view text, std::string_view source) {
  return voxel::parse_json_text(text, source);  // the one JSON reader: errors, never throws; no duplicate keys
}

}  // namespace rubble::scenes::json_read

namespace rubble::scenes {
using json_read::JsonReader;
}  // namespace rubble::scenes
