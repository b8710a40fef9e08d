#pragma once
// Volumes Rubble generates itself: analogues of the 2011 study's data sets (volvis.org's
// nucleon 41^3, fuel 64^3 and bonsai 256^3, which cannot be shipped) and simple solids, all
// deterministic for a seed, for tests and benchmarks.

#include <cstdint>

#include "rubble/voxel/dense_volume.hpp"

namespace rubble::voxel {

// Two overlapping smooth blobs of different density in a 41^3 box, like the nucleon.
Volume8 make_nucleon(int size = 41);
// A smooth, turbulent plume filling much of a 64^3 box, like the fuel injection data.
Volume8 make_fuel(int size = 64);
// A branching tree in a pot in a 256^3 box (trunk 220, branches 180, leaves 90, pot 140):
// thin features and lots of empty space, like the bonsai CT scan.
Volume8 make_bonsai(int size = 256, std::uint64_t seed = 2011);
// A solid sphere of value `value`, radius 0.44 of the size, a little off the box's centre.
Volume8 make_solid_sphere(int size, std::uint8_t value = 200);

}  // namespace rubble::voxel
