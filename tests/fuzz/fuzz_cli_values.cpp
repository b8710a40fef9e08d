// Fuzzes the command-line value parsers every mode shares (game/cli/options.hpp): whole-text
// numbers and integers, ranges, --size, and the named lists (--camera). A value they accept
// must be what the range promises: finite, inside it; nothing may crash or throw.
#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>

#include "cli/options.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace rubble::cli;
  const std::string text(reinterpret_cast<const char*>(data), size);
  const NumberRange unit{0.0, 1.0};
  if (number_problem(text, unit).empty()) {
    const auto v = parse_number(text);
    if (!v || !std::isfinite(*v) || *v < 0.0 || *v > 1.0) __builtin_trap();
  }
  (void)parse_integer(text);
  if (const auto u = parse_unsigned(text); u && !text.empty() && text.find('-') != std::string::npos) __builtin_trap();
  if (auto s = parse_size(text); s && (s.value().x < 1 || s.value().y < 1 || s.value().x > 8192 || s.value().y > 8192))
    __builtin_trap();
  static constexpr NumberField kCamera[] = {
      {"azimuth", {-360.0, 360.0}}, {"elevation", {-90.0, 90.0}}, {"distance", {0.0, 1000.0, true}}};
  if (auto c = parse_number_list(text, "--camera", kCamera)) {
    if (c.value().size() != 3) __builtin_trap();
    for (float v : c.value())
      if (!std::isfinite(v)) __builtin_trap();
    if (c.value()[2] <= 0.0f) __builtin_trap();
  }
  // The CLI11 validators the options carry.
  std::string copy = text;
  (void)finite_in(-1.0, 1.0)(copy);
  copy = text;
  (void)integer_in(0, kMaxThreads)(copy);
  copy = text;
  (void)unsigned_in(0, 100)(copy);
  return 0;
}
