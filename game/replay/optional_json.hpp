#pragma once
// A figure a benchmark measured in some cases only, as JSON: its value, or null where it was not
// measured, so every row of a results table keeps the same keys.

#include <optional>

#include <nlohmann/json.hpp>

namespace rubble::replay {

template <class T>
nlohmann::json optional_json(const std::optional<T>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

}  // namespace rubble::replay
