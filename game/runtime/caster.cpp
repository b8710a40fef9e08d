#include "runtime/caster.hpp"

namespace rubble::runtime {

const char* caster_name(Caster caster) {
  switch (caster) {
    case Caster::Octree: return "octree";
    case Caster::BruteForce: return "bruteforce";
    case Caster::Cpu: return "cpu";
  }
  return "?";
}

std::optional<Caster> caster_from_name(std::string_view name) {
  for (Caster c : {Caster::Octree, Caster::BruteForce, Caster::Cpu})
    if (name == caster_name(c)) return c;
  return std::nullopt;
}

}  // namespace rubble::runtime
