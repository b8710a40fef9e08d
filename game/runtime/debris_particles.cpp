#include "runtime/debris_particles.hpp"

#include <algorithm>

#include <glm/vec4.hpp>

namespace rubble::runtime {
namespace {

// A small, fast generator (splitmix64): the scatter of debris has no need for more.
float unit_random(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9e3779b97f4a7c15ull);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  z ^= z >> 31;
  return static_cast<float>(z >> 40) / static_cast<float>(1u << 24) * 2.0f - 1.0f;  // [-1, 1)
}

}  // namespace

void DebrisParticles::spawn(std::span<const physics::DebrisPiece> pieces, double now_s) {
  for (const physics::DebrisPiece& p : pieces) {
    const int n = static_cast<int>(std::min<std::uint64_t>(p.voxels, 6));
    const glm::vec3 colour = p.colour == 0 ? glm::vec3(0.55f, 0.5f, 0.45f)
                                           : glm::vec3(float(p.colour & 0xff), float((p.colour >> 8) & 0xff),
                                                       float((p.colour >> 16) & 0xff)) / 255.0f;
    for (int i = 0; i < n; ++i) {
      const glm::vec3 kick(unit_random(rng_) * 1.5f, 1.0f + unit_random(rng_), unit_random(rng_) * 1.5f);
      live_.push_back({glm::vec3(p.position), p.velocity + kick, colour, now_s});
      ++stats_.spawned;
    }
  }
  if (live_.size() > kCap) {  // the oldest make room
    const std::size_t over = live_.size() - kCap;
    live_.erase(live_.begin(), live_.begin() + static_cast<std::ptrdiff_t>(over));
    stats_.capped += over;
  }
  stats_.live = live_.size();
  stats_.max_live = std::max(stats_.max_live, stats_.live);
}

void DebrisParticles::step(double dt, double now_s) {
  const float t = static_cast<float>(dt);
  for (Particle& p : live_) {
    p.velocity.y -= 9.81f * t;
    p.position += p.velocity * t;
    if (p.position.y < 0.0f) {  // the ground: bounce, losing most of the speed
      p.position.y = 0.0f;
      p.velocity = glm::vec3(p.velocity.x * 0.5f, -p.velocity.y * 0.3f, p.velocity.z * 0.5f);
    }
  }
  std::erase_if(live_, [&](const Particle& p) { return now_s - p.born_s > kLifetimeS; });
  stats_.live = live_.size();
}

void DebrisParticles::draw(render::DebugLines& lines) const {
  constexpr float h = 0.012f;
  for (const Particle& p : live_) {
    const glm::vec4 c(p.colour, 1.0f);
    lines.add_line(p.position - glm::vec3(h, 0, 0), p.position + glm::vec3(h, 0, 0), c);
    lines.add_line(p.position - glm::vec3(0, h, 0), p.position + glm::vec3(0, h, 0), c);
    lines.add_line(p.position - glm::vec3(0, 0, h), p.position + glm::vec3(0, 0, h), c);
  }
}

void DebrisParticles::clear() {
  live_.clear();
  stats_.live = 0;
}

}  // namespace rubble::runtime
