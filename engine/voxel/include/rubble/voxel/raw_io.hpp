#pragma once
// .raw scalar volumes: 8- or 16-bit, little or big endian, x fastest then y then z, optionally
// gzip-compressed. The file holds no header, so its format comes from the user: command-line
// options, a JSON sidecar FILE.json beside it, or a name such as "head_256x256x113_u16.raw".

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "rubble/voxel/dense_volume.hpp"

namespace rubble::voxel {

enum class Endian { Little, Big };
enum class Compression { Auto, None, Gzip };  // Auto: gzip if the file starts with 1f 8b

struct RawFormat {
  glm::ivec3 dims{0};
  glm::vec3 spacing{1.0f};
  int bits = 8;  // 8 or 16
  Endian endian = Endian::Little;
  Compression compression = Compression::Auto;
};

// The sidecar, e.g. {"dims": [197, 233, 189], "spacing": [1, 1, 1], "bits": 8,
// "endian": "little", "compression": "gzip"}. "dims" is required; the rest default as in
// RawFormat. Unknown keys are errors, so a typo is not silently ignored.
Result<RawFormat> parse_raw_sidecar(std::string_view json_text, std::string_view source);
std::string raw_sidecar_json(const RawFormat& format);
// FILE -> FILE.json
std::filesystem::path raw_sidecar_path(const std::filesystem::path& raw_path);

// Dims and bit depth from a name like "mni152_gm_197x233x189_u8.raw.gz" ("u8"/"u16" or
// "8bit"/"16bit"; 8 bits if absent), or nothing if the name holds no NxNxN.
std::optional<RawFormat> raw_format_from_name(std::string_view file_name);

// Fills what the user did not give: the sidecar if one exists, else the file name.
Result<RawFormat> resolve_raw_format(const std::filesystem::path& raw_path);

// Whether the file starts with gzip's magic bytes 1f 8b (what Compression::Auto goes by).
bool has_gzip_magic(const std::filesystem::path& path);

// Loads a .raw file; the byte count must match the format exactly (a truncated or oversized
// file is an error naming both sizes). The limits are checked before any allocation. A gzip
// stream must be whole: its 8-byte trailer present and its CRC-32 and length right. A format
// that names the compression must match the file: "gzip" for a file without the gzip magic,
// or "none" for gzip data (1f 8b and not the plain size), is refused.
Result<ScalarVolume> load_raw(const std::filesystem::path& path, const RawFormat& format,
                              const VolumeLimits& limits = {});

// Writes a .raw (gzip-compressed if format.compression == Gzip) and, if write_sidecar, its
// FILE.json. format.dims and bits are taken from the volume.
Result<void> save_raw(const std::filesystem::path& path, const ScalarVolume& volume,
                      RawFormat format, bool write_sidecar = true);

}  // namespace rubble::voxel
