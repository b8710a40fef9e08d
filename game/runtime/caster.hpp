#pragma once
// Caster: which ray caster draws the game (`play --renderer`).

#include <optional>
#include <string_view>

namespace rubble::runtime {

// The octree traversal (what the game ships), the 2011 study's brute-force marcher over the 3D
// textures, or the CPU ray caster over the CPU octrees. All three draw the same picture, so a
// picture of any scene can be checked against brute force.
enum class Caster { Octree, BruteForce, Cpu };
const char* caster_name(Caster caster);  // "octree", "bruteforce", "cpu"
std::optional<Caster> caster_from_name(std::string_view name);

}  // namespace rubble::runtime
