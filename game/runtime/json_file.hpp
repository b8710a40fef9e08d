#pragma once
// The one way the program writes its output files (cost reports, screenshots, benchmark
// results, reports): JSON dumped with invalid UTF-8 replaced, so a file name that is not UTF-8
// never aborts a run; PNGs encoded in memory; each into its folder (made if missing) through
// core's checked writer (rubble/core/file.hpp: every write and the close checked, a temporary
// renamed over the file), so a failed write is an error a mode turns into exit 1 and a killed
// one never leaves half a file.

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "runtime/json_dump.hpp"
#include "rubble/core/result.hpp"
#include "rubble/render/image.hpp"

namespace rubble::runtime {

// Every JSON the program prints or writes is json_text(value) (json_dump.hpp).
Result<void> write_json_file(const std::filesystem::path& path, const nlohmann::json& value);
Result<void> write_text_file(const std::filesystem::path& path, const std::string& text);
Result<void> write_png_file(const std::filesystem::path& path, const render::Image& image);

}  // namespace rubble::runtime
