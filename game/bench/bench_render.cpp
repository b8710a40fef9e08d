// `rubble bench render --json OUT`: the ray casters on fixed camera paths around a 64^3 and a
// 256^3 solid object, the real brain volume in volume and isosurface modes, a scene of 100
// props and the courtyard scene. Per case: octree, brute-force and CPU ray caster time per
// frame, their speed-up, the octree image's RMSE against the brute-force image, and steps per
// ray; solid cases also the octree caster with rays that start at the surface (surface boxes
// instead of the proxy box), its time, its speed against the proxy-box caster and its RMSE.
// GPU times are glFinish-fenced CPU times on software renderers and timer queries on hardware;
// the JSON says which (`timing_method`).

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "bench/benchmarks.hpp"
#include "cli/interrupt.hpp"
#include "runtime/json_file.hpp"
#include "cli/options.hpp"
#include "bench/render_results.hpp"
#include "scenes/scene.hpp"
#include "runtime/static_objects.hpp"
#include "scenes/volume_files.hpp"
#include "rubble/core/clock.hpp"
#include "rubble/core/log.hpp"
#include "rubble/core/rng.hpp"
#include "rubble/render/camera.hpp"
#include "rubble/render/cpu_ray_caster.hpp"
#include "rubble/render/gl_context.hpp"
#include "rubble/render/gpu_octree.hpp"
#include "rubble/render/gpu_timer.hpp"
#include "rubble/render/gpu_volume.hpp"
#include "rubble/render/image.hpp"
#include "rubble/render/render_octree.hpp"
#include "rubble/render/render_target.hpp"
#include "rubble/voxel/vox_io.hpp"

namespace rubble::bench {
namespace {

struct BenchOptions {
  std::string json_path;
  std::string images_dir;
  int width = 320;
  int height = 240;
  // Image sizes, each case drawn at each; --width/--height alone give one size.
  std::vector<std::string> sizes{"320x240", "800x600"};
  bool one_size = false;  // --width or --height given
  int frames = 4;
  bool skip_cpu = false;
  std::vector<std::string> only;  // --cases: just these (all when empty)
  std::string data_dir;  // empty: default_data_dir()
};

// The shape both rock generators draw, from one seed: a lumpy ball of side n (the lumps
// separable, one table per axis: the generation is part of the CI smoke run) with 12 craters.
struct RockShape {
  struct Crater { glm::vec3 c; float r; };
  int n;
  float centre;
  std::vector<Crater> craters;
  std::vector<float> sx, sy, sz;
  RockShape(int side, std::uint64_t seed) : n(side), centre(0.5f * float(side)) {
    Rng rng(seed);
    for (int i = 0; i < 12; ++i) {
      const glm::vec3 dir = glm::normalize(glm::vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)) + 1e-3f);
      craters.push_back({glm::vec3(0.5f * float(n)) + dir * (0.42f * float(n)), rng.uniform(0.06f, 0.16f) * float(n)});
    }
    const float phase = rng.uniform(0.0f, 6.28f);
    sx.resize(std::size_t(n));
    sy.resize(std::size_t(n));
    sz.resize(std::size_t(n));
    for (int i = 0; i < n; ++i) {
      const float q = (float(i) + 0.5f - centre) / float(n);
      sx[std::size_t(i)] = std::sin(11.0f * q + phase);
      sy[std::size_t(i)] = std::sin(9.0f * q + 1.3f);
      sz[std::size_t(i)] = 0.03f * std::sin(13.0f * q + 2.0f * phase);
    }
  }
  // The centre of voxel (x, y, z).
  static glm::vec3 voxel_centre(int x, int y, int z) { return glm::vec3(x, y, z) + 0.5f; }
  // How far inside the lumpy ball the voxel's centre p lies, in units of the side (negative
  // outside), craters not counted.
  float ball_depth(int x, int y, int z, glm::vec3 p) const {
    const glm::vec3 q = (p - centre) / float(n);
    const float lumps = 0.035f * sx[std::size_t(x)] * sy[std::size_t(y)] + sz[std::size_t(z)];
    return 0.4f + lumps - glm::length(q);
  }
};

