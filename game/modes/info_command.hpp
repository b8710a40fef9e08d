#pragma once
// `rubble info FILE`: what a volume file holds, so a user can check an asset before using it.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "rubble/core/result.hpp"
#include "volume_files.hpp"

namespace rubble::game {

// Picks the format from the extension (.vox, else .raw) and describes the file as text, or
// as JSON when `json` is set.
Result<std::string> describe_volume_file(const std::filesystem::path& path,
                                         const RawOverrides& raw, bool json);

// Describes each file to stdout (errors to stderr); 0 if all could be read, else 1.
int run_info(const std::vector<std::string>& files, const RawOverrides& raw, bool json);


}  // namespace rubble::game
