// Fuzzes the one JSON writer's text (game/runtime/json_dump.hpp) with hostile strings: the
// input split into keys and values (bytes that are not UTF-8, NULs, control characters,
// overlong and surrogate encodings), as file names and scene names reach the reports. The text
// must never throw and must always parse back as JSON. Parsed back with nlohmann's own parser,
// not the program's reader (rubble/voxel/json_parse.hpp): two keys that differ only in bytes
// that are not UTF-8 both become U+FFFD, which is valid JSON but a key the reader refuses twice.
#include <cstdint>
#include <string>

#include "runtime/json_dump.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  nlohmann::json j;
  j["file"] = input;
  nlohmann::json list = nlohmann::json::array();
  std::size_t start = 0;
  for (std::size_t i = 0; i <= input.size() && list.size() < 64; ++i) {
    if (i == input.size() || input[i] == '\n') {
      const std::string piece = input.substr(start, i - start);
      list.push_back(piece);
      j["keys"][piece] = static_cast<std::uint64_t>(i);
      start = i + 1;
    }
  }
  j["pieces"] = list;
  const std::string text = rubble::runtime::json_text(j);
  const auto back = nlohmann::json::parse(text, nullptr, false);
  if (back.is_discarded()) __builtin_trap();
  return 0;
}
