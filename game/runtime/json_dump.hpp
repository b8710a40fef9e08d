#pragma once
// JSON as the program prints and writes it: indented by 2, invalid UTF-8 (a file name that is
// not UTF-8, say) replaced by U+FFFD instead of nlohmann's type_error 316, which aborted runs.
// Header-only so the fuzzer (tests/fuzz/fuzz_json_text.cpp) tests this very function.

#include <string>

#include <nlohmann/json.hpp>

namespace rubble::runtime {

inline std::string json_text(const nlohmann::json& value) {
  return value.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

}  // namespace rubble::runtime
