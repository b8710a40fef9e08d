// `rubble view FILE [.raw options]`: the 2011 study's application, a window showing one volume
// with its octree and rendering controls (view_window.hpp). The defaults follow the data: the
// mode by the file's type, the iso value and transfer-function window by the values it holds.
#include <cstdio>
#include <memory>

#include "modes/commands.hpp"
#include "cli/input_script.hpp"
#include "cli/options.hpp"
#include "modes/view_animation.hpp"
#include "modes/view_window.hpp"
#include "scenes/volume_files.hpp"
#include "rubble/core/log.hpp"

namespace rubble::modes {
namespace {

struct ViewOptions {
  std::string file;
  cli::RawOptions raw;
  std::string mode;
  std::string tf_file;
  std::string builder = "rubble";
  std::string size = "800x500";
  std::string input_script;
  std::string octree_file;
  std::string tf_dir = "assets/tf";
  std::string out = "out/view";
  std::string frame_octrees;
  bool animate = false;
  float fps = 8.0f;
  double iso = -1.0;
  int model = 0;
  int depth = -1;
  int frames = -1;
};

int run_view(const ViewOptions& o) {
  auto fail = [](const std::string& message) {
    log_error("rubble view: ", message);
    return 1;
  };
  auto size = cli::parse_size(o.size);
  if (!size) return fail(size.error().message);
  ViewSetup setup;
  setup.file = o.file;
  if (o.file.empty()) {
    // A saved octree on its own: what its leaves draw, in one colour.
    if (o.octree_file.empty()) return fail("give a volume FILE, or --octree F.rbo to view a saved octree on its own");
    if (o.animate) return fail("--animate needs a volume FILE");
    auto only = load_octree_only(o.octree_file);
    if (!only) return fail(only.error().message);
    setup.file = o.octree_file;
    setup.volume = std::move(only->volume);
    setup.octree_only = std::move(only->panel);
    std::printf("octree: %s on its own (no volume FILE): its leaves' voxels in one colour\n", o.octree_file.c_str());
  } else if (o.animate) {
    auto frames = load_volume_frames(o.file, o.raw.overrides());
    if (!frames) return fail(frames.error().message);
    if (frames->size() < 2)
      return fail(o.file + " has one frame: --animate plays a numbered .raw sequence (frame_000.raw, frame_001.raw, ...) "
                           "or a .vox with several models");
    setup.volume = frames->front();
    setup.animation = std::move(frames.value());
    setup.fps = o.fps;
    setup.frame_octrees = o.frame_octrees;
    std::printf("animation: %zu frames at %g a second\n", setup.animation.size(), static_cast<double>(o.fps));
  } else {
    if (!o.frame_octrees.empty()) return fail("--frame-octrees needs --animate");
    auto loaded = scenes::load_volume_file(o.file, o.raw.overrides(), o.model);
    if (!loaded) return fail(loaded.error().message);
    setup.volume = std::move(loaded.value());
  }
  const bool scalar = setup.volume.scalar.has_value();
  setup.mode = !o.mode.empty() ? o.mode : scalar ? "volume" : "solid";
  if (setup.mode == "solid" && scalar)
    return fail("solid mode draws palette-indexed models (.vox); use --mode volume or iso for " + o.file);
  if (setup.mode != "solid" && !scalar)
    return fail("--mode " + setup.mode + " draws scalar volumes (.raw); use --mode solid for " + o.file);
  if (scalar) {
    const scenes::ScanDefaults d = scenes::scan_defaults(*setup.volume.scalar);
    setup.tf = d.tf;
    setup.iso = d.iso;
    setup.value_min = d.min;
    setup.value_max = d.max;
    if (o.iso > static_cast<double>(d.max) || (o.iso >= 0.0 && o.iso < static_cast<double>(d.min)))
      return fail(str("--iso ", o.iso, " is outside the values in ", o.file, " (", d.min, "..", d.max, ")"));
    if (o.iso >= 0.0) setup.iso = o.iso;
    std::printf("values %u..%u: iso %g%s\n", d.min, d.max, setup.iso,
                o.tf_file.empty() ? ", transfer function over that range" : "");
  } else {
    setup.tf = scenes::default_scan_transfer_function(8);
  }
  if (!o.tf_file.empty()) {
    auto tf = voxel::load_transfer_function(o.tf_file);
    if (!tf) return fail(tf.error().message);
    setup.tf = tf.value();
  }
  if (!o.input_script.empty()) {
    auto script = cli::load_input_script(o.input_script);
    if (!script) return fail(script.error().message);
    setup.script = std::move(script.value());
  }
  setup.depth = o.depth;
  setup.builder = o.builder;
  if (!setup.octree_only) setup.octree_file = o.octree_file;
  setup.tf_dir = o.tf_dir;
  setup.width = size->x;
  setup.height = size->y;
  setup.frames = o.frames;
  setup.out = o.out;
  return run_view_window(std::move(setup));
}

}  // namespace

void register_view_command(CLI::App& app) {
  auto opt = std::make_shared<ViewOptions>();
  CLI::App* cmd = app.add_subcommand("view", "The 2011 study's volume viewer: a window with octree and rendering controls");
  cmd->add_option("file", opt->file, "Volume file (.vox, .raw, .raw.gz); optional with --octree")->check(CLI::ExistingFile);
  cli::add_raw_options(cmd, opt->raw);
  cmd->add_option("--mode", opt->mode, "solid (.vox), volume or iso (.raw); default: by the file's type")
      ->check(CLI::IsMember({"solid", "volume", "iso"}));
  cmd->add_option("--iso", opt->iso, "iso value in the data's units (default: the middle of the values it holds)")
      ->check(cli::finite_in(0.0, 65535.0));
  cmd->add_option("--tf", opt->tf_file, "transfer function JSON (default: over the values the data holds)");
  cmd->add_option("--model", opt->model, ".vox: model index")->check(cli::integer_in(0, 1 << 20))->capture_default_str();
  cmd->add_option("--depth", opt->depth, "the octree panel's maximum depth (default: the volume's full depth)")
      ->check(cli::integer_in(0, 16));
  cmd->add_option("--builder", opt->builder, "the octree panel's builder")
      ->check(CLI::IsMember({"seed-bfs-recursive", "seed-bfs-queue", "seed-dfs", "seed-octants", "rubble", "rubble-octants"}))
      ->capture_default_str();
  cmd->add_option("--octree", opt->octree_file,
                  "start with this saved octree (rubble octree build FILE --out F.rbo, or the panel's Save) as the panel's; "
                  "it must have been made from FILE with the same transfer function")
      ->check(CLI::ExistingFile);
  cmd->add_flag("--animate", opt->animate,
               "play FILE as an animation: every model of a .vox, or the numbered .raw files from FILE on "
               "(frame_000.raw, frame_001.raw, ...)");
  cmd->add_option("--fps", opt->fps, "--animate: frames a second")->check(cli::finite_in(1.0, 30.0))->capture_default_str();
  cmd->add_option("--frame-octrees", opt->frame_octrees,
                  "--animate: start with the frames' octrees saved in this folder (the Animation panel's "
                  "\"save octrees\" writes OUT/animation)")
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--tf-dir", opt->tf_dir, "where the transfer-function editor saves and loads NAME.json")
      ->capture_default_str();
  cmd->add_option("--size", opt->size, "window WIDTHxHEIGHT")->capture_default_str();
  cmd->add_option("--input-script", opt->input_script, "play this input script (format: game/cli/input_script.hpp)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--frames", opt->frames, "stop after this many frames (default: when the window closes)")
      ->check(cli::integer_in(1, 1 << 30));
  cmd->add_option("--out", opt->out, "folder for the script's screenshots and view_state.json")->capture_default_str();
  cmd->callback([opt, cmd] {
    // With no FILE (a saved octree on its own) no option has a file to apply to.
    Result<void> ok = opt->file.empty() ? success() : cli::check_options_apply(*cmd, {opt->file});
    // --animate plays every model of a .vox: one --model would be ignored.
    if (ok && opt->animate && cmd->count("--model") > 0)
      ok = make_error("--model picks one model to view; --animate plays every model of the file");
    if (!ok) {
      log_error("rubble view: ", ok.error().message);
      cli::exit_code() = 1;
      return;
    }
    cli::exit_code() = run_view(*opt);
  });
}

}  // namespace rubble::modes
