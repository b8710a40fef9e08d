#include "rubble/core/file.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/random.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <ctime>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <optional>
#include <fstream>
#include <system_error>

namespace rubble {
namespace {

Result<std::uint64_t> checked_size(const std::filesystem::path& path, std::uint64_t max_bytes) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status))
    return make_error(path.string(), ": no such file");
  if (!std::filesystem::is_regular_file(status))
    return make_error(path.string(), ": not a regular file");
  const std::uint64_t size = std::filesystem::file_size(path, ec);
  if (ec) return make_error(path.string(), ": cannot read its size (", ec.message(), ")");
  if (size > max_bytes)
    return make_error(path.string(), ": file is ", size, " bytes, more than the limit of ",
                      max_bytes, " bytes for this kind of file");
  return size;
}

template <class Container>
Result<Container> read_whole(const std::filesystem::path& path, std::uint64_t max_bytes) {
  RUBBLE_TRY(const std::uint64_t size, checked_size(path, max_bytes));
  std::ifstream in(path, std::ios::binary);
  if (!in) return make_error(path.string(), ": cannot open (", std::strerror(errno), ")");
  Container data(static_cast<std::size_t>(size), {});
  if (size > 0 && !in.read(reinterpret_cast<char*>(data.data()), static_cast<std::streamsize>(size)))
    return make_error(path.string(), ": read failed after ", in.gcount(), " of ", size, " bytes");
  return data;
}

}  // namespace

Result<std::vector<std::uint8_t>> read_file_bytes(const std::filesystem::path& path,
                                                  std::uint64_t max_bytes) {
  return read_whole<std::vector<std::uint8_t>>(path, max_bytes);
}

Result<std::string> read_file_text(const std::filesystem::path& path, std::uint64_t max_bytes) {
  return read_whole<std::string>(path, max_bytes);
}

namespace {

Error os_error(const std::filesystem::path& path, const char* what, int err) {
  return make_error(path.string(), ": ", what, " (", std::strerror(err), ")");
}

// Writes every byte to an open descriptor; any short write or error is the message.
Result<void> write_all(int fd, const std::filesystem::path& path, std::span<const std::uint8_t> bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int err = n < 0 ? errno : ENOSPC;
      return make_error(path.string(), ": write failed after ", done, " of ", bytes.size(), " bytes (",
                        std::strerror(err), ")");
    }
    done += static_cast<std::size_t>(n);
  }
  return success();
}

// Closes once; a failed close (NFS and some file systems report a full disk only there) is an error.
Result<void> close_checked(int& fd, const std::filesystem::path& path) {
  const int rc = ::close(fd);
  fd = -1;
  if (rc != 0 && errno != EINTR) return os_error(path, "write failed at close", errno);
  return success();
}

// A name no other writer uses: FILE.<16 hex digits>.partial, beside FILE (the folder of the
// rename). Random from the kernel, so two processes, or two threads, never pick the same one
// (and O_EXCL refuses the one-in-2^64 case anyway).
std::filesystem::path temporary_name(const std::filesystem::path& path) {
  std::uint64_t r = 0;
  if (::getrandom(&r, sizeof r, 0) != static_cast<ssize_t>(sizeof r))
    r = static_cast<std::uint64_t>(std::chrono::steady_clock::now().time_since_epoch().count()) ^
        (static_cast<std::uint64_t>(::getpid()) << 32);
  char suffix[32];
  std::snprintf(suffix, sizeof suffix, ".%016llx.partial", static_cast<unsigned long long>(r));
  std::string name = path.filename().string();
  constexpr std::size_t kNameMax = 255;  // NAME_MAX of every Linux file system
  if (name.size() + std::strlen(suffix) > kNameMax) name.resize(kNameMax - std::strlen(suffix));
  return path.parent_path() / (name + suffix);
}

std::filesystem::path folder_of(const std::filesystem::path& path) {
  return path.parent_path().empty() ? std::filesystem::path(".") : path.parent_path();
}

// The rename is on the disk only once the folder is: without this a power cut after a
// "successful" write could leave the old file (or none). A file system that cannot sync a
// folder (EINVAL) has nothing to sync.
void sync_folder(const std::filesystem::path& folder) {
  const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

// The bytes in a file of no name in the target's folder (O_TMPFILE): a kill while writing
// leaves nothing at all. Named (linkat) only once complete and synced, for the rename.
// nullopt: this file system has no O_TMPFILE; the caller creates a named temporary instead.
std::optional<Result<std::filesystem::path>> write_unnamed(const std::filesystem::path& path,
                                                           std::span<const std::uint8_t> bytes) {
  int fd = ::open(folder_of(path).c_str(), O_TMPFILE | O_WRONLY | O_CLOEXEC, 0644);
  if (fd < 0) return std::nullopt;
  auto fail = [&](Error e) -> std::optional<Result<std::filesystem::path>> {
    if (fd >= 0) ::close(fd);
    return Result<std::filesystem::path>(std::move(e));
  };
  if (auto ok = write_all(fd, path, bytes); !ok) return fail(ok.error());
  if (::fsync(fd) != 0) return fail(os_error(path, "write failed at sync", errno));
  const std::string self = "/proc/self/fd/" + std::to_string(fd);
  for (int attempt = 0; attempt < 8; ++attempt) {
    const std::filesystem::path tmp = temporary_name(path);
    if (::linkat(AT_FDCWD, self.c_str(), AT_FDCWD, tmp.c_str(), AT_SYMLINK_FOLLOW) == 0) {
      if (auto ok = close_checked(fd, path); !ok) {
        ::unlink(tmp.c_str());
        return Result<std::filesystem::path>(ok.error());
      }
      return Result<std::filesystem::path>(tmp);
    }
    if (errno != EEXIST) break;
  }
  // No /proc, or a link refused: the caller writes a named temporary instead.
  ::close(fd);
  return std::nullopt;
}

// The bytes in a temporary of a new, unique name, created with O_EXCL | O_NOFOLLOW: a file or
// symbolic link planted under any name is never opened, followed or truncated.
Result<std::filesystem::path> write_named(const std::filesystem::path& path, std::span<const std::uint8_t> bytes) {
  for (int attempt = 0;; ++attempt) {
    const std::filesystem::path tmp = temporary_name(path);
    int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
    if (fd < 0 && errno == EEXIST && attempt < 8) continue;
    if (fd < 0) return os_error(path, "cannot create", errno);
    Result<void> ok = write_all(fd, path, bytes);
    if (ok && ::fsync(fd) != 0) ok = os_error(path, "write failed at sync", errno);
    if (ok) {
      ok = close_checked(fd, path);
    } else {
      ::close(fd);
    }
    if (!ok) {
      ::unlink(tmp.c_str());
      return ok.error();
    }
    return tmp;
  }
}

}  // namespace

