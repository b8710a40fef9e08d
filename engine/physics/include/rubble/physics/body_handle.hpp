#pragma once
// BodyHandle: names a body of a PhysicsWorld by slot index and generation, so a handle to a
// removed body is recognised as dead instead of reaching a reused slot (no raw pointers across
// modules).

#include <cstdint>
#include <limits>

namespace rubble::physics {

struct BodyHandle {
  std::uint32_t index = std::numeric_limits<std::uint32_t>::max();
  std::uint32_t generation = 0;

  bool valid() const { return index != std::numeric_limits<std::uint32_t>::max(); }
  bool operator==(const BodyHandle&) const = default;
};

}  // namespace rubble::physics
