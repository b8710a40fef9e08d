// Fuzzes the input-script parser (game/cli/input_script.hpp): any bytes give a script or an
// Error naming a line, never a crash; a script that parses keeps its promises (frame order,
// frames and coordinates inside their bounds, screenshot names without a folder).
#include <cstdint>
#include <string>

#include "cli/input_script.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace rubble::cli;
  const std::string text(reinterpret_cast<const char*>(data), size);
  auto s = parse_input_script(text, "fuzz.txt");
  if (!s) {
    if (s.error().message.rfind("fuzz.txt", 0) != 0) __builtin_trap();
    return 0;
  }
  const auto& e = s.value().events;
  for (std::size_t i = 0; i < e.size(); ++i) {
    if (i > 0 && e[i - 1].frame > e[i].frame) __builtin_trap();
    if (e[i].frame > 10'000'010u) __builtin_trap();  // the last frame plus a drag's few
    if (e[i].x < -16384 || e[i].x > 16384 || e[i].y < -16384 || e[i].y > 16384) __builtin_trap();
    if (e[i].kind == ScriptedInput::Kind::Screenshot && e[i].name.find('/') != std::string::npos) __builtin_trap();
  }
  return 0;
}
