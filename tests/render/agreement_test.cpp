// The octree ray caster, the brute-force marcher and the CPU ray caster draw the same picture
// (within the golden tolerance), and the octree takes fewer steps where there is empty space.

#include <algorithm>
#include <array>
#include <cstdio>
#include <string>
#include <utility>

#include <glm/matrix.hpp>
#include <glm/vector_relational.hpp>
#include <gtest/gtest.h>

#include "render_support.hpp"
#include "rubble/octree/alpha_lut.hpp"
#include "rubble/octree/full_build.hpp"
#include "rubble/render/cpu_ray_caster.hpp"
#include "rubble/render/render_octree.hpp"
#include "rubble/voxel/raw_io.hpp"
#include "rubble/voxel/vox_io.hpp"
#include "test_support.hpp"

namespace rubble::test {
namespace {

using render::RenderMode;
using render::RenderSettings;
using render::Traversal;

RenderSettings settings(RenderMode mode, Traversal t) {
  RenderSettings s;
  s.mode = mode;
  s.traversal = t;
  return s;
}

void expect_solid_agreement(const voxel::MaterialVolume& m, const char* name) {
  const auto vol = render::GpuVolume::from_material(m);
  const auto tree = solid_octree(m);
  const render::GpuOctree gpu_tree(tree);
  const glm::ivec3 dims = m.indices.dims();
  for (glm::vec3 rotation : {glm::vec3(0.0f), glm::vec3(45.0f, 45.0f, 0.0f)}) {
    const glm::mat4 model = render::object_model(dims, glm::vec3(1), rotation);
    const auto camera = orbit_camera(dims, 35.0f, 20.0f, 2.0f);
    const auto brute = render_gpu(vol, nullptr, {model}, camera, settings(RenderMode::Solid, Traversal::BruteForce));
    const auto oct = render_gpu(vol, &gpu_tree, {model}, camera, settings(RenderMode::Solid, Traversal::Octree));
    const double gpu_rmse = render::compare_images(brute.image, oct.image).rmse;
    EXPECT_LE(gpu_rmse, kGoldenRmse) << name << ": octree vs brute force";
    EXPECT_LT(oct.steps.mean, brute.steps.mean) << name << ": octree should skip empty space";
    const render::CpuRenderObject cpu_object{&m, &tree, model};
    render::StepStats cpu_steps;
    const auto cpu = render::cpu_render_solid(camera, kWidth, kHeight, {&cpu_object, 1},
                                              settings(RenderMode::Solid, Traversal::Octree), 2, &cpu_steps);
    const double cpu_rmse = render::compare_images(oct.image, cpu).rmse;
    EXPECT_LE(cpu_rmse, kGoldenRmse) << name << ": CPU vs GPU octree";
    std::printf("%s rot %.0f: octree vs brute RMSE %.3f, CPU vs GPU RMSE %.3f, steps/ray brute %.2f octree %.2f cpu %.2f\n",
                name, rotation.x, gpu_rmse, cpu_rmse, brute.steps.mean, oct.steps.mean, cpu_steps.mean);
  }
}

TEST(Agreement, SolidSphere) {
  gl();
  expect_solid_agreement(make_sphere(32, 13.0f), "sphere32");
}

TEST(Agreement, SolidTestdataModels) {
  gl();
  for (const char* name : {"deer.vox", "chr_knight.vox"}) {
    auto file = voxel::load_vox(testdata_dir() / "vox" / name);
    ASSERT_TRUE(file.ok()) << file.error().message;
    expect_solid_agreement(file->material(0, name), name);
  }
}

// Surface boxes of a ball in a power-of-two and in an odd-sized volume: each kept box has a hull
// face, and from six directions the surface caster draws the brute-force picture. (A box whose
// cells across every face are occupied is dropped: a ray from outside reaches it only through
// those cells, entering through a hull face, and walks on from there.)
TEST(Agreement, SurfaceBoxesOfABallDrawItFromEverySide) {
  gl();
  for (glm::ivec3 dims : {glm::ivec3(64), glm::ivec3(50, 37, 61)}) {
    const voxel::MaterialVolume m = make_material(dims, [&](int x, int y, int z) {
      const glm::vec3 q = (glm::vec3(x, y, z) + 0.5f - 0.5f * glm::vec3(dims)) / (0.45f * glm::vec3(dims));
      return glm::dot(q, q) < 1.0f;
    });
    const auto vol = render::GpuVolume::from_material(m);
    const render::GpuOctree gpu_tree(solid_octree(m));
    const auto& boxes = gpu_tree.surface_boxes();
    ASSERT_FALSE(boxes.empty());
    for (const render::SurfaceBox& b : boxes) EXPECT_NE(b.faces, 0u);
    const glm::mat4 model = render::object_model(dims, glm::vec3(1));
    for (glm::vec2 view : {glm::vec2(0, 0), glm::vec2(90, 0), glm::vec2(180, 0), glm::vec2(270, 0), glm::vec2(30, 80),
                           glm::vec2(200, -80)}) {
      const auto camera = orbit_camera(dims, view.x, view.y, 2.2f);
      RenderSettings s = settings(RenderMode::Solid, Traversal::Octree);
      s.surface_boxes = true;
      const auto surface = render_gpu(vol, &gpu_tree, {model}, camera, s);
      const auto brute = render_gpu(vol, nullptr, {model}, camera, settings(RenderMode::Solid, Traversal::BruteForce));
      EXPECT_LE(render::compare_images(surface.image, brute.image).rmse, 0.5)
          << dims.x << "x" << dims.y << "x" << dims.z << " from " << view.x << ", " << view.y;
      EXPECT_GT(covered_pixels(surface.image, s), 1000u);
    }
  }
}

// Rays that start at the surface (RenderSettings::surface_boxes): the same picture as the
// proxy-box caster and as brute force, for rotated objects whose boxes overlap and for a
// camera close enough that an object falls back to its proxy box; the box variant is built.
TEST(Agreement, SurfaceBoxesMatchProxyBoxesAndBruteForce) {
  gl();
  auto file = voxel::load_vox(testdata_dir() / "vox" / "chr_knight.vox");
  ASSERT_TRUE(file.ok()) << file.error().message;
  const voxel::MaterialVolume m = file->material(0, "chr_knight.vox");
  const auto vol = render::GpuVolume::from_material(m);
  const render::GpuOctree gpu_tree(solid_octree(m));
  ASSERT_FALSE(gpu_tree.surface_boxes().empty());
  const glm::ivec3 dims = m.indices.dims();
  const std::vector<glm::mat4> models = {
      render::object_model(dims, glm::vec3(1), glm::vec3(0.0f)),
      render::object_model(dims, glm::vec3(1), glm::vec3(30.0f, 60.0f, 0.0f), glm::vec3(6.0f, 2.0f, -4.0f)),
      render::object_model(dims, glm::vec3(1), glm::vec3(0.0f, 135.0f, 20.0f), glm::vec3(-7.0f, -3.0f, 5.0f))};
  for (float distance : {2.5f, 0.6f}) {
    const auto camera = orbit_camera(dims, 35.0f, 20.0f, distance);
    RenderSettings s = settings(RenderMode::Solid, Traversal::Octree);
    s.surface_boxes = true;
    const auto boxes = render_gpu(vol, &gpu_tree, models, camera, s);
    s.surface_boxes = false;
    const auto proxy = render_gpu(vol, &gpu_tree, models, camera, s);
    const auto brute = render_gpu(vol, nullptr, models, camera, settings(RenderMode::Solid, Traversal::BruteForce));
    const double vs_proxy = render::compare_images(boxes.image, proxy.image).rmse;
    const double vs_brute = render::compare_images(boxes.image, brute.image).rmse;
    EXPECT_LE(vs_proxy, 0.5) << "distance " << distance;
    // At 0.6 radii the eye is inside the first knight's volume box but outside the box of its
    // occupied cells, which the proxy-box caster casts in (GpuOctree::occupied_min/max).
    EXPECT_LE(render::compare_images(proxy.image, brute.image).rmse, 0.5) << "distance " << distance;
    EXPECT_LE(vs_brute, 0.5) << "distance " << distance;
    EXPECT_GT(covered_pixels(boxes.image, s), 1000u);
    std::printf("distance %.1f radii: surface boxes vs proxy RMSE %.4f, vs brute %.4f; steps/ray boxes %.2f proxy %.2f\n",
                distance, vs_proxy, vs_brute, boxes.steps.mean, proxy.steps.mean);
  }
  const auto names = caster().program_names();
  EXPECT_NE(std::find(names.begin(), names.end(), "solid/octree+boxes+steps"), names.end());
}

// While only coarse levels are published, each node is drawn as a block: every pixel the full
// tree covers is covered by the coarse blocks that contain its voxels.
TEST(Agreement, CoarseLevelsCoverWhatFineLevelsCover) {
  gl();
  const auto m = make_sphere(32, 13.0f);
  const auto vol = render::GpuVolume::from_material(m);
  const auto tree = solid_octree(m);
  const render::GpuOctree gpu_tree(tree);
  const glm::mat4 model = render::object_model(m.indices.dims(), glm::vec3(1), {20.0f, 30.0f, 0.0f});
  const auto camera = orbit_camera(m.indices.dims(), 35.0f, 20.0f);
  RenderSettings s = settings(RenderMode::Solid, Traversal::Octree);
  const auto fine = render_gpu(vol, &gpu_tree, {model}, camera, s);
  for (int level = 1; level < tree.max_level; ++level) {
    s.draw_level = level;
    const auto coarse = render_gpu(vol, &gpu_tree, {model}, camera, s);
    int lost = 0;
    for (int y = 0; y < kHeight; ++y)
      for (int x = 0; x < kWidth; ++x) {
        render::Image a = render::Image::filled(1, 1, 0, 0, 0), b = a;
        std::copy_n(fine.image.pixel(x, y), 4, a.pixel(0, 0));
        std::copy_n(coarse.image.pixel(x, y), 4, b.pixel(0, 0));
        if (covered_pixels(a, s) == 1 && covered_pixels(b, s) == 0) ++lost;
      }
    EXPECT_EQ(lost, 0) << "level " << level;
    EXPECT_GE(covered_pixels(coarse.image, s), covered_pixels(fine.image, s));
    // A tree built (or published) only to this level draws the same blocks.
    const render::GpuOctree shallow(octree::build_octree(m.indices, octree::AlphaLut::solid8(), {.depth = level}));
    RenderSettings deepest = s;
    deepest.draw_level = 1 << 20;
    const auto published = render_gpu(vol, &shallow, {model}, camera, deepest);
    EXPECT_EQ(render::compare_images(published.image, coarse.image).rmse, 0.0) << "level " << level;
    if (level == 2) expect_matches_golden("solid_sphere_level2", coarse.image);
  }
}

voxel::Volume8 shell_field(int n) {
  // A blob centred in its box (symmetric in the eight octants); the corners are empty.
  auto v = voxel::Volume8::create(glm::ivec3(n)).value();
  const glm::vec3 c(0.5f * float(n));
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        const float d = glm::length(glm::vec3(x, y, z) + 0.5f - c) / (0.3f * float(n));
        v.set(x, y, z, static_cast<std::uint8_t>(255.0f * std::max(0.0f, 1.0f - d)));
      }
  return v;
}

// shell_field(n) as the volume and iso casters draw it: its volume and each mode's octree.
struct Shell {
  Shell(int n, float iso_value)
      : field(shell_field(n)),
        scalar(field),
        volume(render::GpuVolume::from_scalar(scalar, tf)),
        alpha_tree(render::build_scalar_octree(scalar, RenderMode::Volume, tf, 0.0f)),
        iso_tree(render::build_scalar_octree(scalar, RenderMode::Isosurface, tf, iso_value)),
        iso(iso_value) {}
  voxel::TransferFunction tf = voxel::TransferFunction::ramp();
  voxel::Volume8 field;
  voxel::ScalarVolume scalar;
  render::GpuVolume volume;
  render::GpuOctree alpha_tree, iso_tree;
  float iso;
};

TEST(Agreement, VolumeAndIsoOctreeMatchBruteForce) {
  gl();
  const auto field = shell_field(48);
  const auto tf = voxel::TransferFunction::from_points({{0.0f, {0, 0, 0, 0}},
                                                        {50.0f, {0.2f, 0.4f, 0.9f, 0.0f}},
                                                        {150.0f, {0.9f, 0.7f, 0.3f, 0.2f}},
                                                        {255.0f, {1, 1, 1, 0.8f}}})
                      .value();
  const voxel::ScalarVolume scalar = field;
  const auto vol = render::GpuVolume::from_scalar(scalar, tf);
  const glm::mat4 model = render::object_model(field.dims(), glm::vec3(1), {10.0f, 25.0f, 0.0f});
  const auto camera = orbit_camera(field.dims(), 30.0f, 20.0f);
  // Volume mode skips cells whose alpha is 0; iso mode cells whose values are all below it.
  const std::uint8_t iso = 120;
  const render::GpuOctree alpha_tree(render::build_scalar_octree(scalar, RenderMode::Volume, tf, 0.0f));
  const render::GpuOctree iso_tree(render::build_scalar_octree(scalar, RenderMode::Isosurface, tf, float(iso) / 255.0f));
  for (const ModeSteps& steps : expect_scalar_agreement(vol, alpha_tree, iso_tree, model, camera, float(iso) / 255.0f, "blob"))
    EXPECT_LT(steps.octree, steps.brute) << "the octree should skip empty space";
}

// The scalar casters take their samples from the one before the box of the occupied cells to
// the one just past it, at the marcher's positions: with the eye inside the volume's box but
// outside the occupied box, and inside both, the pictures are the marcher's.
TEST(Agreement, ScalarCastersWithTheEyeBetweenTheVolumeAndTheOccupiedBox) {
  gl();
  const Shell shell(48, 120.0f / 255.0f);
  const glm::vec3 dims(shell.field.dims());
  const glm::mat4 model = render::object_model(shell.field.dims(), glm::vec3(1));
  for (const float distance : {0.5f, 0.15f}) {
    for (const glm::vec2 view : {glm::vec2(0.0f, 0.0f), glm::vec2(30.0f, 20.0f)}) {
      const auto camera = orbit_camera(shell.field.dims(), view.x, view.y, distance);
      const glm::vec3 eye = glm::vec3(glm::inverse(model) * glm::vec4(camera.eye, 1.0f));
      ASSERT_TRUE(glm::all(glm::greaterThan(eye, glm::vec3(0.0f))) &&
                  glm::all(glm::lessThan(eye, dims)))
          << "the eye should be inside the volume's box";
      for (const render::GpuOctree* tree : {&shell.alpha_tree, &shell.iso_tree}) {
        const bool in_occupied = glm::all(glm::greaterThanEqual(eye, glm::vec3(tree->occupied_min()))) &&
                                 glm::all(glm::lessThan(eye, glm::vec3(tree->occupied_max())));
        EXPECT_EQ(in_occupied, distance < 0.3f) << "distance " << distance << ": eye " << eye.x << ", " << eye.y << ", "
                                                << eye.z << " against the occupied box";
      }
      expect_scalar_agreement(shell.volume, shell.alpha_tree, shell.iso_tree, model, camera, shell.iso,
                              "eye " + std::to_string(distance) + " radii out");
    }
  }
}

// Round objects get the casters that clip rays to the occupied cells' diagonal slabs
// (GpuOctree::diagonal_slabs): rays outside them are discarded and the others start where
// they enter them. With the eye far out, and inside the occupied box but outside a slab (in a
// corner the slabs cut off), the pictures are brute force's in every mode. The ball of 2-voxel
// blocks fills its drawn cells (2-voxel cells) to their corners, so its slabs touch voxels:
// there a slab cut even a quarter voxel too tight loses pixels.
TEST(Agreement, RaysClippedToTheDiagonalSlabsDrawWhatBruteForceDraws) {
  gl();
  const auto ball = make_sphere(40, 16.0f);
  const auto vol = render::GpuVolume::from_material(ball);
  const render::GpuOctree tree(solid_octree(ball));
  const auto blocks = make_material(glm::ivec3(40), [](int x, int y, int z) {
    return glm::length(glm::vec3((glm::ivec3(x, y, z) >> 1) * 2) + 1.0f - 20.0f) < 15.0f;
  });
  const auto block_vol = render::GpuVolume::from_material(blocks);
  const render::GpuOctree block_tree(solid_octree(blocks));
  const Shell shell(48, 120.0f / 255.0f);
  for (const render::GpuOctree* t : {&tree, &block_tree, &shell.alpha_tree, &shell.iso_tree})
    ASSERT_TRUE(t->diagonal_slabs_pay()) << "balls and a shell should get the diagonal slabs";
  // Where the eye is against tree `t`: inside its occupied box, and outside one of its slabs.
  auto where = [](const render::GpuOctree& t, glm::vec3 eye) {
    const bool in_box = glm::all(glm::greaterThan(eye, glm::vec3(t.occupied_min()))) &&
                        glm::all(glm::lessThan(eye, glm::vec3(t.occupied_max())));
    bool off_slab = false;
    for (std::size_t i = 0; i < t.diagonal_slabs().size(); ++i) {
      const float d = glm::dot(glm::vec3(render::GpuOctree::kDiagonals[i]), eye);
      off_slab = off_slab || d < float(t.diagonal_slabs()[i].x) || d > float(t.diagonal_slabs()[i].y);
    }
    return std::make_pair(in_box, off_slab);
  };
  // The eye far out, then in a corner of the tree's occupied box: 1.35 times the box's half
  // side from its centre, on a diagonal (a round object's slabs are about one half side out).
  auto distances = [](const render::GpuOctree& t, glm::ivec3 dims) {
    const float half_side = 0.5f * float(t.occupied_max().x - t.occupied_min().x);
    return std::array<float, 2>{2.2f, 1.35f * half_side / (0.5f * glm::length(glm::vec3(dims)))};
  };
  for (const glm::vec2 view : {glm::vec2(45.0f, 35.0f), glm::vec2(-135.0f, -35.0f)}) {
    for (const render::GpuOctree* t : {&tree, &block_tree, &shell.alpha_tree, &shell.iso_tree}) {
      const bool solid = t == &tree || t == &block_tree;
      const glm::ivec3 dims = solid ? ball.indices.dims() : shell.field.dims();
      const glm::mat4 model = render::object_model(dims, glm::vec3(1));
      for (const float distance : distances(*t, dims)) {
        const bool far = distance > 2.0f;
        const auto camera = orbit_camera(dims, view.x, view.y, distance);
        const glm::vec3 eye = glm::vec3(glm::inverse(model) * glm::vec4(camera.eye, 1.0f));
        const std::string what = std::string(t == &tree ? "ball" : t == &block_tree ? "ball of blocks"
                                             : t == &shell.alpha_tree ? "shell (volume)" : "shell (iso)") +
                                 ", eye " + std::to_string(distance) + " radii out, view " + std::to_string(view.x);
        const auto [in_box, off_slab] = where(*t, eye);
        ASSERT_TRUE(off_slab && in_box != far) << what << ": the eye should be " << (far ? "outside" : "inside")
                                               << " the occupied box and outside a slab";
        if (!solid) {
          expect_scalar_agreement(shell.volume, shell.alpha_tree, shell.iso_tree, model, camera, shell.iso, what);
          continue;
        }
        const render::GpuVolume& solid_vol = t == &tree ? vol : block_vol;
        const auto brute = render_gpu(solid_vol, nullptr, {model}, camera, settings(RenderMode::Solid, Traversal::BruteForce));
        const auto oct = render_gpu(solid_vol, t, {model}, camera, settings(RenderMode::Solid, Traversal::Octree));
        EXPECT_GT(covered_pixels(oct.image, settings(RenderMode::Solid, Traversal::Octree)), 500u) << what;
        EXPECT_EQ(render::compare_images(brute.image, oct.image).rmse, 0.0) << what;
      }
    }
  }
  const std::vector<std::string> names = caster().program_names();
  for (const char* variant : {"solid/octree+slabs", "volume/octree+slabs", "iso/octree+slabs"})
    EXPECT_TRUE(std::any_of(names.begin(), names.end(), [&](const std::string& n) { return n.starts_with(variant); }))
        << variant << " was not drawn";
}

// Steps are counted only when asked (RenderSettings::count_steps): the variant that counts
// none draws the same picture, in every mode and traversal, and leaves the step image empty.
TEST(Agreement, StepsAreCountedOnlyWhenAsked) {
  gl();
  const auto ball = make_sphere(24, 10.0f);
  const auto vol = render::GpuVolume::from_material(ball);
  const render::GpuOctree tree(solid_octree(ball));
  const Shell shell(32, 0.5f);
  for (RenderMode mode : {RenderMode::Solid, RenderMode::Volume, RenderMode::Isosurface}) {
    for (Traversal t : {Traversal::BruteForce, Traversal::Octree}) {
      const bool solid = mode == RenderMode::Solid;
      const render::GpuVolume& v = solid ? vol : shell.volume;
      const render::GpuOctree* o = solid ? &tree : mode == RenderMode::Volume ? &shell.alpha_tree : &shell.iso_tree;
      const glm::ivec3 dims = solid ? ball.indices.dims() : shell.field.dims();
      const render::RenderObject object{&v, o, render::object_model(dims, glm::vec3(1), {20.0f, 30.0f, 0.0f})};
      const auto camera = orbit_camera(dims, 35.0f, 20.0f);
      RenderSettings s = settings(mode, t);
      render::RenderTarget target(kWidth, kHeight);
      s.count_steps = true;
      ASSERT_TRUE(caster().render(target, camera, {&object, 1}, s).ok());
      const render::Image counted = target.read_color();
      const render::StepStats steps = target.step_stats(static_cast<std::uint32_t>(s.max_steps));
      s.count_steps = false;
      ASSERT_TRUE(caster().render(target, camera, {&object, 1}, s).ok());
      const std::string what = std::string(render::render_mode_name(mode)) + "/" + render::traversal_name(t);
      // Every pixel drawn took at least one step (rays that miss the object's occupied cells
      // are discarded before they step, so the count is that of the pixels drawn, about).
      const std::size_t drawn = covered_pixels(counted, s);
      EXPECT_GT(drawn, 300u) << what << ": the object is in the picture";
      EXPECT_GE(steps.rays, drawn) << what << ": the counting variant counts";
      EXPECT_EQ(target.step_stats(static_cast<std::uint32_t>(s.max_steps)).rays, 0u) << what << ": counted no steps";
      EXPECT_EQ(render::compare_images(counted, target.read_color()).rmse, 0.0) << what;
    }
  }
}

// The CPU caster against brute force where its rays are hardest: the eye on the bounding sphere
// (an orbit camera whose near plane is 1e-3), inside the box, and rays along the faces (eye level
// with the box's middle, looking down an axis), in every mode. Before issue 30 the CPU caster
// unprojected its rays through the inverse view-projection and drew the brain 16.7 RMSE off
// at the bounding sphere; its samples after a skip were shifted from the marcher's.
TEST(Agreement, CpuCasterMatchesBruteForceCloseInsideAndGrazing) {
  gl();
  const Shell shell(48, 120.0f / 255.0f);
  const octree::Octree alpha_tree = render::build_scalar_octree(shell.scalar, RenderMode::Volume, shell.tf, 0.0f);
  const octree::Octree iso_tree = render::build_scalar_octree(shell.scalar, RenderMode::Isosurface, shell.tf, shell.iso);
  const voxel::MaterialVolume ball = make_sphere(40, 17.0f);
  const auto ball_volume = render::GpuVolume::from_material(ball);
  const octree::Octree ball_tree = solid_octree(ball);
  const auto brain_path = testdata_dir() / "raw" / "mni152_gm_197x233x189_u8.raw.gz";
  auto brain_format = voxel::resolve_raw_format(brain_path);
  ASSERT_TRUE(brain_format.ok()) << brain_format.error().message;
  auto brain = voxel::load_raw(brain_path, brain_format.value());
  ASSERT_TRUE(brain.ok()) << brain.error().message;
  const voxel::TransferFunction brain_tf = voxel::TransferFunction::ramp();
  const auto brain_volume = render::GpuVolume::from_scalar(brain.value(), brain_tf);
  const glm::ivec3 brain_dims = voxel::dims_of(brain.value());
  const glm::mat4 brain_model = render::object_model(brain_dims, glm::vec3(1));
  const octree::Octree brain_tree = render::build_scalar_octree(brain.value(), RenderMode::Volume, brain_tf, 0.0f);
  const render::CpuScalarObject brain_object{&brain.value(), &brain_tf, &brain_tree, brain_model};
  const RenderSettings brain_settings = settings(RenderMode::Volume, Traversal::BruteForce);
  struct View {
    float azimuth, elevation, distance;
    const char* what;
  };
  for (const View& v : {View{30.0f, 20.0f, 2.2f, "far"}, View{10.0f, -5.0f, 1.0f, "on the bounding sphere"},
                        View{30.0f, 20.0f, 0.5f, "inside the box"}, View{30.0f, 20.0f, 0.15f, "near the middle"},
                        View{0.0f, 0.0f, 1.2f, "grazing the faces"}, View{90.0f, 0.0f, 0.8f, "grazing, inside"}}) {
    const std::string what = v.what;
    {
      const glm::mat4 model = render::object_model(shell.field.dims(), glm::vec3(1));
      const auto camera = orbit_camera(shell.field.dims(), v.azimuth, v.elevation, v.distance);
      for (RenderMode mode : {RenderMode::Volume, RenderMode::Isosurface}) {
        RenderSettings s = settings(mode, Traversal::BruteForce);
        s.iso_value = shell.iso;
        const auto brute = render_gpu(shell.volume, nullptr, {model}, camera, s);
        const render::CpuScalarObject object{&shell.scalar, &shell.tf,
                                             mode == RenderMode::Volume ? &alpha_tree : &iso_tree, model};
        const auto cpu = render::cpu_render_scalar(camera, kWidth, kHeight, {&object, 1}, s);
        const auto d = render::compare_images(brute.image, cpu);
        std::printf("%-24s %-6s: CPU vs brute force RMSE %.3f, max %d, pixels off %.5f\n", v.what,
                    render::render_mode_name(mode), d.rmse, d.max_channel_diff, d.differing_fraction);
        // llvmpipe filters textures with coarse weights (its brute-force pictures are grainy where
        // the CPU's are smooth): shading differs by a few levels, and an iso ray that grazes the
        // surface may cross the value in one and not the other, on the silhouette only (seen:
        // at most 0.65 % of the pixels, the inside view's whole rim).
        if (mode == RenderMode::Volume) EXPECT_LE(d.rmse, 1.0) << what << " volume";
        else EXPECT_LE(d.differing_fraction, 0.01) << what << " iso";
      }
    }
    const glm::mat4 model = render::object_model(ball.indices.dims(), glm::vec3(1));
    const auto camera = orbit_camera(ball.indices.dims(), v.azimuth, v.elevation, v.distance);
    if (v.distance == 1.0f) {
      // The case that was reported: the brain in volume mode from its bounding sphere.
      const auto d = render::compare_images(
          render_gpu(brain_volume, nullptr, {brain_model}, orbit_camera(brain_dims, v.azimuth, v.elevation, v.distance), brain_settings).image,
          render::cpu_render_scalar(orbit_camera(brain_dims, v.azimuth, v.elevation, v.distance), kWidth, kHeight,
                                    {&brain_object, 1}, brain_settings));
      std::printf("%-24s brain volume: CPU vs brute force RMSE %.3f\n", v.what, d.rmse);
      EXPECT_LE(d.rmse, 1.0) << what << " brain volume";
    }
    const auto brute = render_gpu(ball_volume, nullptr, {model}, camera, settings(RenderMode::Solid, Traversal::BruteForce));
    const render::CpuRenderObject object{&ball, &ball_tree, model};
    const auto cpu = render::cpu_render_solid(camera, kWidth, kHeight, {&object, 1}, settings(RenderMode::Solid, Traversal::BruteForce));
    const auto d = render::compare_images(brute.image, cpu);
    std::printf("%-24s solid : CPU vs brute force RMSE %.3f, pixels off %.5f\n", v.what, d.rmse, d.differing_fraction);
    EXPECT_LE(d.differing_fraction, 0.0005) << what << " solid";
  }
}

}  // namespace
}  // namespace rubble::test
