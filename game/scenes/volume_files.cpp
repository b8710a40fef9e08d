#include "scenes/volume_files.hpp"

#include <cctype>

#include "rubble/voxel/volume_stats.hpp"
#include "rubble/voxel/vox_io.hpp"

namespace rubble::scenes {

bool is_vox_path(const std::filesystem::path& path) {
  const std::string name = path.filename().string();
  if (name.size() <= 4) return false;
  std::string ext = name.substr(name.size() - 4);
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".vox";
}

Result<voxel::RawFormat> raw_format_for(const std::filesystem::path& path, const RawOverrides& raw) {
  voxel::RawFormat format;
  if (!raw.dims) {
    RUBBLE_TRY(format, voxel::resolve_raw_format(path));
  } else if (auto found = voxel::resolve_raw_format(path)) {
    format = found.value();  // keep what the sidecar says about the rest
  }
  if (raw.dims) format.dims = *raw.dims;
  if (raw.spacing) format.spacing = *raw.spacing;
  if (raw.bits) format.bits = *raw.bits;
  if (raw.endian) format.endian = *raw.endian;
  return format;
}

glm::ivec3 LoadedVolume::dims() const {
  return material ? material->indices.dims() : voxel::dims_of(*scalar);
}

glm::vec3 LoadedVolume::spacing() const {
  if (material) return material->indices.spacing();
  return std::visit([](const auto& v) { return v.spacing(); }, *scalar);
}

Result<LoadedVolume> load_volume_file(const std::filesystem::path& path, const RawOverrides& raw, int model_index) {
  LoadedVolume out;
  const std::string name = path.filename().string();
  if (is_vox_path(path)) {
    RUBBLE_TRY(const voxel::VoxFile file, voxel::load_vox(path));
    if (model_index < 0 || static_cast<std::size_t>(model_index) >= file.models.size())
      return make_error(path.string(), ": has ", file.models.size(), " models, no model ", model_index);
    out.material = file.material(static_cast<std::size_t>(model_index), name);
    return out;
  }
  RUBBLE_TRY(const voxel::RawFormat format, raw_format_for(path, raw));
  RUBBLE_TRY(voxel::ScalarVolume volume, voxel::load_raw(path, format));
  out.scalar = std::move(volume);
  return out;
}

voxel::TransferFunction default_scan_transfer_function(int bits) {
  const voxel::IntensityWindow window = bits == 16 ? voxel::IntensityWindow{0.0f, 65535.0f} : voxel::IntensityWindow{};
  return voxel::TransferFunction::from_points({{0.0f, {0, 0, 0, 0}},
                                               {40.0f, {0.6f, 0.4f, 0.3f, 0.0f}},
                                               {160.0f, {0.9f, 0.7f, 0.55f, 0.15f}},
                                               {255.0f, {1.0f, 0.95f, 0.9f, 0.6f}}},
                                              window)
      .value();
}

ScanDefaults scan_defaults(const voxel::ScalarVolume& volume) {
  const int bits = voxel::bit_depth(volume);
  const voxel::VolumeStats stats = voxel::compute_stats(volume);
  ScanDefaults d;
  d.min = stats.min;
  d.max = stats.max;
  d.iso = 0.5 * (static_cast<double>(stats.min) + static_cast<double>(stats.max));
  // A constant volume has no range to spread the table over: keep the full-range defaults.
  if (stats.max <= stats.min) {
    d.tf = default_scan_transfer_function(bits);
    return d;
  }
  const auto lo = static_cast<float>(stats.min), hi = static_cast<float>(stats.max);
  if (bits == 16) {
    // The window maps [min, max] onto the whole table.
    d.tf = voxel::TransferFunction::from_points(default_scan_transfer_function(16).points(), {lo, hi}).value();
    return d;
  }
  // 8-bit data indexes the table directly: move the control points into [min, max] instead,
  // keeping their shape; fewer than 8 distinct steps keep the full-range table.
  if (hi - lo < 8.0f) {
    d.tf = default_scan_transfer_function(8);
    return d;
  }
  std::vector<voxel::ControlPoint> points = default_scan_transfer_function(8).points();
  for (voxel::ControlPoint& p : points) p.x = lo + (hi - lo) * p.x / 255.0f;
  d.tf = voxel::TransferFunction::from_points(std::move(points)).value();
  return d;
}

}  // namespace rubble::scenes
