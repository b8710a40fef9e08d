// Fuzzes the .raw sidecar parser and, for sidecars that parse, the size checks load_raw makes
// before it allocates.
#include <cmath>
#include <cstdint>
#include <string_view>

#include "rubble/voxel/raw_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  auto format = rubble::voxel::parse_raw_sidecar(text, "fuzz.raw.json");
  if (format) {
    // A sidecar that parses has a spacing that is positive and finite as stored.
    const glm::vec3 s = format.value().spacing;
    for (int i = 0; i < 3; ++i)
      if (!(s[i] > 0.0f) || !std::isfinite(s[i])) __builtin_trap();
    (void)rubble::voxel::check_volume_dims(format.value().dims, format.value().bits / 8, {}, "fuzz");
    (void)rubble::voxel::parse_raw_sidecar(rubble::voxel::raw_sidecar_json(format.value()), "again");
  }
  (void)rubble::voxel::raw_format_from_name(text.substr(0, 256));
  return 0;
}
