#pragma once
// Whole-file reads and writes with errors a user understands and a size cap, so that a bad path
// or a huge file gives a message instead of a crash or a giant allocation.

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "rubble/core/result.hpp"

namespace rubble {

// Reads a whole file; fails if it is missing, not a regular file, or larger than max_bytes.
Result<std::vector<std::uint8_t>> read_file_bytes(const std::filesystem::path& path,
                                                  std::uint64_t max_bytes);
Result<std::string> read_file_text(const std::filesystem::path& path, std::uint64_t max_bytes);

// Writes a whole file through a temporary beside it, so a failed write never leaves half a file.
Result<void> write_file_bytes(const std::filesystem::path& path,
                              std::span<const std::uint8_t> bytes);
Result<void> write_file_text(const std::filesystem::path& path, const std::string& text);

}  // namespace rubble