// A lumpy rock with craters: a deterministic solid object of side n with empty space around and
// inside its box, coloured in bands by height.
voxel::MaterialVolume make_rock(int n, std::uint64_t seed) {
  voxel::MaterialVolume m;
  m.indices = voxel::Volume8::create(glm::ivec3(n)).value();
  m.palette.colours[1] = {120, 110, 100, 255};
  m.palette.colours[2] = {150, 135, 115, 255};
  m.palette.colours[3] = {175, 160, 130, 255};
  m.palette.colours[4] = {200, 190, 160, 255};
  const RockShape rock(n, seed);
  auto data = m.indices.mutable_data();
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        const glm::vec3 p = RockShape::voxel_centre(x, y, z);
        if (rock.ball_depth(x, y, z, p) < 0.0f) continue;
        bool carved = false;
        for (const RockShape::Crater& k : rock.craters) carved = carved || glm::length(p - k.c) < k.r;
        if (carved) continue;
        data[m.indices.index(x, y, z)] = static_cast<std::uint8_t>(1 + std::min(3, int(4.0f * float(y) / float(n))));
      }
  return m;
}

// The rock as a smooth 8-bit scalar field of side n: 128 on its surface, rising inwards and
// falling outwards over about 3 % of the side, so volume and iso modes have empty space around
// and inside the box, a soft shell and a solid interior.
voxel::ScalarVolume make_rock_field(int n, std::uint64_t seed) {
  auto v = voxel::Volume8::create(glm::ivec3(n)).value();
  const RockShape rock(n, seed);
  auto data = v.mutable_data();
  constexpr float kShell = 0.03f;  // |d| beyond which the value is clamped to 0 or 255
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        const glm::vec3 p = RockShape::voxel_centre(x, y, z);
        // Signed distance inside the lumpy ball and outside every crater, in units of the side;
        // craters only lower it, so they are not looked at where it is already clamped to 0.
        float d = rock.ball_depth(x, y, z, p);
        if (d > -kShell * (128.0f / 127.0f))
          for (const RockShape::Crater& k : rock.craters) d = std::min(d, (glm::length(p - k.c) - k.r) / float(n));
        const float value = 128.0f + d * (127.0f / kShell);
        data[v.index(x, y, z)] = static_cast<std::uint8_t>(std::clamp(value, 0.0f, 255.0f));
      }
  return v;
}

// One case: the objects of a scene in the form each renderer takes.
struct BenchCase {
  std::string name;
  render::RenderMode mode = render::RenderMode::Solid;
  std::vector<voxel::MaterialVolume> materials;   // solid cases
  std::shared_ptr<const voxel::ScalarVolume> scalar;  // volume / iso cases (shared by their modes)
  voxel::TransferFunction tf = voxel::TransferFunction::ramp();
  float iso = 0.5f;
  std::vector<std::size_t> object_volume;  // object i draws volume object_volume[i]
  std::vector<glm::mat4> models;
  float scene_radius = 1.0f;
  // The camera path: an orbit about `target` at `camera_distance` (0: twice the radius),
  // starting at `azimuth` and rising and falling by 10 degrees about `elevation`.
  glm::vec3 target{0.0f};
  float camera_distance = 0.0f;
  float azimuth = 20.0f, elevation = 20.0f;
  bool cpu = true;  // also draw it with the CPU ray caster (unless --no-cpu)
};

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? 0.0 : s / double(v.size());
}

