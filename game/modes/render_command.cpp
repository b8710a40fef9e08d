// `rubble render FILE --mode solid|volume|iso --camera AZ,EL,DIST --out image.png`: renders one
// volume headless to a PNG, for users and for tests.
#include <cstdio>
#include <memory>
#include <sstream>
#include <vector>

#include "scenes/volume_files.hpp"
#include "modes/commands.hpp"
#include "runtime/json_file.hpp"
#include "cli/options.hpp"
#include "rubble/core/clock.hpp"
#include "rubble/core/file.hpp"
#include "rubble/core/log.hpp"
#include "rubble/render/camera.hpp"
#include "rubble/render/cpu_ray_caster.hpp"
#include "rubble/render/gl_context.hpp"
#include "rubble/render/gpu_octree.hpp"
#include "rubble/render/gpu_timer.hpp"
#include "rubble/render/gpu_volume.hpp"
#include "rubble/render/image.hpp"
#include "rubble/render/render_octree.hpp"
#include "rubble/render/render_target.hpp"
#include "rubble/voxel/raw_io.hpp"
#include "rubble/voxel/volume_stats.hpp"
#include "rubble/voxel/vox_io.hpp"

namespace rubble::modes {

namespace {

struct RenderOptions {
  std::string file;
  cli::RawOptions raw;
  std::string mode;  // empty: solid for .vox, volume for .raw
  std::string renderer = "octree";
  octree::SubdivisionRule rule = octree::SubdivisionRule::Exact;
  std::string camera = "35,20,2.2";
  std::string rotate = "0,0,0";
  std::string size = "320x240";
  std::string out = "render.png";
  std::string tf_file;
  double iso = -1.0;
  int model = 0;
  int level = -1;
  int max_steps = 4096;
  float step = 0.5f;
};

// The ranges --camera and --rotate take (elevation as a scene file's camera, -90..90 here since
// the camera handles looking straight down).
constexpr cli::NumberField kCameraFields[] = {{"azimuth", {-360.0, 360.0}},
                                         {"elevation", {-90.0, 90.0}},
                                         {"distance", {0.0, 1000.0, true}}};
constexpr cli::NumberField kRotateFields[] = {{"x", {-360.0, 360.0}}, {"y", {-360.0, 360.0}}, {"z", {-360.0, 360.0}}};

int run_render(const RenderOptions& o) {
  auto fail = [](const std::string& message) {
    log_error("rubble render: ", message);
    return 1;
  };
  if (auto ok = check_outputs_distinct({{"--out", o.out}}, {{"the volume", o.file}, {"--tf", o.tf_file}}); !ok)
    return fail(ok.error().message);
  const scenes::RawOverrides raw = o.raw.overrides();
  auto camera_args = cli::parse_number_list(o.camera, "--camera", kCameraFields);
  if (!camera_args) return fail(camera_args.error().message);
  auto rotation = cli::parse_number_list(o.rotate, "--rotate", kRotateFields);
  if (!rotation) return fail(rotation.error().message);
  auto size = cli::parse_size(o.size);
  if (!size) return fail(size.error().message);

  // No --mode: what the file type can show (a .raw has no palette for solid mode).
  const std::string mode = !o.mode.empty() ? o.mode : scenes::is_vox_path(o.file) ? "solid" : "volume";
  render::RenderSettings settings;
  settings.mode = mode == "solid" ? render::RenderMode::Solid
                  : mode == "volume" ? render::RenderMode::Volume
                                       : render::RenderMode::Isosurface;
  settings.traversal = o.renderer == "bruteforce" ? render::Traversal::BruteForce : render::Traversal::Octree;
  settings.max_steps = o.max_steps;
  settings.step = o.step;
  if (o.level >= 0) settings.draw_level = o.level;

  auto loaded = scenes::load_volume_file(o.file, raw, o.model);
  if (!loaded) return fail(loaded.error().message);
  scenes::LoadedVolume& volume = loaded.value();
  if (settings.mode == render::RenderMode::Solid && !volume.material)
    return fail("solid mode draws palette-indexed models (.vox); use --mode volume or iso for " + o.file);
  if (settings.mode != render::RenderMode::Solid && !volume.scalar)
    return fail(std::string("--mode ") + mode + " draws scalar volumes (.raw); use --mode solid for " + o.file);

  const int bits = volume.scalar ? voxel::bit_depth(*volume.scalar) : 8;
  // Without --tf and --iso the window and the iso value come from the values the data holds.
  // (A plain struct and a flag: GCC 12 -O3 takes the fields of an optional for uninitialised.)
  const bool scan = volume.scalar.has_value();
  scenes::ScanDefaults defaults;
  if (scan) defaults = scenes::scan_defaults(*volume.scalar);
  voxel::TransferFunction tf = scan ? defaults.tf : scenes::default_scan_transfer_function(bits);
  if (!o.tf_file.empty()) {
    auto loaded_tf = voxel::load_transfer_function(o.tf_file);
    if (!loaded_tf) return fail(loaded_tf.error().message);
    tf = loaded_tf.value();
  }
  const double range = bits == 16 ? 65535.0 : 255.0;
  if (o.iso > range) return fail(str("--iso ", o.iso, " is above the largest ", bits, "-bit value ", range));
  settings.iso_value = static_cast<float>((o.iso >= 0.0 ? o.iso : scan ? defaults.iso : 0.5 * range) / range);
  if (scan && o.iso >= 0.0) {
    // An iso value outside the data's values draws nothing (or the whole box): say so instead
    // of writing a blank image that looks like a renderer bug. The same in every mode and at
    // both bit depths (as `view`, where the iso value can be switched to), not only where the
    // value also passes the bit depth's largest.
    const voxel::VolumeStats s = voxel::compute_stats(*volume.scalar);
    if (o.iso > static_cast<double>(s.max))
      return fail(str("--iso ", o.iso, " is above every value in ", o.file, " (", s.min, "..", s.max, ")",
                      settings.mode == render::RenderMode::Isosurface ? ": the isosurface would be empty" : ""));
    if (settings.mode == render::RenderMode::Isosurface && o.iso <= static_cast<double>(s.min))
      log_warning("rubble render: warning: --iso ", o.iso, " is at or below every value in ", o.file, " (",
                  static_cast<unsigned>(s.min), "..", static_cast<unsigned>(s.max), "): the whole box is inside the surface");
  }

  const glm::ivec3 dims = volume.dims();
  const glm::vec3 extent = glm::vec3(dims) * volume.spacing();
  const float radius = 0.5f * glm::length(extent);
  const render::Camera camera = render::Camera::orbit(glm::vec3(0.0f), radius, camera_args.value()[0], camera_args.value()[1],
                                                      camera_args.value()[2] * radius);
  const glm::mat4 model =
      render::object_model(dims, volume.spacing(), {rotation.value()[0], rotation.value()[1], rotation.value()[2]});

  const std::int64_t build_start = now_ns();
  octree::Octree tree = volume.material ? render::build_solid_octree(volume.material->indices, o.rule)
                                        : render::build_scalar_octree(*volume.scalar, settings.mode, tf, settings.iso_value, o.rule);
  const double build_ms = ns_to_ms(now_ns() - build_start);

  render::Image image;
  std::string timing;
  render::StepStats steps;
  if (o.renderer == "cpu") {
    const std::int64_t start = now_ns();
    if (volume.material) {
      const render::CpuRenderObject object{&*volume.material, &tree, model};
      image = render::cpu_render_solid(camera, size->x, size->y, {&object, 1}, settings, 0, &steps);
    } else {
      const render::CpuScalarObject object{&*volume.scalar, &tf, &tree, model};
      image = render::cpu_render_scalar(camera, size->x, size->y, {&object, 1}, settings, 0, &steps);
    }
    timing = str(ns_to_ms(now_ns() - start), " ms CPU wall time");
  } else {
    auto context = render::GlContext::create({.width = size->x, .height = size->y, .headless = true});
    if (!context) return fail(context.error().message);
    auto caster = render::RayCaster::create();
    if (!caster) return fail(caster.error().message);
    if (auto ok = caster->prepare(settings.mode, settings.traversal); !ok) return fail(ok.error().message);
    const render::GpuVolume gpu_volume = volume.material ? render::GpuVolume::from_material(*volume.material)
                                                         : render::GpuVolume::from_scalar(*volume.scalar, tf);
    const render::GpuOctree gpu_tree(tree);
    render::RenderTarget target(size->x, size->y);
    const render::RenderObject object{&gpu_volume, &gpu_tree, model};
    render::GpuTimer timer(render::timing_method_for(*context.value()));
    // One untimed frame first: drivers finish compiling a program at its first draw.
    if (auto ok = caster->render(target, camera, {&object, 1}, settings); !ok) return fail(ok.error().message);
    timer.begin();
    if (auto ok = caster->render(target, camera, {&object, 1}, settings); !ok) return fail(ok.error().message);
    const double ms = timer.end_ms();
    timing = str(ms, " ms (", render::timing_method_name(timer.method()), ", ", context.value()->renderer(), ")");
    image = target.read_color();
    // Timed as the game draws; the steps per ray come from a second draw that counts them.
    settings.count_steps = true;
    if (auto ok = caster->render(target, camera, {&object, 1}, settings); !ok) return fail(ok.error().message);
    steps = target.step_stats(static_cast<std::uint32_t>(settings.max_steps));
  }
  if (auto ok = runtime::write_png_file(o.out, image); !ok) return fail(ok.error().message);
  std::printf("rendered %s (%s) in %s mode with the %s ray caster, %dx%d -> %s\n", o.file.c_str(),
              voxel::dims_string(dims).c_str(), mode.c_str(), o.renderer.c_str(), size->x, size->y, o.out.c_str());
  if (scan)
    std::printf("values %u..%u: iso %g%s\n", defaults.min, defaults.max, o.iso >= 0.0 ? o.iso : defaults.iso,
                o.tf_file.empty() ? ", transfer function over that range" : "");
  std::printf("octree: %d levels, %zu nodes, %zu bricks, %s rule, built in %.2f ms\n", tree.max_level + 1,
              tree.nodes.size(), tree.bricks.size(), octree::subdivision_rule_name(tree.rule), build_ms);
  std::printf("time: %s\n", timing.c_str());
  std::printf("steps per ray: mean %.2f, max %u, rays %llu, capped %llu\n", steps.mean, steps.max,
              static_cast<unsigned long long>(steps.rays), static_cast<unsigned long long>(steps.capped));
  return 0;
}

}  // namespace

void register_render_command(CLI::App& app) {
  auto opt = std::make_shared<RenderOptions>();
  CLI::App* cmd = app.add_subcommand("render", "Render one volume file headless to a PNG");
  cmd->add_option("file", opt->file, "Volume file (.vox, .raw, .raw.gz)")->required()->check(CLI::ExistingFile);
  cli::add_raw_options(cmd, opt->raw);
  cmd->add_option("--mode", opt->mode, "solid (.vox), volume or iso (.raw); default: by the file's type")
      ->check(CLI::IsMember({"solid", "volume", "iso"}));
  cmd->add_option("--renderer", opt->renderer, "octree (GPU), bruteforce (GPU marcher), cpu (CPU octree caster)")
      ->check(CLI::IsMember({"octree", "bruteforce", "cpu"}))
      ->capture_default_str();
  cmd->add_option("--camera", opt->camera, "AZIMUTH,ELEVATION,DISTANCE: degrees, degrees, bounding radii")
      ->capture_default_str();
  cmd->add_option("--rotate", opt->rotate, "object rotation X,Y,Z in degrees")->capture_default_str();
  cmd->add_option("--size", opt->size, "image WIDTHxHEIGHT")->capture_default_str();
  cmd->add_option("--out", opt->out, "PNG to write")->capture_default_str();
  cmd->add_option("--tf", opt->tf_file, "transfer function JSON (volume mode)");
  cmd->add_option("--iso", opt->iso, "iso value in the data's units (default: the middle of the values it holds)")
      ->check(cli::finite_in(0.0, 65535.0));
  cmd->add_option("--model", opt->model, ".vox: model index")->check(cli::integer_in(0, 1 << 20))->capture_default_str();
  cli::add_rule_option(cmd, opt->rule);
  cmd->add_option("--level", opt->level, "octree: deepest level to draw (coarser levels as blocks)")
      ->check(cli::integer_in(0, 16));
  cmd->add_option("--max-steps", opt->max_steps, "step cap per ray")->check(CLI::Range(1, 1 << 20))->capture_default_str();
  cmd->add_option("--step", opt->step, "volume/iso sample spacing in voxels")->check(cli::finite_in(0.05, 8.0))->capture_default_str();
  cmd->callback([opt, cmd] {
    if (auto ok = cli::check_options_apply(*cmd, {opt->file}); !ok) {
      log_error("rubble render: ", ok.error().message);
      cli::exit_code() = 1;
      return;
    }
    cli::exit_code() = run_render(*opt);
  });
}

}  // namespace rubble::modes
