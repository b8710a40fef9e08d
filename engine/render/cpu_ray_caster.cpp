#include "rubble/render/cpu_ray_caster.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_inverse.hpp>

#include "rubble/core/parallel.hpp"
#include "rubble/render/octree_lookup.hpp"

namespace rubble::render {
namespace {

constexpr float kBig = 3.0e38f;

struct ObjectRay {
  glm::vec3 o;
  glm::vec3 d;
};

// The world ray in the object's voxel coordinates.
ObjectRay to_object(const glm::mat4& inv_model, const Ray& world_ray) {
  return {glm::vec3(inv_model * glm::vec4(world_ray.origin, 1.0f)),
          glm::normalize(glm::vec3(inv_model * glm::vec4(world_ray.direction, 0.0f)))};
}

// The world ray in an object's voxel coordinates and where it enters and leaves the object's
// box [0, dims] (axis: the face it enters by): what both casts start from.
struct BoxEntry {
  ObjectRay r;
  float t_enter = -kBig, t_exit = kBig;
  int axis = 0;
  bool hit = false;
};

BoxEntry enter_box(const glm::mat4& inv_model, const Ray& world_ray, glm::ivec3 dims) {
  BoxEntry e;
  e.r = to_object(inv_model, world_ray);
  const ObjectRay& r = e.r;
  const glm::vec3 bmax(dims);
  for (int i = 0; i < 3; ++i) {
    if (r.d[i] == 0.0f) {
      if (r.o[i] < 0.0f || r.o[i] > bmax[i]) return e;
      continue;
    }
    const float ta = (0.0f - r.o[i]) / r.d[i];
    const float tb = (bmax[i] - r.o[i]) / r.d[i];
    const float tn = std::min(ta, tb);
    if (tn > e.t_enter) {
      e.t_enter = tn;
      e.axis = i;
    }
    e.t_exit = std::min(e.t_exit, std::max(ta, tb));
  }
  e.hit = e.t_exit >= std::max(e.t_enter, 0.0f);
  return e;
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
  const BoxEntry e = enter_box(inv_model, world_ray, dims);
  if (!e.hit) return h;
  const ObjectRay& r = e.r;
  int axis = e.axis;
  bool started_inside = e.t_enter < 0.0f;
  float t = std::max(e.t_enter, 0.0f);
  glm::ivec3 v = glm::clamp(glm::ivec3(glm::floor(r.o + r.d * t)), glm::ivec3(0), dims - 1);
  const RayWalk w(r);
  while (h.steps < s.max_steps && v.x >= 0 && v.y >= 0 && v.z >= 0 && v.x < dims.x && v.y < dims.y &&
         v.z < dims.z) {
    ++h.steps;
    const OctreeCell cell = lookup_octree_cell(*obj.tree, v, std::min(s.draw_level, obj.draw_level));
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

Image background_image(int width, int height, const RenderSettings& s) {
  return Image::filled(width, height, to_unorm8(s.background.r), to_unorm8(s.background.g), to_unorm8(s.background.b), 255);
}

void store_rgb(Image& image, int x, int y, glm::vec3 c) {
  std::uint8_t* p = image.pixel(x, y);
  p[0] = to_unorm8(c.r);
  p[1] = to_unorm8(c.g);
  p[2] = to_unorm8(c.b);
}

// Each object's world -> voxel matrix and normal matrix, taken once per image.
struct Placements {
  std::vector<glm::mat4> inverse;
  std::vector<glm::mat3> normal;
  template <class Object>
  explicit Placements(std::span<const Object> objects) {
    for (const Object& o : objects) {
      inverse.push_back(glm::inverse(o.model));
      normal.push_back(glm::inverseTranspose(glm::mat3(o.model)));
    }
  }
};

// Runs pixel(x, y) -> steps over every pixel, rows shared out on the pool to at most `threads`
// workers (the calling thread one of them; <= 0: the pool's), and sums the steps into `steps`
// (optional).
template <class PixelFn>
void run_rows(int width, int height, int threads, const RenderSettings& settings, StepStats* steps, PixelFn pixel) {
  std::vector<std::uint32_t> ray_steps(static_cast<std::size_t>(width) * height, 0);
  parallel_for_limited(threads, 0, height, 1, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y)
      for (int x = 0; x < width; ++x) ray_steps[static_cast<std::size_t>(y) * width + x] = pixel(x, y);
  });
  if (steps == nullptr) return;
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


// Trilinear value (normalised 0..1) at p in voxel coordinates, voxel centres at i + 0.5, clamped
// to the edge as the GPU's texture sampler is.
template <class T>
float sample_value(const voxel::DenseVolume<T>& v, glm::vec3 p) {
  const glm::ivec3 d = v.dims();
  const glm::vec3 q = p - 0.5f;
  const glm::ivec3 i0 = glm::ivec3(glm::floor(q));
  const glm::vec3 f = q - glm::vec3(i0);
  const float scale = sizeof(T) == 1 ? 1.0f / 255.0f : 1.0f / 65535.0f;
  auto at = [&](int x, int y, int z) {
    return static_cast<float>(v.get(std::clamp(x, 0, d.x - 1), std::clamp(y, 0, d.y - 1), std::clamp(z, 0, d.z - 1)));
  };
  const float c00 = std::lerp(at(i0.x, i0.y, i0.z), at(i0.x + 1, i0.y, i0.z), f.x);
  const float c10 = std::lerp(at(i0.x, i0.y + 1, i0.z), at(i0.x + 1, i0.y + 1, i0.z), f.x);
  const float c01 = std::lerp(at(i0.x, i0.y, i0.z + 1), at(i0.x + 1, i0.y, i0.z + 1), f.x);
  const float c11 = std::lerp(at(i0.x, i0.y + 1, i0.z + 1), at(i0.x + 1, i0.y + 1, i0.z + 1), f.x);
  return std::lerp(std::lerp(c00, c10, f.y), std::lerp(c01, c11, f.y), f.z) * scale;
}

template <class T>
glm::vec3 gradient(const voxel::DenseVolume<T>& v, glm::vec3 p) {
  return {sample_value(v, p + glm::vec3(1, 0, 0)) - sample_value(v, p - glm::vec3(1, 0, 0)),
          sample_value(v, p + glm::vec3(0, 1, 0)) - sample_value(v, p - glm::vec3(0, 1, 0)),
          sample_value(v, p + glm::vec3(0, 0, 1)) - sample_value(v, p - glm::vec3(0, 0, 1))};
}

// The table as the GPU reads it (GpuVolume::set_transfer_function): RGBA8 entries, read between
// entries (linear filtering of a 256-texel 1D texture) at x * 255 for x = the value in the
// intensity window (0..1 for 8-bit data).
struct GpuTable {
  std::array<glm::vec4, 256> entries;
  float lo = 0.0f, hi = 1.0f;  // the window as fractions of the data's range
  GpuTable(const voxel::TransferFunction& tf, bool wide) {
    const auto rgba = tf.to_rgba8();
    for (std::size_t i = 0; i < 256; ++i)
      entries[i] = glm::vec4(rgba[i].r, rgba[i].g, rgba[i].b, rgba[i].a) / 255.0f;
    if (wide) {
      lo = tf.window().lo / 65535.0f;
      hi = tf.window().hi / 65535.0f;
    }
  }
  glm::vec4 classify(float value) const {
    const float x = std::clamp((value - lo) / std::max(hi - lo, 1e-9f), 0.0f, 1.0f) * 255.0f;
    const int i0 = std::min(static_cast<int>(x), 254);
    return glm::mix(entries[static_cast<std::size_t>(i0)], entries[static_cast<std::size_t>(i0) + 1], x - float(i0));
  }
};

glm::vec3 shade_two_sided(glm::vec3 albedo, glm::vec3 n_obj, const glm::mat3& normal_matrix, const RenderSettings& s) {
  const glm::vec3 n = glm::normalize(normal_matrix * n_obj);
  const float diffuse = std::abs(glm::dot(n, glm::normalize(s.light_dir)));
  return albedo * (s.ambient + (1.0f - s.ambient) * diffuse);
}

struct ScalarHit {
  glm::vec4 colour{0.0f};  // premultiplied rgb, alpha (volume); rgb, 1 (iso)
  float distance = kBig;    // world distance of the first contribution
  int steps = 0;
};

template <class T>
ScalarHit cast_scalar(const voxel::DenseVolume<T>& vol, const CpuScalarObject& obj, const GpuTable& table,
                      const glm::mat4& inv_model, const glm::mat3& normal_matrix, const Ray& world_ray,
                      const RenderSettings& s) {
  ScalarHit h;
  const glm::ivec3 dims = vol.dims();
  const BoxEntry e = enter_box(inv_model, world_ray, dims);
  if (!e.hit) return h;
  const ObjectRay& r = e.r;
  int axis = e.axis;
  const RayWalk w(r);
  const bool iso = s.mode == RenderMode::Isosurface;
  // Sample k is at t_start + (k + 1/2) step, as the GPU casters and the brute-force marcher
  // take them (sample_t in shaders/include/scalar_sampling.glsl): skipping an empty cell moves
  // to the first sample past it, never shifts the samples after it.
  const float t_start = std::max(e.t_enter, 0.0f);
  auto sample_t = [&](int k) { return t_start + (float(k) + 0.5f) * s.step; };
  float prev_value = 0.0f, prev_t = 0.0f;
  bool have_prev = false;
  glm::vec4 acc(0.0f);
  auto world_distance = [&](float tt) {
    return glm::length(glm::vec3(obj.model * glm::vec4(r.o + r.d * tt, 1.0f)) - world_ray.origin);
  };
  for (int k = 0; h.steps < s.max_steps; ++k) {
    const float t = sample_t(k);
    if (t >= e.t_exit) break;
    ++h.steps;
    const glm::vec3 p = r.o + r.d * t;
    const glm::ivec3 v = glm::clamp(glm::ivec3(glm::floor(p)), glm::ivec3(0), dims - 1);
    const OctreeCell cell = lookup_octree_cell(*obj.tree, v, s.draw_level);
    if (!cell.filled) {
      // An empty cell: nothing here can be visible or cross the iso value; jump past it. The
      // iso crossing compares with the sample before the next one, as brute force would.
      const glm::ivec3 cmin = (v >> cell.size_log2) << cell.size_log2;
      glm::ivec3 next_cell;
      const float te = leave_cell(r, w, cmin, cmin + (1 << cell.size_log2), next_cell, axis);
      // Clamped before the cast: a long thin volume at a small step can count past int.
      const float next_f = std::min(std::ceil((te - t_start) / s.step - 0.5f), float(k + 1 + s.max_steps));
      const int next = std::max(k + 1, static_cast<int>(next_f));
      if (iso && next > k + 1) {
        prev_t = sample_t(next - 1);
        prev_value = sample_value(vol, r.o + r.d * prev_t);
        have_prev = true;
      }
      k = next - 1;
      continue;
    }
    const float value = sample_value(vol, p);
    if (iso) {
      if (value >= s.iso_value) {
        const float th = have_prev ? std::lerp(prev_t, t, (s.iso_value - prev_value) / std::max(value - prev_value, 1e-9f)) : t;
        const glm::vec3 ph = r.o + r.d * th;
        const glm::vec3 g = gradient(vol, ph);
        const glm::vec3 n = glm::dot(g, g) > 1e-12f ? -g : -r.d;
        h.colour = glm::vec4(shade_two_sided(s.iso_colour, n, normal_matrix, s), 1.0f);
        h.distance = world_distance(th);
        return h;
      }
      prev_value = value;
      prev_t = t;
      have_prev = true;
    } else {
      const glm::vec4 c = table.classify(value);
      if (c.a > 0.0f) {
        // The table's alpha is per voxel of distance: a step of s.step voxels lets (1 - a)^step through.
        const float a = 1.0f - std::pow(1.0f - std::min(c.a, 0.9999f), s.step);
        const glm::vec3 g = gradient(vol, p);
        const glm::vec3 n = glm::dot(g, g) > 1e-12f ? -g : -r.d;
        if (acc.a == 0.0f) h.distance = world_distance(t);
        acc += (1.0f - acc.a) * a * glm::vec4(shade_two_sided(glm::vec3(c), n, normal_matrix, s), 1.0f);
        if (acc.a >= 0.95f) break;
      }
    }
  }
  h.colour = acc;
  return h;
}

}  // namespace

Image cpu_render_solid(const Camera& camera, int width, int height, std::span<const CpuRenderObject> objects,
                       const RenderSettings& settings, int threads, StepStats* steps) {
  RUBBLE_ASSERT(settings.mode == RenderMode::Solid, "the CPU ray caster draws solid mode");
  for (const CpuRenderObject& o : objects)
    RUBBLE_ASSERT(o.material != nullptr && o.tree != nullptr && o.tree->dims == o.material->indices.dims(),
                  "CpuRenderObject needs its volume and a matching octree");
  Image image = background_image(width, height, settings);
  const Placements place(objects);
  run_rows(width, height, threads, settings, steps, [&](int x, int y) {
    const Ray ray = pixel_ray(camera, width, height, x, y);
    Hit best;
    std::uint32_t total = 0;
    for (std::size_t i = 0; i < objects.size(); ++i) {
      const Hit h = cast(objects[i], place.inverse[i], place.normal[i], ray, settings);
      total += static_cast<std::uint32_t>(h.steps);
      if (h.hit && h.distance < best.distance) best = h;
    }
    if (best.hit) store_rgb(image, x, y, best.colour);
    return total;
  });
  return image;
}

Image cpu_render_scalar(const Camera& camera, int width, int height, std::span<const CpuScalarObject> objects,
                        const RenderSettings& settings, int threads, StepStats* steps) {
  RUBBLE_ASSERT(settings.mode != RenderMode::Solid, "cpu_render_scalar draws volume and iso modes");
  for (const CpuScalarObject& o : objects)
    RUBBLE_ASSERT(o.volume != nullptr && o.tf != nullptr && o.tree != nullptr && o.tree->dims == voxel::dims_of(*o.volume),
                  "CpuScalarObject needs its volume, transfer function and a matching octree");
  const glm::vec3 bg(settings.background);
  Image image = background_image(width, height, settings);
  const Placements place(objects);
  std::vector<GpuTable> tables;
  for (const CpuScalarObject& o : objects)
    tables.emplace_back(*o.tf, std::holds_alternative<voxel::Volume16>(*o.volume));
  run_rows(width, height, threads, settings, steps, [&](int x, int y) {
    const Ray ray = pixel_ray(camera, width, height, x, y);
    std::vector<ScalarHit> hits;
    std::uint32_t total = 0;
    for (std::size_t i = 0; i < objects.size(); ++i) {
      ScalarHit h = std::visit([&](const auto& vol) { return cast_scalar(vol, objects[i], tables[i], place.inverse[i], place.normal[i], ray, settings); },
                               *objects[i].volume);
      total += static_cast<std::uint32_t>(h.steps);
      if (h.colour.a > 0.0f) hits.push_back(h);
    }
    if (hits.empty()) return total;
    // Objects front to back (each composited whole: they do not overlap in the viewer's scenes).
    std::sort(hits.begin(), hits.end(), [](const ScalarHit& a, const ScalarHit& b) { return a.distance < b.distance; });
    glm::vec4 acc(0.0f);
    for (const ScalarHit& h : hits) acc += (1.0f - acc.a) * h.colour;
    store_rgb(image, x, y, glm::vec3(acc) + (1.0f - acc.a) * bg);
    return total;
  });
  return image;
}

}  // namespace rubble::render
