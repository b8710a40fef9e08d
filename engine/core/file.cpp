#include "rubble/core/file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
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

// Writes every byte to an open descriptor, then closes it; any short write, error or failed
// close (NFS and some file systems report a full disk only there) is the message.
Result<void> write_all_and_close(int fd, const std::filesystem::path& path, std::span<const std::uint8_t> bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int err = n < 0 ? errno : ENOSPC;
      ::close(fd);
      return make_error(path.string(), ": write failed after ", done, " of ", bytes.size(), " bytes (",
                        std::strerror(err), ")");
    }
    done += static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0) return make_error(path.string(), ": write failed at close (", std::strerror(errno), ")");
  return success();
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
    const int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
    if (fd < 0) return make_error(path.string(), ": cannot open for writing (", std::strerror(errno), ")");
    return write_all_and_close(fd, path, bytes);
  }
  // Everything else goes to a temporary beside it (same folder, so the rename is atomic), which
  // replaces the file only once every byte and the close succeeded: a failed or killed write
  // leaves the old file or none, never half a file.
  std::filesystem::path tmp = path;
  tmp += ".partial";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return make_error(path.string(), ": cannot create (", std::strerror(errno), ")");
  if (auto ok = write_all_and_close(fd, path, bytes); !ok) {
    std::filesystem::remove(tmp, ec);
    return ok;
  }
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    return make_error(path.string(), ": cannot replace the file (", ec.message(), ")");
  }
  return success();
}

Result<void> write_file_text(const std::filesystem::path& path, const std::string& text) {
  return write_file_bytes(path, std::span(reinterpret_cast<const std::uint8_t*>(text.data()),
                                          text.size()));
}

}  // namespace rubble
