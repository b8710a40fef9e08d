#pragma once
// The one way the program writes JSON (cost reports, benchmark results): dumped with invalid
// UTF-8 replaced, so a file name that is not UTF-8 never aborts a run, into its folder (made if
// missing) through core's write-to-a-temporary-then-rename, so a failed or killed write never
// leaves half a file.

#include <filesystem>

#include <nlohmann/json.hpp>

#include "rubble/core/result.hpp"

namespace rubble::game {

Result<void> write_json_file(const std::filesystem::path& path, const nlohmann::json& value);

}  // namespace rubble::game
