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

// The one checked writer under every file the program writes: the bytes go to a temporary of a
// unique name in FILE's folder (an unnamed O_TMPFILE file where the file system has them, else
// FILE.<16 hex digits>.partial made with O_CREAT | O_EXCL | O_NOFOLLOW, so a planted file or
// symbolic link is never followed), every write, the fsync and the close checked, then renamed
// over FILE and the folder synced: a failed or killed write leaves the old file or none, never
// half a file nor (with O_TMPFILE) a temporary; two writers of one file each rename a whole
// file of their own. A failure is a message naming the file and the errno (a full disk: "No
// space left on device"), its temporary removed. A target that exists and is not a regular
// file (/dev/full, /dev/stdout, a pipe) is written in place, checked the same.
Result<void> write_file_bytes(const std::filesystem::path& path,
                              std::span<const std::uint8_t> bytes);
Result<void> write_file_text(const std::filesystem::path& path, const std::string& text);

// One named file a command reads or writes, for the overlap check ("--record", "cost.json").
struct NamedPath {
  std::string role;
  std::filesystem::path path;
};

// The one check of every mode that writes several files: fails, naming both, when an output is
// the same file as another output or as an input (the same path, through symbolic links or
// "..", or a hard link), before anything is written. Empty paths (options not given) are skipped.
Result<void> check_outputs_distinct(const std::vector<NamedPath>& outputs, const std::vector<NamedPath>& inputs = {});

// An exclusive lock on a folder (flock on the folder itself, so it adds no file to it), held
// while the object lives and released by the kernel when the process ends, however it ends.
// Two runs writing one output folder or one perception session are kept apart: the second is
// refused with a message naming `what` and the folder.
class FolderLock {
 public:
  static Result<FolderLock> acquire(const std::filesystem::path& folder, const std::string& what);
  FolderLock(FolderLock&& other) noexcept : fd_(other.fd_) { other.fd_ = -1; }
  FolderLock& operator=(FolderLock&& other) noexcept;
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;
  ~FolderLock();

 private:
  explicit FolderLock(int fd) : fd_(fd) {}
  int fd_ = -1;
};

// An id no other run shares: UTC time to the millisecond, the process id and 32 random bits
// ("20261223T234622.123Z-4711-9f3a1c2e"), so runs started in the same second, by one process
// or several, are told apart.
std::string unique_run_id();

}  // namespace rubble
