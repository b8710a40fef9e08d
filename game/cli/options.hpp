#pragma once
// The command-line pieces every mode and benchmark shares: the exit status a command leaves,
// and the options and parsers more than one command takes. A benchmark includes this, never
// another mode's command file.

#include <CLI/CLI.hpp>

#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec2.hpp>

#include "rubble/core/result.hpp"
#include "rubble/octree/octree.hpp"
#include "scenes/scene.hpp"
#include "scenes/volume_files.hpp"

namespace rubble::cli {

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

// ---- The option validators every mode and benchmark uses --------------------------------
// One set, so that every option refuses the same things the same way: a number must parse
// whole (no trailing junk, no silent saturation), be finite (CLI11's Range lets NaN through)
// and lie in a range the message names: `--step: must be a finite number in [0.05, 8], got nan`.

// A closed range [lo, hi], or (lo, hi] with lo_open, of finite numbers. An open low bound
// must also hold in single precision (the options that have one store floats).
struct NumberRange {
  double lo = 0.0;
  double hi = 0.0;
  bool lo_open = false;
  bool contains(double v) const;
  std::string text() const;  // "[-90, 90]" or "(0, 1e+06]"
};

// The whole text as a number / integer, or nothing (junk, overflow, empty). Numbers may be
// "nan" or "inf" here: callers check finiteness against a NumberRange.
std::optional<double> parse_number(std::string_view text);
std::optional<std::int64_t> parse_integer(std::string_view text);
std::optional<std::uint64_t> parse_unsigned(std::string_view text);

// "must be a finite number in [lo, hi], got TEXT" when TEXT is not such a number, else ""; a
// number above an open low bound that is not above it as a float gets "(which is 0 in single
// precision)" after it.
std::string number_problem(std::string_view text, const NumberRange& range);

// CLI11 validators built on the above (CLI11 puts the option's name in front of the message).
CLI::Validator finite_in(double lo, double hi);
CLI::Validator positive_finite_at_most(double hi);  // (0, hi]
CLI::Validator integer_in(std::int64_t lo, std::int64_t hi);
CLI::Validator unsigned_in(std::uint64_t lo, std::uint64_t hi);

// Worker threads: every mode caps them here (bench octree's cap), so `--threads 3000` is
// refused instead of aborting in pthread_create.
inline constexpr int kMaxThreads = 256;
CLI::Option* add_threads_option(CLI::App* cmd, int& threads, const std::string& help);

// A comma-separated list of named numbers, each checked against its range, e.g. --camera
// AZ,EL,DIST: `--camera: elevation must be a finite number in [-90, 90], got nan`.
struct NumberField {
  const char* name;
  NumberRange range;
};
Result<std::vector<float>> parse_number_list(std::string_view text, std::string_view option,
                                             std::span<const NumberField> fields);

// "WIDTHxHEIGHT" (1..8192 each, nothing after it), as --size takes it.
Result<glm::ivec2> parse_size(const std::string& text);

// The .raw format options (--dims X Y Z, --spacing X Y Z, --bits 8|16, --endian little|big) as
// CLI11 collects them (empty / 0 = not given), for every command that reads a .raw.
struct RawOptions {
  std::vector<int> dims;
  std::vector<float> spacing;
  int bits = 0;
  std::string endian;
  scenes::RawOverrides overrides() const;
};
void add_raw_options(CLI::App* cmd, RawOptions& raw);

// Options that apply to one kind of volume file are refused, never ignored, for the files of
// the other kind (is_vox_path decides which): the .raw options above, --iso and --tf act on
// scalar data; --model picks a .vox model. With several files an option is refused only when
// no file of its kind is given. Looks at the options of `cmd` given on the command line:
// `--iso applies to .raw volumes (scalar data); teapot.vox is a MagicaVoxel file`.
Result<void> check_options_apply(const CLI::App& cmd, const std::vector<std::string>& files);

}  // namespace rubble::cli
