#pragma once
// Saving and loading octrees. A file is: a header (magic "RBLOCTRE", format version, dims,
// levels, depth, threshold, subdivision rule, the hashes of the volume and of the alpha table it was built from,
// array sizes), the level offsets, the nodes, the bricks, and an XXH3 checksum of everything
// before it. Loading checks every field and every child index, so a corrupt file or a file
// made for another volume gives a clear error instead of a crash.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "rubble/core/result.hpp"
#include "rubble/octree/octree.hpp"
#include "rubble/voxel/dense_volume.hpp"

namespace rubble::octree {

// 2: the subdivision rule is stored (exact or the study's). Version 1 files were written
// under the study's rule by a Rubble that had no other; they are refused with a message that
// says to rebuild them from their volume, since a tree of the old rule draws symmetric objects
// as blocks.
inline constexpr std::uint32_t kOctreeFileVersion = 2;

// What identifies the data an octree belongs to.
struct OctreeSource {
  std::uint64_t volume_hash = 0;
  std::uint64_t alpha_hash = 0;  // AlphaLut::hash()
};

// XXH3 of the volume's dims and voxels.
template <class T>
std::uint64_t volume_hash(const voxel::DenseVolume<T>& volume);

std::vector<std::uint8_t> serialize_octree(const Octree& tree, const OctreeSource& source);
// `expected`: if given, the file must have been made from this volume and alpha table.
Result<Octree> parse_octree(std::span<const std::uint8_t> bytes, std::string_view name,
                            const std::optional<OctreeSource>& expected = std::nullopt);

Result<void> save_octree(const std::filesystem::path& path, const Octree& tree, const OctreeSource& source);
Result<Octree> load_octree(const std::filesystem::path& path,
                           const std::optional<OctreeSource>& expected = std::nullopt);

}  // namespace rubble::octree