Result<RenderCaseRow> run_case(const BenchCase& bc, const BenchOptions& o, glm::ivec2 size, render::RayCaster& caster,
                               render::TimingMethod method) {
  // Per-volume GPU data and octrees, built before anything is timed.
  std::vector<render::GpuVolume> volumes;
  std::vector<octree::Octree> trees;
  if (bc.scalar) {
    volumes.push_back(render::GpuVolume::from_scalar(*bc.scalar, bc.tf));
    trees.push_back(render::build_scalar_octree(*bc.scalar, bc.mode, bc.tf, bc.iso));
  } else {
    for (const auto& m : bc.materials) {
      volumes.push_back(render::GpuVolume::from_material(m));
      trees.push_back(render::build_solid_octree(m.indices));
    }
  }
  std::vector<render::GpuOctree> gpu_trees;
  for (const auto& t : trees) gpu_trees.emplace_back(t);
  std::vector<render::RenderObject> objects;
  std::vector<render::CpuRenderObject> cpu_objects;
  std::vector<render::CpuScalarObject> cpu_scalar_objects;
  for (std::size_t i = 0; i < bc.models.size(); ++i) {
    const std::size_t v = bc.object_volume[i];
    objects.push_back({&volumes[v], &gpu_trees[v], bc.models[i]});
    if (bc.scalar)
      cpu_scalar_objects.push_back({bc.scalar.get(), &bc.tf, &trees[v], bc.models[i]});
    else
      cpu_objects.push_back({&bc.materials[v], &trees[v], bc.models[i]});
  }

  render::RenderSettings s;
  s.mode = bc.mode;
  s.iso_value = bc.iso;
  s.step = bc.mode == render::RenderMode::Solid ? 0.5f : 1.0f;
  render::RenderTarget target(size.x, size.y);
  render::GpuTimer timer(method);
  std::vector<double> t_oct, t_brute, t_surface, t_v1, t_cpu, rmse, surface_rmse, v1_rmse, st_oct, st_brute, st_surface, st_cpu, ns_oct,
      ns_brute;
  // Solid cases also draw the octree caster with rays that start at the surface (surface
  // boxes); the octree caster proper is the default, every object's proxy box.
  const bool solid = bc.mode == render::RenderMode::Solid;
  const float distance = bc.camera_distance > 0.0f ? bc.camera_distance : 2.0f * bc.scene_radius;
  auto camera_at = [&](int f) {
    const float az = 360.0f * float(f) / float(o.frames) + bc.azimuth;
    return render::Camera::orbit(bc.target, bc.scene_radius, az, bc.elevation + 10.0f * std::sin(float(f)), distance);
  };
  // The variants a frame draws: octree (proxy box), brute force and, for solid cases, the
  // octree caster from surface boxes and the first octree caster (the baseline of the
  // proxy-box caster's own speed-up).
  const int variants = solid ? 4 : 2;
  auto set_variant = [&](int k) {
    s.traversal = k == 1 ? render::Traversal::BruteForce : k == 3 ? render::Traversal::OctreeV1 : render::Traversal::Octree;
    s.surface_boxes = k == 2;
  };
  // Compile and first-touch outside the timing, from the first camera, twice: after one
  // round the first timed draw of a run still took 130 ms against 18-28 ms for the next
  // frames (solid_64, llvmpipe); after two it is in line with them.
  for (int round = 0; round < 2; ++round) {
    for (int k = 0; k < variants; ++k) {
      set_variant(k);
      for (bool count : {false, true}) {
        s.count_steps = count;
        if (auto ok = caster.render(target, camera_at(0), objects, s); !ok) return ok.error();
      }
    }
  }
  for (int f = 0; f < o.frames; ++f) {
    const render::Camera camera = camera_at(f);
    render::Image images[4];
    for (int k = 0; k < variants; ++k) {
      set_variant(k);
      // Timed as the game draws (no step counter); the steps come from a second, untimed draw
      // of the same frame that counts them.
      s.count_steps = false;
      timer.begin();
      if (auto ok = caster.render(target, camera, objects, s); !ok) return ok.error();
      const double ms = timer.end_ms();
      (k == 0 ? t_oct : k == 1 ? t_brute : k == 2 ? t_surface : t_v1).push_back(ms);
      images[k] = target.read_color();
      if (k == 3) continue;  // the baseline is timed and compared; its steps are not reported
      s.count_steps = true;
      if (auto ok = caster.render(target, camera, objects, s); !ok) return ok.error();
      const render::StepStats st = target.step_stats(static_cast<std::uint32_t>(s.max_steps));
      (k == 0 ? st_oct : k == 1 ? st_brute : st_surface).push_back(st.mean);
      // The whole draw over all its steps: fixed costs (clear, fence, shading the hit) included.
      const double all_steps = st.mean * double(st.rays);
      if (k < 2) (k == 0 ? ns_oct : ns_brute).push_back(all_steps > 0 ? ms * 1e6 / all_steps : 0.0);
    }
    s.surface_boxes = false;
    rmse.push_back(render::compare_images(images[0], images[1]).rmse);
    if (solid) {
      surface_rmse.push_back(render::compare_images(images[2], images[1]).rmse);
      v1_rmse.push_back(render::compare_images(images[3], images[1]).rmse);
    }
    render::Image cpu_image;
    // The CPU ray caster in every mode (not the courtyard: bc.cpu), so the study's CPU/GPU
    // comparison holds in each.
    if (bc.cpu && !o.skip_cpu) {
      render::StepStats cpu_steps;
      const std::int64_t start = now_ns();
      cpu_image = bc.scalar ? render::cpu_render_scalar(camera, size.x, size.y, cpu_scalar_objects, s, 0, &cpu_steps)
                            : render::cpu_render_solid(camera, size.x, size.y, cpu_objects, s, 0, &cpu_steps);
      t_cpu.push_back(ns_to_ms(now_ns() - start));
      st_cpu.push_back(cpu_steps.mean);
    }
    if (f == 0 && !o.images_dir.empty()) {
      const std::filesystem::path dir(o.images_dir);
      const std::string stem = bc.name + "_" + std::to_string(size.x) + "x" + std::to_string(size.y);
      // A picture that cannot be written fails the run (exit 1 with the file and the reason).
      RUBBLE_TRY_VOID(runtime::write_png_file(dir / (stem + "_octree.png"), images[0]));
      RUBBLE_TRY_VOID(runtime::write_png_file(dir / (stem + "_bruteforce.png"), images[1]));
      if (solid) {
        RUBBLE_TRY_VOID(runtime::write_png_file(dir / (stem + "_surface.png"), images[2]));
        RUBBLE_TRY_VOID(runtime::write_png_file(dir / (stem + "_octree_v1.png"), images[3]));
      }
      if (!cpu_image.rgba.empty()) RUBBLE_TRY_VOID(runtime::write_png_file(dir / (stem + "_cpu.png"), cpu_image));
    }
  }
  RenderCaseRow r;
  r.name = bc.name;
  r.mode = render::render_mode_name(bc.mode);
  r.width = size.x;
  r.height = size.y;
  r.objects = bc.models.size();
  if (bc.mode != render::RenderMode::Solid) r.step_voxels = s.step;
  r.octree_ms = mean(t_oct);
  r.bruteforce_ms = mean(t_brute);
  r.speedup = r.octree_ms > 0 ? r.bruteforce_ms / r.octree_ms : 0.0;
  r.image_rmse = mean(rmse);
  r.steps_per_ray.octree = mean(st_oct);
  r.steps_per_ray.bruteforce = mean(st_brute);
  r.ns_per_step.octree = mean(ns_oct);
  r.ns_per_step.bruteforce = mean(ns_brute);
  if (!t_surface.empty()) {
    r.surface_ms = mean(t_surface);
    r.surface_vs_proxy = *r.surface_ms > 0 ? r.octree_ms / *r.surface_ms : 0.0;
    r.surface_rmse = mean(surface_rmse);
    r.steps_per_ray.surface = mean(st_surface);
  }
  if (!t_v1.empty()) {
    r.v1_ms = mean(t_v1);
    r.vs_v1 = r.octree_ms > 0 ? *r.v1_ms / r.octree_ms : 0.0;
    r.v1_rmse = mean(v1_rmse);
  }
  if (!t_cpu.empty()) {
    r.cpu_ms = mean(t_cpu);
    r.steps_per_ray.cpu = mean(st_cpu);
  }
  return r;
}

