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

// The one checked writer under every file the program writes: a temporary beside the file
// (FILE.partial), every write and the close checked, then renamed over FILE, so a failed or
// killed write leaves the old file or none, never half a file; a failure is a message naming
// the file and the errno (a full disk: "No space left on device"). A target that exists and
// is not a regular file (/dev/full, /dev/stdout, a pipe) is written in place, checked the same.
Result<void> write_file_bytes(const std::filesystem::path& path,
                              std::span<const std::uint8_t> bytes);
Result<void> write_file_text(const std::filesystem::path& path, const std::string& text);

}  // namespace rubble
