#pragma once
// The one way the program reads JSON text (sidecars, transfer functions, scene files, replay
// lines): any nlohmann exception (syntax, number overflow such as 1e999, ...) becomes an Error
// naming the source, never a crash, and a key given twice in one object is an error too (the
// docs call unknown keys errors; a duplicate would silently take the last value).
// Header-only: its users link nlohmann_json themselves.

#include <set>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "rubble/core/result.hpp"

namespace rubble::voxel {

inline Result<nlohmann::json> parse_json_text(std::string_view text, std::string_view source) {
  using Event = nlohmann::json::parse_event_t;
  std::vector<std::set<std::string>> keys;  // the keys of each object being read
  std::string duplicate;
  auto track = [&](int, Event event, nlohmann::json& parsed) {
    if (event == Event::object_start) {
      keys.emplace_back();
    } else if (event == Event::object_end) {
      if (!keys.empty()) keys.pop_back();
    } else if (event == Event::key && !keys.empty() && duplicate.empty() && parsed.is_string()) {
      if (!keys.back().insert(parsed.get<std::string>()).second) duplicate = parsed.get<std::string>();
    }
    return true;
  };
  try {
    nlohmann::json root = nlohmann::json::parse(text.begin(), text.end(), track);
    if (!duplicate.empty())
      return make_error(source, ": key \"", duplicate, "\" appears twice in one object (each key once)");
    return root;
  } catch (const nlohmann::json::exception& e) {
    return make_error(source, ": not valid JSON (", e.what(), ")");
  }
}

}  // namespace rubble::voxel
