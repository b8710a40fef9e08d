#include "json_file.hpp"

#include <cstdint>
#include <vector>

#include <stb_image_write.h>  // the implementation is compiled once, in rubble::render

#include "rubble/core/file.hpp"

namespace rubble::game {
namespace {

Result<void> make_parent(const std::filesystem::path& path) {
  if (const auto parent = path.parent_path(); !parent.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(parent, ec);
    if (ec) return make_error(path.string(), ": cannot make its folder (", ec.message(), ")");
  }
  return success();
}

void append_bytes(void* context, void* data, int size) {
  auto* out = static_cast<std::vector<std::uint8_t>*>(context);
  const auto* bytes = static_cast<const std::uint8_t*>(data);
  out->insert(out->end(), bytes, bytes + size);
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
  std::vector<std::uint8_t> png;
  if (stbi_write_png_to_func(append_bytes, &png, image.width, image.height, 4, image.rgba.data(), image.width * 4) == 0)
    return make_error(path.string(), ": cannot encode the PNG");
  RUBBLE_TRY_VOID(make_parent(path));
  return write_file_bytes(path, png);
}

}  // namespace rubble::game