BenchCase solid_case(const std::string& name, voxel::MaterialVolume m) {
  BenchCase bc;
  bc.name = name;
  const glm::ivec3 dims = m.indices.dims();
  bc.scene_radius = 0.5f * glm::length(glm::vec3(dims));
  bc.materials.push_back(std::move(m));
  bc.object_volume = {0};
  bc.models = {render::object_model(dims, glm::vec3(1.0f))};
  return bc;
}

// The volume and iso cases of one 8-bit scalar volume: STEM_volume and STEM_iso, iso 128.
void add_scalar_cases(std::vector<BenchCase>& cases, const std::string& stem,
                      const std::shared_ptr<const voxel::ScalarVolume>& volume) {
  const glm::ivec3 dims = voxel::dims_of(*volume);
  for (render::RenderMode mode : {render::RenderMode::Volume, render::RenderMode::Isosurface}) {
    BenchCase bc;
    bc.name = stem + (mode == render::RenderMode::Volume ? "_volume" : "_iso");
    bc.mode = mode;
    bc.scalar = volume;
    bc.tf = scenes::default_scan_transfer_function(8);
    bc.iso = 128.0f / 255.0f;
    bc.scene_radius = 0.5f * glm::length(glm::vec3(dims));
    bc.object_volume = {0};
    bc.models = {render::object_model(dims, glm::vec3(1.0f))};
    cases.push_back(std::move(bc));
  }
}

