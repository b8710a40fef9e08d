#pragma once
// Handle<Tag>: names one thing in a pool by slot index and generation, as Box2D v3's id.h and
// Jolt's BodyID do. A slot that is reused gets a new generation, so a stale handle is
// recognised as dead instead of reaching the new occupant. Every kind of thing has its own tag
// (physics::BodyTag, runtime::ObjectTag), so one kind's handle never converts into another's.

#include <cstdint>
#include <limits>

namespace rubble {

template <class Tag>
struct Handle {
  static constexpr std::uint32_t kInvalidIndex = std::numeric_limits<std::uint32_t>::max();

  std::uint32_t index = kInvalidIndex;
  std::uint32_t generation = 0;

  bool valid() const { return index != kInvalidIndex; }
  bool operator==(const Handle&) const = default;
  // One number for hash maps and sort keys: generation high, index low.
  std::uint64_t key() const { return (static_cast<std::uint64_t>(generation) << 32) | index; }
  static Handle from_key(std::uint64_t k) {
    return {static_cast<std::uint32_t>(k), static_cast<std::uint32_t>(k >> 32)};
  }
};

}  // namespace rubble
