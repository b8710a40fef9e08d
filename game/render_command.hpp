#pragma once
// `rubble render FILE --mode solid|volume|iso --camera AZ,EL,DIST --out image.png`: renders one
// volume headless to a PNG, for users and for tests. Shared with `rubble bench render`: loading
// a volume file into what the renderers need.

#include <filesystem>
#include <optional>
#include <string>

#include "info_command.hpp"
#include "rubble/core/result.hpp"
#include "rubble/render/ray_caster.hpp"
#include "rubble/voxel/material_volume.hpp"
#include "rubble/voxel/transfer_function.hpp"

namespace rubble::game {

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

// "WIDTHxHEIGHT" (1..8192 each), as --size takes it.
Result<glm::ivec2> parse_size(const std::string& text);

}  // namespace rubble::game
