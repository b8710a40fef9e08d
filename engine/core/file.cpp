#include "rubble/core/file.hpp"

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

Result<void> write_file_bytes(const std::filesystem::path& path,
                              std::span<const std::uint8_t> bytes) {
  std::filesystem::path tmp = path;
  tmp += ".partial";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) return make_error(path.string(), ": cannot create (", std::strerror(errno), ")");
    out.write(reinterpret_cast<const char*>(bytes.data()),
              static_cast<std::streamsize>(bytes.size()));
    if (!out.flush()) return make_error(path.string(), ": write failed (disk full?)");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) return make_error(path.string(), ": cannot replace the file (", ec.message(), ")");
  return success();
}

Result<void> write_file_text(const std::filesystem::path& path, const std::string& text) {
  return write_file_bytes(path, std::span(reinterpret_cast<const std::uint8_t*>(text.data()),
                                          text.size()));
}

}  // namespace rubble
