#include "render_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "rubble/octree/alpha_lut.hpp"
#include "rubble/octree/full_build.hpp"
#include "test_support.hpp"

namespace rubble::test {

render::GlContext& gl() {
  static std::unique_ptr<render::GlContext> context = [] {
    auto c = render::GlContext::create({.width = kWidth, .height = kHeight, .headless = true});
    if (!c) {
      ADD_FAILURE() << c.error().message;
      std::abort();
    }
    return std::move(c).value();
  }();
  return *context;
}

render::RayCaster& caster() {
  gl();
  static render::RayCaster rc = [] {
    auto c = render::RayCaster::create();
    if (!c) std::abort();
    return std::move(c).value();
  }();
  return rc;
}

voxel::MaterialVolume make_material(glm::ivec3 dims, const std::function<bool(int, int, int)>& inside,
                                    const std::function<int(int, int, int)>& colour) {
  voxel::MaterialVolume m;
  m.indices = voxel::Volume8::create(dims).value();
  m.palette.colours[1] = {220, 60, 50, 255};
  m.palette.colours[2] = {60, 200, 80, 255};
  m.palette.colours[3] = {60, 90, 230, 255};
  m.palette.colours[4] = {230, 210, 60, 255};
  m.palette.colours[5] = {200, 80, 210, 255};
  m.palette.colours[6] = {70, 210, 210, 255};
  m.palette.colours[7] = {240, 240, 240, 255};
  m.palette.colours[8] = {240, 140, 40, 255};
  for (int z = 0; z < dims.z; ++z)
    for (int y = 0; y < dims.y; ++y)
      for (int x = 0; x < dims.x; ++x)
        if (inside(x, y, z))
          m.indices.set(x, y, z, static_cast<std::uint8_t>(colour ? colour(x, y, z) : 1));
  return m;
}

voxel::MaterialVolume make_sphere(int n, float r) {
  // Centred in its cube: symmetric in the eight octants (the study's rule would make it one
  // full root node; the exact octree must not).
  const float c = 0.5f * float(n);
  return make_material(
      glm::ivec3(n),
      [=](int x, int y, int z) {
        const float dx = float(x) + 0.5f - c, dy = float(y) + 0.5f - c, dz = float(z) + 0.5f - c;
        return dx * dx + dy * dy + dz * dz <= r * r;
      },
      [=](int x, int y, int z) {
        return 1 + (x * 2 >= n ? 1 : 0) + (y * 2 >= n ? 2 : 0) + (z * 2 >= n ? 4 : 0);
      });
}

octree::Octree solid_octree(const voxel::MaterialVolume& m) {
  return octree::build_octree(m.indices, octree::AlphaLut::solid8(), {});
}

GpuRender render_gpu(const render::GpuVolume& volume, const render::GpuOctree* tree,
                     const std::vector<glm::mat4>& models, const render::Camera& camera,
                     const render::RenderSettings& settings, int width, int height) {
  render::RenderTarget target(width, height);
  std::vector<render::RenderObject> objects;
  for (const glm::mat4& m : models) objects.push_back({&volume, tree, m});
  render::RenderSettings counted = settings;  // the tests read every render's steps
  counted.count_steps = true;
  auto ok = caster().render(target, camera, objects, counted);
  EXPECT_TRUE(ok.ok()) << (ok ? "" : ok.error().message);
  return {target.read_color(), target.step_stats(static_cast<std::uint32_t>(settings.max_steps))};
}

render::Camera orbit_camera(glm::ivec3 dims, float azimuth, float elevation, float distance_in_radii) {
  const float radius = 0.5f * glm::length(glm::vec3(dims));
  return render::Camera::orbit(glm::vec3(0.0f), radius, azimuth, elevation, distance_in_radii * radius);
}

void expect_matches_golden(const std::string& name, const render::Image& image) {
  const std::filesystem::path golden = std::filesystem::path(RUBBLE_GOLDEN_DIR) / (name + ".png");
  const std::filesystem::path out = std::filesystem::current_path() / "render-output" / (name + ".png");
  ASSERT_TRUE(render::write_png(out, image).ok());
  if (const char* update = std::getenv("RUBBLE_UPDATE_GOLDENS"); update != nullptr && std::string(update) == "1") {
    ASSERT_TRUE(render::write_png(golden, image).ok());
    return;
  }
  auto expected = render::read_png(golden);
  ASSERT_TRUE(expected.ok()) << expected.error().message
                             << " (run with RUBBLE_UPDATE_GOLDENS=1 to create it; this render is " << out << ")";
  ASSERT_EQ(expected->width, image.width);
  ASSERT_EQ(expected->height, image.height);
  const render::ImageDifference d = render::compare_images(expected.value(), image);
  EXPECT_LE(d.rmse, kGoldenRmse) << name << ": RMSE " << d.rmse << " against " << golden << ", render in " << out;
}

std::array<ModeSteps, 2> expect_scalar_agreement(const render::GpuVolume& volume, const render::GpuOctree& alpha_tree,
                                                 const render::GpuOctree& iso_tree, const glm::mat4& model,
                                                 const render::Camera& camera, float iso_value, const std::string& what) {
  std::array<ModeSteps, 2> out;
  int i = 0;
  for (render::RenderMode mode : {render::RenderMode::Volume, render::RenderMode::Isosurface}) {
    render::RenderSettings s;
    s.mode = mode;
    s.traversal = render::Traversal::BruteForce;
    s.iso_value = iso_value;
    const auto brute = render_gpu(volume, nullptr, {model}, camera, s);
    s.traversal = render::Traversal::Octree;
    const auto oct = render_gpu(volume, mode == render::RenderMode::Volume ? &alpha_tree : &iso_tree, {model}, camera, s);
    const double rmse = render::compare_images(brute.image, oct.image).rmse;
    EXPECT_LE(rmse, kGoldenRmse) << what << " " << render::render_mode_name(mode);
    EXPECT_EQ(oct.steps.capped, 0u) << what << " " << render::render_mode_name(mode);
    std::printf("%-24s %-6s: octree vs brute RMSE %.3f, steps/ray brute %.2f octree %.2f\n", what.c_str(),
                render::render_mode_name(mode), rmse, brute.steps.mean, oct.steps.mean);
    out[static_cast<std::size_t>(i++)] = {brute.steps.mean, oct.steps.mean};
  }
  return out;
}

std::size_t covered_pixels(const render::Image& image, const render::RenderSettings& settings) {
  const auto bg = [&](float c) { return static_cast<int>(std::lround(c * 255.0f)); };
  std::size_t n = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* p = image.pixel(x, y);
      if (std::abs(p[0] - bg(settings.background.r)) > 1 || std::abs(p[1] - bg(settings.background.g)) > 1 ||
          std::abs(p[2] - bg(settings.background.b)) > 1)
        ++n;
    }
  return n;
}

}  // namespace rubble::test
