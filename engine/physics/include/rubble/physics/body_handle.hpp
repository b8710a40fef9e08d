#pragma once
// BodyHandle: names a body of a PhysicsWorld by slot index and generation, so a handle to a
// removed body is recognised as dead instead of reaching a reused slot (no raw pointers across
// modules).

#include "rubble/core/handle.hpp"

namespace rubble::physics {

struct BodyTag {};
using BodyHandle = Handle<BodyTag>;

}  // namespace rubble::physics