Result<void> write_file_bytes(const std::filesystem::path& path,
                              std::span<const std::uint8_t> bytes) {
  // A target that exists and is not a regular file (a device such as /dev/full or /dev/stdout,
  // a pipe) is written in place: renaming over it would replace the device node.
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (!ec && std::filesystem::exists(status) && !std::filesystem::is_regular_file(status)) {
    if (std::filesystem::is_directory(status)) return make_error(path.string(), ": is a folder, not a file");
    int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
    if (fd < 0) return os_error(path, "cannot open for writing", errno);
    if (auto ok = write_all(fd, path, bytes); !ok) {
      ::close(fd);
      return ok;
    }
    return close_checked(fd, path);
  }
  // Everything else goes to a complete, synced temporary beside it (same folder, so the rename
  // is atomic), which replaces the file only once every byte, the sync and the close succeeded:
  // a failed or killed write leaves the old file or none, never half a file, and two writers of
  // one file each rename a whole file of their own (the last one stays).
  auto unnamed = write_unnamed(path, bytes);
  Result<std::filesystem::path> tmp = unnamed ? std::move(*unnamed) : write_named(path, bytes);
  if (!tmp) return tmp.error();
  if (::rename(tmp.value().c_str(), path.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmp.value().c_str());
    return os_error(path, "cannot replace the file", err);
  }
  sync_folder(folder_of(path));
  return success();
}

namespace {

// The file a path names once symbolic links and ".." are resolved, as far as it exists.
std::filesystem::path resolved(const std::filesystem::path& p) {
  std::error_code ec;
  auto r = std::filesystem::weakly_canonical(std::filesystem::absolute(p, ec), ec);
  return ec ? std::filesystem::absolute(p, ec).lexically_normal() : r;
}

bool same_file(const std::filesystem::path& a, const std::filesystem::path& b) {
  if (a.empty() || b.empty()) return false;  // an option not given
  if (resolved(a) == resolved(b)) return true;
  std::error_code ec;
  return std::filesystem::equivalent(a, b, ec) && !ec;  // hard links to one file
}

}  // namespace

Result<void> check_outputs_distinct(const std::vector<NamedPath>& outputs, const std::vector<NamedPath>& inputs) {
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j)
      if (same_file(outputs[i].path, outputs[j].path))
        return make_error(outputs[i].role, " ", outputs[i].path.string(), " is the same file as ", outputs[j].role, " ",
                          outputs[j].path.string(), ": one would overwrite the other; name another file");
    for (const NamedPath& in : inputs)
      if (same_file(outputs[i].path, in.path))
        return make_error(outputs[i].role, " ", outputs[i].path.string(), " is the same file as ", in.role, " ",
                          in.path.string(), ", which this run reads: writing it would destroy it; name another file");
  }
  return success();
}

Result<FolderLock> FolderLock::acquire(const std::filesystem::path& folder, const std::string& what) {
  const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return os_error(folder, "cannot open the folder to lock it", errno);
  while (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    if (errno == EINTR) continue;
    const int err = errno;
    ::close(fd);
    if (err == EWOULDBLOCK)
      return make_error(folder.string(), ": another rubble process is using this folder for ", what,
                        "; wait for it to end or use another folder (nothing was written)");
    return os_error(folder, "cannot lock the folder", err);
  }
  return FolderLock(fd);
}

FolderLock& FolderLock::operator=(FolderLock&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = other.fd_;
    other.fd_ = -1;
  }
  return *this;
}

FolderLock::~FolderLock() {
  if (fd_ >= 0) ::close(fd_);  // releases the lock
}

std::string unique_run_id() {
  const auto now = std::chrono::system_clock::now();
  const std::time_t t = std::chrono::system_clock::to_time_t(now);
  const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() % 1000;
  std::tm tm{};
  gmtime_r(&t, &tm);
  char when[32];
  std::strftime(when, sizeof when, "%Y%m%dT%H%M%S", &tm);
  std::uint32_t r = 0;
  if (::getrandom(&r, sizeof r, 0) != static_cast<ssize_t>(sizeof r)) {
    static std::atomic<std::uint32_t> counter{0};  // no kernel randomness: at least unique in this process
    r = counter.fetch_add(1) ^ static_cast<std::uint32_t>(now.time_since_epoch().count());
  }
  char id[96];
  std::snprintf(id, sizeof id, "%s.%03dZ-%d-%08x", when, static_cast<int>(ms), static_cast<int>(::getpid()), r);
  return id;
}

Result<void> write_file_text(const std::filesystem::path& path, const std::string& text) {
  return write_file_bytes(path, std::span(reinterpret_cast<const std::uint8_t*>(text.data()),
                                          text.size()));
}

}  // namespace rubble
