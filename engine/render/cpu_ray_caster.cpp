#include "rubble/render/cpu_ray_caster.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <thread>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_inverse.hpp>

#include "rubble/render/octree_lookup.hpp"

namespace rubble::render {
namespace {

constexpr float kBig = 3.0e38f;

struct ObjectRay {
  glm::vec3 o;
  glm::vec3 d;
};

bool intersect_box(const ObjectRay& r, glm::vec3 bmax, float& t_enter, float& t_exit, int& axis) {
  t_enter = -kBig;
  t_exit = kBig;
  axis = 0;
  for (int i = 0; i < 3; ++i) {
    if (r.d[i] == 0.0f) {
      if (r.o[i] < 0.0f || r.o[i] > bmax[i]) return false;
      continue;
    }
    const float ta = (0.0f - r.o[i]) / r.d[i];
    const float tb = (bmax[i] - r.o[i]) / r.d[i];
    const float tn = std::min(ta, tb);
    if (tn > t_enter) {
      t_enter = tn;
      axis = i;
    }
    t_exit = std::min(t_exit, std::max(ta, tb));
  }
  return t_exit >= std::max(t_enter, 0.0f);
}

// As RayWalk in shaders/include/cell_walk.glsl: the inverse direction taken once per ray.
struct RayWalk {
  glm::vec3 inv{0.0f}, bias{0.0f};
  explicit RayWalk(const ObjectRay& r) {
    for (int i = 0; i < 3; ++i) {
      const bool zero = r.d[i] == 0.0f;
      inv[i] = zero ? 0.0f : 1.0f / r.d[i];
      bias[i] = zero ? kBig : -r.o[i] * inv[i];
    }
  }
};

// As leave_cell in shaders/include/cell_walk.glsl.
float leave_cell(const ObjectRay& r, const RayWalk& w, glm::ivec3 cmin, glm::ivec3 cmax, glm::ivec3& v, int& axis) {
  glm::vec3 t;
  for (int i = 0; i < 3; ++i) t[i] = std::fma(float(r.d[i] > 0.0f ? cmax[i] : cmin[i]), w.inv[i], w.bias[i]);
  axis = t.x <= t.y ? (t.x <= t.z ? 0 : 2) : (t.y <= t.z ? 1 : 2);
  const float te = t[axis];
  glm::ivec3 next = glm::clamp(glm::ivec3(glm::floor(r.o + r.d * te)), cmin, cmax - 1);
  next[axis] = r.d[axis] > 0.0f ? cmax[axis] : cmin[axis] - 1;
  v = next;
  return te;
}

struct Hit {
  bool hit = false;
  float distance = kBig;  // world distance from the eye
  glm::vec3 colour{0.0f};
  int steps = 0;
};

Hit cast(const CpuRenderObject& obj, const glm::mat4& inv_model, const glm::mat3& normal_matrix,
         const Ray& world_ray, const RenderSettings& s) {
  Hit h;
  const glm::ivec3 dims = obj.material->indices.dims();
  ObjectRay r;
  r.o = glm::vec3(inv_model * glm::vec4(world_ray.origin, 1.0f));
  r.d = glm::normalize(glm::vec3(inv_model * glm::vec4(world_ray.direction, 0.0f)));
  float t_enter, t_exit;
  int axis;
  if (!intersect_box(r, glm::vec3(dims), t_enter, t_exit, axis)) return h;
  bool started_inside = t_enter < 0.0f;
  float t = std::max(t_enter, 0.0f);
  glm::ivec3 v = glm::clamp(glm::ivec3(glm::floor(r.o + r.d * t)), glm::ivec3(0), dims - 1);
  const RayWalk w(r);
  while (h.steps < s.max_steps && v.x >= 0 && v.y >= 0 && v.z >= 0 && v.x < dims.x && v.y < dims.y &&
         v.z < dims.z) {
    ++h.steps;
    const OctreeCell cell = lookup_octree_cell(*obj.tree, v, s.draw_level);
    const glm::ivec3 cmin = (v >> cell.size_log2) << cell.size_log2;
    const glm::ivec3 cmax = cmin + (1 << cell.size_log2);
    if (cell.filled) {
      h.hit = true;
      break;
    }
    started_inside = false;
    t = leave_cell(r, w, cmin, cmax, v, axis);
  }
  if (!h.hit) return h;
  const std::uint8_t index = obj.material->indices.get(v.x, v.y, v.z);
  glm::vec3 albedo = s.block_colour;
  if (index != 0) {
    const voxel::Rgba8 c = obj.material->palette.colours[index];
    albedo = glm::vec3(c.r, c.g, c.b) / 255.0f;
  }
  glm::vec3 n(0.0f);
  if (started_inside) n = -r.d;
  else n[axis] = r.d[axis] > 0.0f ? -1.0f : 1.0f;
  const glm::vec3 nw = glm::normalize(normal_matrix * n);
  const float diffuse = std::max(glm::dot(nw, glm::normalize(s.light_dir)), 0.0f);
  h.colour = albedo * (s.ambient + (1.0f - s.ambient) * diffuse);
  const glm::vec3 world_hit = glm::vec3(obj.model * glm::vec4(r.o + r.d * t, 1.0f));
  h.distance = glm::length(world_hit - world_ray.origin);
  return h;
}

std::uint8_t to_unorm8(float x) {
  return static_cast<std::uint8_t>(std::lround(std::clamp(x, 0.0f, 1.0f) * 255.0f));
}

}  // namespace

Image cpu_render_solid(const Camera& camera, int width, int height, std::span<const CpuRenderObject> objects,
                       const RenderSettings& settings, int threads, StepStats* steps) {
  RUBBLE_ASSERT(settings.mode == RenderMode::Solid, "the CPU ray caster draws solid mode");
  for (const CpuRenderObject& o : objects)
    RUBBLE_ASSERT(o.material != nullptr && o.tree != nullptr && o.tree->dims == o.material->indices.dims(),
                  "CpuRenderObject needs its volume and a matching octree");
  Image image = Image::filled(width, height, to_unorm8(settings.background.r), to_unorm8(settings.background.g),
                              to_unorm8(settings.background.b), 255);
  std::vector<glm::mat4> inverse;
  std::vector<glm::mat3> normal;
  for (const CpuRenderObject& o : objects) {
    inverse.push_back(glm::inverse(o.model));
    normal.push_back(glm::inverseTranspose(glm::mat3(o.model)));
  }
  std::vector<std::uint32_t> ray_steps(static_cast<std::size_t>(width) * height, 0);
  std::atomic<int> next_row{0};
  auto work = [&] {
    for (int y = next_row++; y < height; y = next_row++) {
      for (int x = 0; x < width; ++x) {
        const Ray ray = pixel_ray(camera, width, height, x, y);
        Hit best;
        std::uint32_t total = 0;
        for (std::size_t i = 0; i < objects.size(); ++i) {
          const Hit h = cast(objects[i], inverse[i], normal[i], ray, settings);
          total += static_cast<std::uint32_t>(h.steps);
          if (h.hit && h.distance < best.distance) best = h;
        }
        ray_steps[static_cast<std::size_t>(y) * width + x] = total;
        if (!best.hit) continue;
        std::uint8_t* p = image.pixel(x, y);
        p[0] = to_unorm8(best.colour.r);
        p[1] = to_unorm8(best.colour.g);
        p[2] = to_unorm8(best.colour.b);
      }
    }
  };
  const int n = threads > 0 ? threads : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  std::vector<std::thread> pool;
  for (int i = 1; i < n; ++i) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  if (steps != nullptr) {
    *steps = {};
    double sum = 0.0;
    for (std::uint32_t s : ray_steps) {
      if (s == 0) continue;
      ++steps->rays;
      sum += s;
      steps->max = std::max(steps->max, s);
      if (s >= static_cast<std::uint32_t>(settings.max_steps)) ++steps->capped;
    }
    steps->mean = steps->rays ? sum / double(steps->rays) : 0.0;
  }
  return image;
}

}  // namespace rubble::render
