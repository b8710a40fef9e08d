#include "runtime/json_file.hpp"

#include <cstdint>
#include <vector>

#include "rubble/core/file.hpp"

namespace rubble::runtime {
namespace {

Result<void> make_parent(const std::filesystem::path& path) {
  if (const auto parent = path.parent_path(); !parent.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(parent, ec);
    if (ec) return make_error(path.string(), ": cannot make its folder (", ec.message(), ")");
  }
  return success();
}

}  // namespace

Result<void> write_text_file(const std::filesystem::path& path, const std::string& text) {
  RUBBLE_TRY_VOID(make_parent(path));
  return write_file_text(path, text);
}

Result<void> write_json_file(const std::filesystem::path& path, const nlohmann::json& value) {
  return write_text_file(path, json_text(value));
}

Result<void> write_png_file(const std::filesystem::path& path, const render::Image& image) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgba.size() != static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 4)
    return make_error(path.string(), ": no image to write (", image.width, "x", image.height, ")");
  RUBBLE_TRY_VOID(make_parent(path));
  return render::write_png(path, image);  // encoded in memory, written by the checked writer
}

}  // namespace rubble::runtime
