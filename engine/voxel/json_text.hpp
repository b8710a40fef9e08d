#pragma once
// Private: parses JSON text into nlohmann::json with a user-facing error. Any nlohmann
// exception (syntax, number overflow such as 1e999, ...) becomes an Error, never a crash.

#include <nlohmann/json.hpp>
#include <string_view>

#include "rubble/core/result.hpp"

namespace rubble::voxel {

inline Result<nlohmann::json> parse_json_text(std::string_view text, std::string_view source) {
  try {
    return nlohmann::json::parse(text.begin(), text.end());
  } catch (const nlohmann::json::exception& e) {
    return make_error(source, ": not valid JSON (", e.what(), ")");
  }
}

}  // namespace rubble::voxel
