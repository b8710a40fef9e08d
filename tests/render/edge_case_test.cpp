// The rays that must not break: along each axis (infinite inverse direction), grazing a face
// or an edge, the camera inside the volume, a camera very far away, 1x1x1, 1x1x512, empty and
// full volumes, with both traversals. No NaN, no holes, no runaway loops.

#include <gtest/gtest.h>

#include <cmath>

#include "render_support.hpp"

namespace rubble::test {
namespace {

using render::RenderMode;
using render::RenderSettings;
using render::Traversal;

constexpr Traversal kTraversals[] = {Traversal::BruteForce, Traversal::Octree};

RenderSettings solid(Traversal t) {
  RenderSettings s;
  s.mode = RenderMode::Solid;
  s.traversal = t;
  return s;
}

// A NaN in the shader shows as black or garbage; shading never goes below ambient * albedo, and
// every test palette colour is bright, so a pixel that is covered is never near black.
void expect_sane(const GpuRender& r, const char* what) {
  int dark = 0;
  for (int y = 0; y < r.image.height; ++y)
    for (int x = 0; x < r.image.width; ++x) {
      const std::uint8_t* p = r.image.pixel(x, y);
      if (p[0] + p[1] + p[2] < 12) ++dark;
    }
  EXPECT_EQ(dark, 0) << what << ": near-black pixels (NaN?)";
  EXPECT_EQ(r.steps.capped, 0u) << what << ": rays hit the step cap";
}

struct Scene {
  voxel::MaterialVolume material;
  render::GpuVolume volume;
  octree::Octree tree;
  render::GpuOctree gpu_tree;
  explicit Scene(voxel::MaterialVolume m)
      : material(std::move(m)), volume(render::GpuVolume::from_material(material)), tree(solid_octree(material)),
        gpu_tree(tree) {}
  glm::mat4 model(glm::vec3 rotation = glm::vec3(0.0f)) const {
    return render::object_model(material.indices.dims(), glm::vec3(1), rotation);
  }
  GpuRender render(const render::Camera& camera, Traversal t, glm::vec3 rotation = glm::vec3(0.0f)) const {
    return render_gpu(volume, &gpu_tree, {model(rotation)}, camera, solid(t));
  }
};

voxel::MaterialVolume full(glm::ivec3 dims) {
  return make_material(dims, [](int, int, int) { return true; },
                       [](int x, int y, int z) { return 1 + (x / 2 + y / 2 + z / 2) % 8; });
}

TEST(EdgeRays, AlongEachAxis) {
  gl();
  const Scene scene(make_sphere(16, 7.0f));
  const glm::ivec3 dims = scene.material.indices.dims();
  const std::pair<float, float> views[] = {{0, 0}, {90, 0}, {180, 0}, {270, 0}, {0, 90}, {0, -90}};
  for (Traversal t : kTraversals)
    for (auto [az, el] : views) {
      const auto r = scene.render(orbit_camera(dims, az, el), t);
      expect_sane(r, "axis view");
      const std::uint8_t* centre = r.image.pixel(kWidth / 2, kHeight / 2);
      EXPECT_GT(centre[0] + centre[1] + centre[2], 60) << "centre ray missed, view " << az << "," << el;
      EXPECT_GT(covered_pixels(r.image, solid(t)), 1000u);
    }
}

TEST(EdgeRays, GrazingAFaceAndAnEdge) {
  gl();
  const Scene scene(full(glm::ivec3(8)));
  for (Traversal t : kTraversals) {
    render::Camera face;  // eye in the plane of the top face (y = 4), looking along -z
    face.eye = glm::vec3(0.0f, 4.0f, 30.0f);
    face.target = glm::vec3(0.0f, 4.0f, 0.0f);
    expect_sane(scene.render(face, t), "grazing a face");
    render::Camera edge;  // eye on the line of the top front edge (y = 4, z = 4), looking along -x
    edge.eye = glm::vec3(30.0f, 4.0f, 4.0f);
    edge.target = glm::vec3(0.0f, 4.0f, 4.0f);
    expect_sane(scene.render(edge, t), "grazing an edge");
  }
}

TEST(EdgeRays, CameraInsideAFullVolumeCoversEveryPixel) {
  gl();
  const Scene scene(full(glm::ivec3(32)));
  render::Camera c;
  c.eye = glm::vec3(0.3f, 0.2f, 0.1f);
  c.target = glm::vec3(10.0f, 1.0f, 2.0f);
  c.near_plane = 0.01f;
  for (Traversal t : kTraversals) {
    const auto r = scene.render(c, t);
    expect_sane(r, "inside full");
    EXPECT_EQ(covered_pixels(r.image, solid(t)), std::size_t(kWidth) * kHeight);
  }
}

TEST(EdgeRays, CameraInsideAHollowBoxSeesTheWalls) {
  gl();
  const Scene scene(make_material(glm::ivec3(24), [](int x, int y, int z) {
    auto wall = [](int v) { return v == 0 || v == 23; };
    return wall(x) || wall(y) || wall(z);
  }, [](int x, int, int z) { return 1 + (x / 4 + z / 4) % 8; }));
  for (Traversal t : kTraversals)
    for (float az : {0.0f, 100.0f, 215.0f}) {
      const auto r = scene.render(render::Camera::orbit(glm::vec3(0.0f), 20.0f, az, 10.0f, 3.0f), t);
      expect_sane(r, "inside hollow");
      EXPECT_EQ(covered_pixels(r.image, solid(t)), std::size_t(kWidth) * kHeight);
    }
}

TEST(EdgeRays, VeryFarCamera) {
  gl();
  const Scene scene(make_sphere(16, 7.0f));
  const float radius = 0.5f * glm::length(glm::vec3(16.0f));
  const float distance = 1.0e4f * radius;
  const float fov = 2.0f * std::atan(1.2f / 1.0e4f) * 57.29578f;
  const auto camera = render::Camera::orbit(glm::vec3(0.0f), radius, 30.0f, 25.0f, distance, fov);
  // The same framing from 3 radii away: nearly the same silhouette (perspective differs a little).
  const float near_fov = 2.0f * std::atan(1.2f / 3.0f) * 57.29578f;
  const auto near = render::Camera::orbit(glm::vec3(0.0f), radius, 30.0f, 25.0f, 3.0f * radius, near_fov);
  for (Traversal t : kTraversals) {
    const auto r = scene.render(camera, t);
    expect_sane(r, "far camera");
    const double far_covered = double(covered_pixels(r.image, solid(t)));
    const double near_covered = double(covered_pixels(scene.render(near, t).image, solid(t)));
    EXPECT_GT(far_covered, 1000.0);
    EXPECT_NEAR(far_covered / near_covered, 1.0, 0.15);
  }
}

TEST(EdgeRays, OneVoxelVolume) {
  gl();
  const Scene scene(full(glm::ivec3(1)));
  for (Traversal t : kTraversals) {
    const auto r = scene.render(orbit_camera(glm::ivec3(1), 30.0f, 30.0f, 3.0f), t);
    expect_sane(r, "1x1x1");
    EXPECT_GT(covered_pixels(r.image, solid(t)), 500u);
  }
}

TEST(EdgeRays, OneByOneBy512Volume) {
  gl();
  const Scene scene(make_material(glm::ivec3(1, 1, 512), [](int, int, int z) { return z % 64 != 63; },
                                  [](int, int, int z) { return 1 + (z / 64) % 8; }));
  for (Traversal t : kTraversals) {
    // Side on: the rod is thin; end on: one ray walks all 512 voxels.
    const auto side = scene.render(render::Camera::orbit(glm::vec3(0.0f), 256.0f, 90.0f, 10.0f, 40.0f), t);
    expect_sane(side, "1x1x512 side");
    EXPECT_GT(covered_pixels(side.image, solid(t)), 20u);
    const auto end = scene.render(render::Camera::orbit(glm::vec3(0.0f), 256.0f, 0.0f, 0.0f, 300.0f, 2.0f), t);
    expect_sane(end, "1x1x512 end");
    EXPECT_GT(covered_pixels(end.image, solid(t)), 0u);
  }
}

TEST(EdgeRays, EmptyVolumeDrawsNothingAndTerminates) {
  gl();
  const Scene scene(make_material(glm::ivec3(40, 20, 30), [](int, int, int) { return false; }));
  for (Traversal t : kTraversals) {
    const auto r = scene.render(orbit_camera(glm::ivec3(40, 20, 30), 30.0f, 20.0f), t);
    EXPECT_EQ(covered_pixels(r.image, solid(t)), 0u);
    EXPECT_GT(r.steps.rays, 1000u) << "the box was rasterised and its rays walked";
    EXPECT_EQ(r.steps.capped, 0u);
  }
}

// Every pixel whose ray enters a full volume's box is covered: no holes along cell borders.
TEST(EdgeRays, FullVolumeCoversEveryPixelOfItsBox) {
  gl();
  const Scene scene(full(glm::ivec3(13, 7, 9)));
  const glm::vec3 rotation(30.0f, 50.0f, 10.0f);
  const glm::mat4 inv = glm::inverse(scene.model(rotation));
  const auto camera = orbit_camera(glm::ivec3(13, 7, 9), 20.0f, 30.0f);
  // Which pixel centres' rays enter the box, by a slab test on the CPU.
  std::vector<char> inside(std::size_t(kWidth) * kHeight, 0);
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      const render::Ray ray = render::pixel_ray(camera, kWidth, kHeight, x, y);
      const glm::vec3 o = glm::vec3(inv * glm::vec4(ray.origin, 1.0f));
      const glm::vec3 d = glm::vec3(inv * glm::vec4(ray.direction, 0.0f));
      float t0 = -1e30f, t1 = 1e30f;
      for (int i = 0; i < 3; ++i) {
        const float b = float(glm::ivec3(13, 7, 9)[i]);
        const float ta = -o[i] / d[i], tb = (b - o[i]) / d[i];
        t0 = std::max(t0, std::min(ta, tb));
        t1 = std::min(t1, std::max(ta, tb));
      }
      // Keep a margin from the silhouette, where rasterisation and this test may disagree.
      inside[std::size_t(y) * kWidth + x] = (t1 - t0) > 0.05f ? 1 : 0;
    }
  for (Traversal t : kTraversals) {
    const auto r = scene.render(camera, t, rotation);
    expect_sane(r, "full box");
    const RenderSettings s = solid(t);
    int holes = 0;
    for (int y = 0; y < kHeight; ++y)
      for (int x = 0; x < kWidth; ++x) {
        if (!inside[std::size_t(y) * kWidth + x]) continue;
        render::Image one = render::Image::filled(1, 1, 0, 0, 0);
        std::copy_n(r.image.pixel(x, y), 4, one.pixel(0, 0));
        if (covered_pixels(one, s) == 0) ++holes;
      }
    EXPECT_EQ(holes, 0) << render::traversal_name(t);
  }
}

TEST(EdgeRays, StepCapStopsEveryRay) {
  gl();
  // Only the voxel farthest from the camera (which looks along -z) is set.
  const Scene scene(make_material(glm::ivec3(1, 1, 512), [](int, int, int z) { return z == 0; }));
  for (Traversal t : kTraversals) {
    RenderSettings s = solid(t);
    s.max_steps = 8;
    const auto r = render_gpu(scene.volume, &scene.gpu_tree, {scene.model()},
                              render::Camera::orbit(glm::vec3(0.0f), 256.0f, 0.0f, 0.0f, 300.0f, 2.0f), s);
    EXPECT_LE(r.steps.max, 8u);
    if (t == Traversal::BruteForce) {
      EXPECT_GT(r.steps.capped, 0u) << "the end-on rays need 512 steps";
    }
  }
}

}  // namespace
}  // namespace rubble::test
