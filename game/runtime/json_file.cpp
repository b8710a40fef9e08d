#include "json_file.hpp"

#include "rubble/core/file.hpp"

namespace rubble::game {

Result<void> write_json_file(const std::filesystem::path& path, const nlohmann::json& value) {
  const std::string text = value.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
  if (const auto parent = path.parent_path(); !parent.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(parent, ec);
    if (ec) return make_error(path.string(), ": cannot make its folder (", ec.message(), ")");
  }
  return write_file_text(path, text);
}

}  // namespace rubble::game
