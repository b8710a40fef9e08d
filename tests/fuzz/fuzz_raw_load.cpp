// Fuzzes .raw loading as the program does it: the input's first 8 bytes pick a format (dims
// 1..16 each, 8 or 16 bits, endianness, auto/none/gzip), the rest is the file, written to a
// temporary and loaded with load_raw: plain and gzip data (truncated, oversized, corrupt
// streams, bombs against the expected size) must give a Result, never a crash or a read past
// the buffer.
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "rubble/voxel/raw_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 8) return 0;
  using namespace rubble::voxel;
  RawFormat f;
  f.dims = glm::ivec3(1 + data[0] % 16, 1 + data[1] % 16, 1 + data[2] % 16);
  f.bits = (data[3] & 1) ? 16 : 8;
  f.endian = (data[3] & 2) ? Endian::Big : Endian::Little;
  f.compression = data[4] % 3 == 0 ? Compression::Auto : data[4] % 3 == 1 ? Compression::None : Compression::Gzip;
  static const std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("rubble-fuzz-raw-" + std::to_string(::getpid()) + ".raw");
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data + 8), static_cast<std::streamsize>(size - 8));
  }
  auto loaded = load_raw(path, f);
  if (loaded) {
    // What loaded has exactly the dims asked for.
    if (dims_of(loaded.value()) != f.dims) __builtin_trap();
  }
  return 0;
}
