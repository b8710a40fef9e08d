#pragma once
// Volume files as the modes, the benchmarks and scene files load them: a MagicaVoxel .vox
// (palette-indexed) or a headerless .raw whose format comes from command-line overrides, a
// sidecar FILE.json or the file name, in that order.

#include <filesystem>
#include <optional>

#include <glm/vec3.hpp>

#include "rubble/core/result.hpp"
#include "rubble/voxel/dense_volume.hpp"
#include "rubble/voxel/material_volume.hpp"
#include "rubble/voxel/raw_io.hpp"
#include "rubble/voxel/transfer_function.hpp"

namespace rubble::scenes {

// The one test of a file's type, for every mode (info, render, bench octree, scenes): a name
// ending in .vox, in any case (X.VOX too), is MagicaVoxel; anything else is read as a .raw.
bool is_vox_path(const std::filesystem::path& path);

// .raw options given on the command line; each overrides the sidecar or the file name.
struct RawOverrides {
  std::optional<glm::ivec3> dims;
  std::optional<glm::vec3> spacing;
  std::optional<int> bits;
  std::optional<voxel::Endian> endian;
};

// The .raw format from overrides, sidecar and file name, in that order of precedence.
Result<voxel::RawFormat> raw_format_for(const std::filesystem::path& path, const RawOverrides& raw);

// A volume file as the renderers take it: a material volume (.vox) or scalar data (.raw).
struct LoadedVolume {
  std::optional<voxel::MaterialVolume> material;
  std::optional<voxel::ScalarVolume> scalar;
  glm::ivec3 dims() const;
  glm::vec3 spacing() const;
};

// .vox (model `model_index`) or .raw (format from `raw`, see raw_format_for).
Result<LoadedVolume> load_volume_file(const std::filesystem::path& path, const RawOverrides& raw, int model_index = 0);

// The transfer function used for scanned data when the user gives none: clear below a quarter of
// the range, then warm and increasingly opaque.
voxel::TransferFunction default_scan_transfer_function(int bits);

// The defaults a scan is shown with when the user gives no --tf or --iso, taken from the values
// the data actually holds (a 16-bit scan spanning 0..4000 would be black with a 0..65535 window
// and an iso at 32767): the transfer function's window (16-bit) or its control points (8-bit)
// cover [min, max], and the iso value is their midpoint, in the data's units.
struct ScanDefaults {
  voxel::TransferFunction tf;
  double iso = 0.0;
  std::uint32_t min = 0, max = 0;
};
ScanDefaults scan_defaults(const voxel::ScalarVolume& volume);

}  // namespace rubble::scenes
