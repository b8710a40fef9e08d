#pragma once
// The command-line pieces every mode and benchmark shares: the exit status a command leaves,
// and the options and parsers more than one command takes. A benchmark includes this, never
// another mode's command file.

#include <CLI/CLI.hpp>

#include <map>
#include <string>
#include <vector>

#include <glm/vec2.hpp>

#include "rubble/core/result.hpp"
#include "rubble/octree/octree.hpp"
#include "scene.hpp"
#include "volume_files.hpp"

namespace rubble::game {

// Where a command's callback leaves the program's exit status.
int& exit_code();

// `--rule exact|study`: the octree subdivision rule, for the modes that build octrees.
inline CLI::Option* add_rule_option(CLI::App* cmd, octree::SubdivisionRule& rule) {
  const std::map<std::string, octree::SubdivisionRule> names{{"exact", octree::SubdivisionRule::Exact},
                                                               {"study", octree::SubdivisionRule::Study}};
  return cmd
      ->add_option("--rule", rule,
                   "octree subdivision rule: exact (a leaf is uniform) or study (the 2011 rule: equal child averages "
                   "make a leaf; lossy, symmetric objects collapse)")
      ->transform(CLI::CheckedTransformer(names))
      ->default_str("exact");
}

// `--data DIR`: the shared test data (vox/, raw/) that scenes and benchmarks read; empty means
// default_data_dir() ($RUBBLE_DATA, else the checkout's ../shared/testdata). Every command that
// reads the test data takes this one option and resolves it with data_dir_from.
CLI::Option* add_data_option(CLI::App* cmd, std::string& dir);
std::filesystem::path data_dir_from(const std::string& option);

// "WIDTHxHEIGHT" (1..8192 each), as --size takes it.
Result<glm::ivec2> parse_size(const std::string& text);

// The .raw format options (--dims X Y Z, --spacing X Y Z, --bits 8|16, --endian little|big) as
// CLI11 collects them (empty / 0 = not given), for every command that reads a .raw.
struct RawOptions {
  std::vector<int> dims;
  std::vector<float> spacing;
  int bits = 0;
  std::string endian;
  RawOverrides overrides() const;
};
void add_raw_options(CLI::App* cmd, RawOptions& raw);

}  // namespace rubble::game
