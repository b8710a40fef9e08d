#pragma once
// `rubble info FILE`: what a volume file holds, so a user can check an asset before using it.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "rubble/core/result.hpp"
#include "scenes/volume_files.hpp"

namespace rubble::modes {

// What `info` says about one file: as JSON and as text.
struct Description {
  nlohmann::json data;
  std::string text;
};

// Picks the format from the extension (.vox, else .raw) and describes the file.
Result<Description> describe_volume_file(const std::filesystem::path& path, const scenes::RawOverrides& raw);

// Describes each file to stdout (errors to stderr); 0 if all could be read, else 1. With `json`,
// one object for one file, one array of them for several.
int run_info(const std::vector<std::string>& files, const scenes::RawOverrides& raw, bool json);


}  // namespace rubble::modes
