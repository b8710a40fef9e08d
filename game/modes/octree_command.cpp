// `rubble octree build FILE [.raw options] --out F.rbo`: builds Rubble's octree of a volume file
// as the viewer does (the alpha of .vox palette indices, or of the transfer function over the
// data's values for a .raw) and saves it, header and checksum, for `rubble view FILE --octree`.
#include <cstdio>
#include <memory>

#include "modes/commands.hpp"
#include "cli/options.hpp"
#include "rubble/core/clock.hpp"
#include "rubble/core/file.hpp"
#include "rubble/core/log.hpp"
#include "rubble/octree/full_build.hpp"
#include "modes/view_octree.hpp"
#include "scenes/volume_files.hpp"

namespace rubble::modes {
namespace {

struct OctreeBuildOptions {
  std::string file;
  cli::RawOptions raw;
  std::string tf_file;
  std::string out;
  octree::SubdivisionRule rule = octree::SubdivisionRule::Exact;
  int model = 0;
  int depth = -1;
  double threshold = 0.0;
};

int run_octree_build(const OctreeBuildOptions& o) {
  auto fail = [](const std::string& message) {
    log_error("rubble octree build: ", message);
    return 1;
  };
  if (auto ok = check_outputs_distinct({{"--out", o.out}}, {{"the volume", o.file}, {"--tf", o.tf_file}}); !ok)
    return fail(ok.error().message);
  auto loaded = scenes::load_volume_file(o.file, o.raw.overrides(), o.model);
  if (!loaded) return fail(loaded.error().message);
  const scenes::LoadedVolume& volume = loaded.value();
  voxel::TransferFunction tf = volume.scalar ? scenes::scan_defaults(*volume.scalar).tf : scenes::default_scan_transfer_function(8);
  if (!o.tf_file.empty()) {
    auto read = voxel::load_transfer_function(o.tf_file);
    if (!read) return fail(read.error().message);
    tf = read.value();
  }
  const octree::AlphaLut lut = view_alpha_lut(volume, tf);
  const octree::BuildSettings settings{o.depth, static_cast<float>(o.threshold), o.rule};
  const std::int64_t start = now_ns();
  const octree::Octree tree = volume.material
                                  ? octree::build_octree(volume.material->indices, lut, settings)
                                  : std::visit([&](const auto& v) { return octree::build_octree(v, lut, settings); },
                                               *volume.scalar);
  const double ms = ns_to_ms(now_ns() - start);
  if (auto ok = octree::save_octree(o.out, tree, octree_source(volume, lut)); !ok) return fail(ok.error().message);
  std::printf("built %s (%s): depth %d, %zu nodes, %zu bricks, %zu bytes, %s rule, in %.2f ms -> %s\n", o.file.c_str(),
              voxel::dims_string(volume.dims()).c_str(), tree.depth, tree.nodes.size(), tree.bricks.size(), tree.bytes(),
              octree::subdivision_rule_name(tree.rule), ms, o.out.c_str());
  return 0;
}

}  // namespace

void register_octree_command(CLI::App& app) {
  CLI::App* octree_cmd = app.add_subcommand("octree", "Octree files: build one from a volume file and save it");
  octree_cmd->require_subcommand(1);
  auto opt = std::make_shared<OctreeBuildOptions>();
  CLI::App* cmd = octree_cmd->add_subcommand("build", "Build a volume file's octree and save it (.rbo)");
  cmd->add_option("file", opt->file, "Volume file (.vox, .raw, .raw.gz)")->required()->check(CLI::ExistingFile);
  cli::add_raw_options(cmd, opt->raw);
  cmd->add_option("--tf", opt->tf_file, "transfer function JSON (default: over the values the data holds)");
  cmd->add_option("--model", opt->model, ".vox: model index")->check(cli::integer_in(0, 1 << 20))->capture_default_str();
  cmd->add_option("--depth", opt->depth, "maximum depth (default: the full depth)")->check(cli::integer_in(0, 16));
  cmd->add_option("--threshold", opt->threshold, "alpha threshold, 0..1")->check(cli::finite_in(0.0, 1.0))->capture_default_str();
  cli::add_rule_option(cmd, opt->rule);
  cmd->add_option("--out", opt->out, "octree file to write (.rbo)")->required();
  cmd->callback([opt, cmd] {
    if (auto ok = cli::check_options_apply(*cmd, {opt->file}); !ok) {
      log_error("rubble octree build: ", ok.error().message);
      cli::exit_code() = 1;
      return;
    }
    cli::exit_code() = run_octree_build(*opt);
  });
}

}  // namespace rubble::modes