Result<std::vector<BenchCase>> make_cases(const BenchOptions& o) {
  std::vector<BenchCase> cases;
  cases.push_back(solid_case("solid_64", make_rock(64, 64)));
  cases.push_back(solid_case("solid_256", make_rock(256, 256)));

  const std::filesystem::path data = cli::data_dir_from(o.data_dir);
  RUBBLE_TRY(scenes::LoadedVolume brain, scenes::load_volume_file(data / "raw" / "mni152_gm_197x233x189_u8.raw.gz", {}));
  add_scalar_cases(cases, "brain", std::make_shared<const voxel::ScalarVolume>(std::move(*brain.scalar)));

  // A 256^3 scalar volume: the rock as a smooth field, iso 128 on its surface.
  add_scalar_cases(cases, "field256", std::make_shared<const voxel::ScalarVolume>(make_rock_field(256, 256)));

  // 100 props on a 10 x 10 grid, the testdata models turned every which way.
  BenchCase props;
  props.name = "props_100";
  for (const char* file : {"chr_knight.vox", "chr_sword.vox", "deer.vox", "teapot.vox", "monu0.vox"}) {
    RUBBLE_TRY(scenes::LoadedVolume v, scenes::load_volume_file(data / "vox" / file, {}));
    props.materials.push_back(std::move(*v.material));
  }
  Rng rng(100);
  const float pitch = 40.0f;
  for (int i = 0; i < 100; ++i) {
    const std::size_t v = static_cast<std::size_t>(i) % props.materials.size();
    const glm::ivec3 dims = props.materials[v].indices.dims();
    const float scale = 30.0f / float(std::max({dims.x, dims.y, dims.z}));
    const glm::vec3 pos((float(i % 10) - 4.5f) * pitch, rng.uniform(-5.0f, 5.0f), (float(i / 10) - 4.5f) * pitch);
    props.object_volume.push_back(v);
    props.models.push_back(render::object_model(dims, glm::vec3(scale), {rng.uniform(0, 360), rng.uniform(0, 360), 0.0f}, pos));
  }
  props.scene_radius = 5.0f * pitch * 1.3f;
  cases.push_back(std::move(props));

  // The courtyard scene as the game places it (many objects, boxes that overlap), orbited from
  // its own camera; no CPU caster (the GPU casters are what it compares).
  RUBBLE_TRY(scenes::Scene courtyard, scenes::make_scene("courtyard", data));
  BenchCase yard;
  yard.name = "courtyard";
  yard.cpu = false;
  for (scenes::SceneObject& obj : courtyard.objects) {
    yard.object_volume.push_back(yard.materials.size());
    yard.models.push_back(runtime::placed_model(obj));
    yard.materials.push_back(std::move(obj.volume));
  }
  yard.target = courtyard.camera.target;
  yard.scene_radius = courtyard.camera.radius;
  yard.camera_distance = courtyard.camera.distance * courtyard.camera.radius;
  yard.azimuth = courtyard.camera.azimuth_degrees;
  yard.elevation = courtyard.camera.elevation_degrees;
  cases.push_back(std::move(yard));
  return cases;
}

// An optional figure in the table: its first 8 characters, or "-" where it was not measured.
std::string cell(const std::optional<double>& v) { return v ? str(*v).substr(0, 8) : "-"; }

void print_header(const RenderBenchResult& r) {
  std::printf("renderer: %s; GPU times: %s; %d frames per case\n", r.renderer.c_str(), r.timing_method.c_str(), r.frames);
  std::printf("%-15s %-7s %-8s %10s %14s %9s %8s %8s %9s %8s %9s %8s %13s %13s %9s %8s %8s\n", "case", "mode",
              "size", "octree_ms", "bruteforce_ms", "cpu_ms", "speedup", "rmse", "surf_ms", "x_proxy", "v1_ms", "x_v1",
              "steps_octree", "steps_brute", "steps_cpu", "ns_oct", "ns_brute");
}

void print_case(const RenderCaseRow& c) {
  const std::string size = std::to_string(c.width) + "x" + std::to_string(c.height);
  std::printf("%-15s %-7s %-8s %10.2f %14.2f %9s %8.2f %8.4f %9s %8s %9s %8s %13.2f %13.2f %9s %8.2f %8.2f\n",
              c.name.c_str(), c.mode.c_str(), size.c_str(), c.octree_ms, c.bruteforce_ms, cell(c.cpu_ms).c_str(),
              c.speedup, c.image_rmse, cell(c.surface_ms).c_str(), cell(c.surface_vs_proxy).c_str(),
              cell(c.v1_ms).c_str(), cell(c.vs_v1).c_str(), c.steps_per_ray.octree,
              c.steps_per_ray.bruteforce, cell(c.steps_per_ray.cpu).c_str(), c.ns_per_step.octree,
              c.ns_per_step.bruteforce);
  std::fflush(stdout);
}

