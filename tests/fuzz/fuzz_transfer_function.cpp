// Fuzzes the transfer-function JSON parser and the spline it builds: a parsed function must
// have a finite table in 0..1.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "rubble/voxel/transfer_function.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  auto tf = rubble::voxel::parse_transfer_function(text, "fuzz.tf.json");
  if (tf) {
    for (const auto& c : tf.value().table())
      for (int k = 0; k < 4; ++k)
        if (!std::isfinite(c[k]) || c[k] < 0.0f || c[k] > 1.0f) std::abort();
    (void)tf.value().index_of(static_cast<std::uint16_t>(size));
  }
  return 0;
}
