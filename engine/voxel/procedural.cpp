#include "rubble/voxel/procedural.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "rubble/core/rng.hpp"
#include "rubble/voxel/edits.hpp"

namespace rubble::voxel {
namespace {

std::uint8_t to_u8(float v) { return static_cast<std::uint8_t>(std::clamp(v, 0.0f, 255.0f)); }

// Sets voxels within `radius` of the segment a-b to `value` (keeps the larger value).
void capsule(Volume8& v, glm::vec3 a, glm::vec3 b, float radius, std::uint8_t value) {
  const glm::ivec3 d = v.dims();
  const glm::ivec3 lo = glm::max(glm::ivec3(glm::floor(glm::min(a, b) - radius)), glm::ivec3(0));
  const glm::ivec3 hi = glm::min(glm::ivec3(glm::ceil(glm::max(a, b) + radius)) + 1, d);
  const glm::vec3 ab = b - a;
  const float len2 = std::max(glm::dot(ab, ab), 1e-6f);
  auto data = v.mutable_data();
  for (int z = lo.z; z < hi.z; ++z)
    for (int y = lo.y; y < hi.y; ++y)
      for (int x = lo.x; x < hi.x; ++x) {
        const glm::vec3 p = glm::vec3(x, y, z) + 0.5f;
        const float t = std::clamp(glm::dot(p - a, ab) / len2, 0.0f, 1.0f);
        const glm::vec3 q = a + t * ab - p;
        if (glm::dot(q, q) <= radius * radius) {
          std::uint8_t& out = data[v.index(x, y, z)];
          out = std::max(out, value);
        }
      }
}

void branch(Volume8& v, Rng& rng, glm::vec3 start, glm::vec3 dir, float length, float radius, int depth) {
  const glm::vec3 end = start + dir * length;
  capsule(v, start, end, radius, depth >= 5 ? 220 : 180);
  if (depth == 0 || radius < 0.9f) {
    // Foliage: a loose cluster of small blobs at the tip.
    for (int i = 0; i < 6; ++i) {
      const glm::vec3 c = end + glm::vec3(rng.uniform(-6, 6), rng.uniform(-3, 6), rng.uniform(-6, 6));
      set_sphere(v, c, rng.uniform(2.0f, 5.0f), std::uint8_t{90});
    }
    return;
  }
  const int children = static_cast<int>(rng.uniform_int(2, 3));
  for (int i = 0; i < children; ++i) {
    glm::vec3 d2 = dir + glm::vec3(rng.uniform(-0.8f, 0.8f), rng.uniform(-0.1f, 0.5f), rng.uniform(-0.8f, 0.8f));
    d2 = glm::normalize(d2);
    branch(v, rng, end, d2, length * rng.uniform(0.6f, 0.8f), radius * 0.68f, depth - 1);
  }
}

}  // namespace

Volume8 make_nucleon(int size) {
  auto v = Volume8::create(glm::ivec3(size)).value();
  const float s = static_cast<float>(size);
  const glm::vec3 c1(0.38f * s, 0.5f * s, 0.5f * s), c2(0.64f * s, 0.52f * s, 0.48f * s);
  auto data = v.mutable_data();
  for (int z = 0; z < size; ++z)
    for (int y = 0; y < size; ++y)
      for (int x = 0; x < size; ++x) {
        const glm::vec3 p = glm::vec3(x, y, z) + 0.5f;
        const float r1 = glm::length(p - c1) / (0.2f * s), r2 = glm::length(p - c2) / (0.16f * s);
        const float f = 255.0f * std::exp(-r1 * r1) + 190.0f * std::exp(-r2 * r2);
        data[v.index(x, y, z)] = to_u8(f < 8.0f ? 0.0f : f);
      }
  return v;
}

Volume8 make_fuel(int size) {
  auto v = Volume8::create(glm::ivec3(size)).value();
  const float s = static_cast<float>(size);
  auto data = v.mutable_data();
  for (int z = 0; z < size; ++z)
    for (int y = 0; y < size; ++y)
      for (int x = 0; x < size; ++x) {
        const glm::vec3 q = (glm::vec3(x, y, z) + 0.5f) / s;
        const float u = q.x - 0.5f, w = q.y - 0.5f, h = q.z;
        // A jet widening with height, wrinkled by a few sines.
        const float width = 0.06f + 0.25f * h;
        const float wobble = 0.05f * std::sin(13.0f * h + 7.0f * u) * std::cos(11.0f * w - 5.0f * h);
        const float r = std::sqrt(u * u + w * w) + wobble;
        const float f = 255.0f * std::exp(-(r * r) / (width * width)) * (1.0f - 0.6f * h);
        data[v.index(x, y, z)] = to_u8(f < 10.0f ? 0.0f : f);
      }
  return v;
}

Volume8 make_bonsai(int size, std::uint64_t seed) {
  auto v = Volume8::create(glm::ivec3(size)).value();
  const float s = static_cast<float>(size);
  Rng rng(seed);
  // The pot: a hollow, open-topped box at the bottom (y is up).
  set_box(v, DirtyBox{glm::ivec3(glm::vec3(0.3f * s, 0.02f * s, 0.3f * s)), glm::ivec3(glm::vec3(0.7f * s, 0.14f * s, 0.7f * s))},
          std::uint8_t{140});
  set_box(v, DirtyBox{glm::ivec3(glm::vec3(0.32f * s, 0.05f * s, 0.32f * s)), glm::ivec3(glm::vec3(0.68f * s, 0.14f * s, 0.68f * s))},
          std::uint8_t{0});
  branch(v, rng, glm::vec3(0.5f * s, 0.08f * s, 0.5f * s), glm::vec3(0, 1, 0), 0.3f * s, 0.035f * s, 6);
  return v;
}

Volume8 make_solid_sphere(int size, std::uint8_t value) {
  auto v = Volume8::create(glm::ivec3(size)).value();
  // Centred: symmetric in all eight octants, the case the study's subdivision rule collapses
  // into one root node and the exact rule does not.
  const float s = static_cast<float>(size);
  set_sphere(v, glm::vec3(0.5f * s), 0.44f * s, value);
  return v;
}

}  // namespace rubble::voxel