int run_bench(const BenchOptions& o) {
  std::vector<glm::ivec2> sizes;
  if (o.one_size) {
    sizes.emplace_back(o.width, o.height);
  } else {
    for (const std::string& text : o.sizes) {
      auto size = cli::parse_size(text);
      if (!size) {
        log_error("rubble bench render: --sizes: ", size.error().message);
        return 1;
      }
      sizes.push_back(size.value());
    }
  }
  auto context = render::GlContext::create({.width = sizes[0].x, .height = sizes[0].y, .headless = true});
  if (!context) {
    log_error("rubble bench render: ", context.error().message);
    return 1;
  }
  auto caster = render::RayCaster::create();
  if (!caster) return 1;
  // After the GL context (SDL's own handlers come with it): Ctrl-C stops at the next case.
  cli::install_interrupt_handlers();
  const render::TimingMethod method = render::timing_method_for(*context.value());
  auto cases = make_cases(o);
  if (!cases) {
    log_error("rubble bench render: ", cases.error().message);
    return 1;
  }
  RenderBenchResult result;
  result.renderer = context.value()->renderer();
  result.gl_version = context.value()->version();
  result.timing_method = render::timing_method_name(method);
  result.cpu_timing_method = "wall time of the multi-threaded CPU ray caster";
  result.width = sizes[0].x;
  result.height = sizes[0].y;
  result.sizes = sizes;
  result.frames = o.frames;
  print_header(result);
  for (const std::string& name : o.only)
    if (std::none_of(cases->begin(), cases->end(), [&](const BenchCase& bc) { return bc.name == name; })) {
      log_error("rubble bench render: --cases: no case named '", name, "'");
      return 1;
    }
  for (const BenchCase& bc : cases.value()) {
    if (!o.only.empty() && std::find(o.only.begin(), o.only.end(), bc.name) == o.only.end()) continue;
    for (glm::ivec2 size : sizes) {
      if (cli::interrupted()) break;
      auto r = run_case(bc, o, size, caster.value(), method);
      if (!r) {
        log_error("rubble bench render: ", bc.name, ": ", r.error().message);
        return 1;
      }
      result.cases.push_back(std::move(r.value()));
      print_case(result.cases.back());
    }
  }
  result.interrupted = cli::interrupted();
  if (result.interrupted)
    std::printf("rubble bench render: interrupted by signal %d; keeping the %zu cases drawn\n", cli::interrupt_signal(),
                result.cases.size());
  if (!o.json_path.empty()) {
    if (auto ok = runtime::write_json_file(o.json_path, to_json(result)); !ok) {
      log_error("rubble bench render: ", ok.error().message);
      return 1;
    }
    std::printf("wrote %s\n", o.json_path.c_str());
  }
  return result.interrupted ? cli::interrupted_exit_code() : 0;
}

}  // namespace

void register_bench_render_command(CLI::App& bench) {
  auto opt = std::make_shared<BenchOptions>();
  CLI::App* cmd = bench.add_subcommand("render", "Octree vs brute-force vs CPU ray casting on fixed camera paths");
  cmd->add_option("--json", opt->json_path, "write the results as JSON here");
  cmd->add_option("--images", opt->images_dir, "write each case's first-frame images here");
  auto* width = cmd->add_option("--width", opt->width, "image width (one size instead of --sizes)")->check(CLI::Range(16, 4096));
  auto* height = cmd->add_option("--height", opt->height, "image height (one size instead of --sizes)")->check(CLI::Range(16, 4096));
  cmd->add_option("--sizes", opt->sizes, "image sizes WxH, each case drawn at each")
      ->delimiter(',')
      ->capture_default_str()
      ->excludes(width)
      ->excludes(height);
  cmd->add_option("--frames", opt->frames, "camera positions per case")->check(CLI::Range(1, 1000))->capture_default_str();
  cmd->add_flag("--no-cpu", opt->skip_cpu, "skip the CPU ray caster");
  cmd->add_option("--cases", opt->only, "only these cases (names as in the table), comma-separated")->delimiter(',');
  cli::add_data_option(cmd, opt->data_dir);
  cmd->callback([opt, width, height] {
    opt->one_size = width->count() > 0 || height->count() > 0;
    cli::exit_code() = run_bench(*opt);
  });
}

}  // namespace rubble::bench
