// The `rubble` program: one binary, one subcommand per mode.

#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>

#include "info_command.hpp"

namespace {

// Where the shared test assets live when run from a checkout (tools/play runs from the root).
constexpr const char* kDefaultAssets[] = {
    "../shared/testdata/vox/chr_knight.vox", "../shared/testdata/vox/teapot.vox",
    "../shared/testdata/vox/monu1.vox", "../shared/testdata/raw/mni152_gm_197x233x189_u8.raw.gz"};

int run_info(const std::vector<std::string>& files, const rubble::game::RawOverrides& raw, bool json) {
  int failures = 0;
  for (const std::string& f : files) {
    auto text = rubble::game::describe_volume_file(f, raw, json);
    if (!text) {
      std::fprintf(stderr, "rubble info: %s\n", text.error().message.c_str());
      ++failures;
      continue;
    }
    std::cout << text.value() << (files.size() > 1 && !json ? "\n" : "");
  }
  return failures == 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Rubble: a voxel destruction game that measures what its octrees cost."};
  app.set_version_flag("--version", "rubble 0.1.0");
  app.require_subcommand(0, 1);

  std::vector<std::string> info_files;
  std::vector<int> dims;
  std::vector<float> spacing;
  int bits = 0;
  std::string endian;
  bool json = false;
  CLI::App* info = app.add_subcommand("info", "Print what a volume file (.vox, .raw, .raw.gz) holds");
  info->add_option("files", info_files, "Volume files")->required()->check(CLI::ExistingFile);
  info->add_option("--dims", dims, ".raw: dimensions X Y Z")->expected(3);
  info->add_option("--spacing", spacing, ".raw: voxel spacing X Y Z")->expected(3);
  info->add_option("--bits", bits, ".raw: bits per voxel")->check(CLI::IsMember({8, 16}));
  info->add_option("--endian", endian, ".raw: byte order of 16-bit data")->check(CLI::IsMember({"little", "big"}));
  info->add_flag("--json", json, "Print JSON instead of text");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }

  rubble::game::RawOverrides raw;
  if (!dims.empty()) raw.dims = glm::ivec3(dims[0], dims[1], dims[2]);
  if (!spacing.empty()) raw.spacing = glm::vec3(spacing[0], spacing[1], spacing[2]);
  if (bits != 0) raw.bits = bits;
  if (!endian.empty()) raw.endian = endian == "big" ? rubble::voxel::Endian::Big : rubble::voxel::Endian::Little;

  if (*info) return run_info(info_files, raw, json);

  // No subcommand: the main job. Until the demo scene exists, it checks the default scene's
  // assets and says what they hold.
  std::cout << "rubble: no mode given; checking the default scene's assets (rubble --help lists the modes)\n\n";
  std::vector<std::string> assets(std::begin(kDefaultAssets), std::end(kDefaultAssets));
  return run_info(assets, raw, false);
}
