#pragma once
// `rubble info FILE`: what a volume file holds, so a user can check an asset before using it.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "rubble/core/result.hpp"
#include "rubble/voxel/raw_io.hpp"

namespace rubble::game {

// .raw options given on the command line; each overrides the sidecar or the file name.
struct RawOverrides {
  std::optional<glm::ivec3> dims;
  std::optional<glm::vec3> spacing;
  std::optional<int> bits;
  std::optional<voxel::Endian> endian;
};

// The overrides from command-line values as CLI11 collects them (empty / 0 = not given).
RawOverrides raw_overrides_from(const std::vector<int>& dims, const std::vector<float>& spacing, int bits,
                                const std::string& endian);

// Picks the format from the extension (.vox, else .raw) and describes the file as text, or
// as JSON when `json` is set.
Result<std::string> describe_volume_file(const std::filesystem::path& path,
                                         const RawOverrides& raw, bool json);

// Describes each file to stdout (errors to stderr); 0 if all could be read, else 1.
int run_info(const std::vector<std::string>& files, const RawOverrides& raw, bool json);


// The .raw format from overrides, sidecar and file name, in that order of precedence.
Result<voxel::RawFormat> raw_format_for(const std::filesystem::path& path, const RawOverrides& raw);

}  // namespace rubble::game
