#include "options.hpp"

#include <stdexcept>

namespace rubble::game {

CLI::Option* add_data_option(CLI::App* cmd, std::string& dir) {
  return cmd->add_option("--data", dir,
                         "Shared test data directory (vox/, raw/); default $RUBBLE_DATA, else ../shared/testdata");
}

std::filesystem::path data_dir_from(const std::string& option) {
  return option.empty() ? default_data_dir() : std::filesystem::path(option);
}

int& exit_code() {
  static int code = 0;
  return code;
}

Result<glm::ivec2> parse_size(const std::string& text) {
  const auto x = text.find('x');
  try {
    if (x == std::string::npos) throw std::invalid_argument(text);
    const glm::ivec2 s(std::stoi(text.substr(0, x)), std::stoi(text.substr(x + 1)));
    if (s.x < 1 || s.y < 1 || s.x > 8192 || s.y > 8192) throw std::out_of_range(text);
    return s;
  } catch (const std::exception&) {
    return make_error("--size: '", text, "' is not WIDTHxHEIGHT (1..8192 each)");
  }
}

void add_raw_options(CLI::App* cmd, RawOptions& raw) {
  cmd->add_option("--dims", raw.dims, ".raw: dimensions X Y Z")->expected(3);
  cmd->add_option("--spacing", raw.spacing, ".raw: voxel spacing X Y Z")->expected(3);
  cmd->add_option("--bits", raw.bits, ".raw: bits per voxel")->check(CLI::IsMember({8, 16}));
  cmd->add_option("--endian", raw.endian, ".raw: byte order of 16-bit data")->check(CLI::IsMember({"little", "big"}));
}

RawOverrides RawOptions::overrides() const {
  RawOverrides raw;
  if (dims.size() == 3) raw.dims = glm::ivec3(dims[0], dims[1], dims[2]);
  if (spacing.size() == 3) raw.spacing = glm::vec3(spacing[0], spacing[1], spacing[2]);
  if (bits != 0) raw.bits = bits;
  if (!endian.empty()) raw.endian = endian == "big" ? voxel::Endian::Big : voxel::Endian::Little;
  return raw;
}

}  // namespace rubble::game
