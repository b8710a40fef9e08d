#pragma once
// MagicaVoxel .vox import (format versions 150 and 200).
//
// Reads SIZE/XYZI model pairs (several with or without PACK), the RGBA palette (or MagicaVoxel's
// default palette when absent), and the version-200 scene graph chunks nTRN/nGRP/nSHP/LAYR;
// every other chunk (MATT, MATL, rOBJ, rCAM, NOTE, IMAP, ...) is skipped by its length.
//
// Axes: .vox is z-up. Rubble is y-up and right-handed, so a .vox voxel (x, y, z) in a model of
// size (sx, sy, sz) lands at (x, z, sy - 1 - y) in a volume of dims (sx, sz, sy): x stays,
// .vox's up (z) becomes our up (y), and .vox's y becomes our -z.

#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "rubble/voxel/material_volume.hpp"

namespace rubble::voxel {

// Caps that keep a malicious file from allocating without bound. MagicaVoxel itself writes at
// most 256 voxels per axis.
struct VoxLimits {
  int max_axis = 1024;
  std::uint64_t max_total_voxels = 1ull << 28;  // dense voxels over all models
  std::uint64_t max_file_bytes = 1ull << 30;
  // What loading may cost in memory, estimated from the chunks before anything is made: every
  // model's dense voxels plus kVoxModelOverheadBytes a model and kVoxNodeOverheadBytes a scene
  // node, so a small file of very many tiny models (200,000 in 9 MB) is refused up front.
  std::uint64_t max_memory_bytes = 1ull << 28;
  // The scene graph, counted before it is expanded (a node may be shared by several parents, so
  // a 2.7 KB graph can name 2^18 instances): instances it places, the dense voxels of the models
  // they place (each instance becomes its own volume), nodes on the longest path from the root,
  // and how far one transform may move its contents (MagicaVoxel's world is +-1024 voxels).
  std::uint64_t max_instances = 1ull << 14;
  std::uint64_t max_placed_voxels = 1ull << 28;
  int max_scene_depth = 64;
  int max_translation = 1 << 20;
};
inline constexpr std::uint64_t kVoxModelOverheadBytes = 2048;  // measured: 491 MB for 200,000 1x1x1 models in `rubble info`
inline constexpr std::uint64_t kVoxNodeOverheadBytes = 512;

struct VoxModel {
  Volume8 indices;              // our axes (see above)
  glm::ivec3 vox_size{0};       // the SIZE chunk, in .vox axes
  // Distinct cells the XYZI chunk fills. An XYZI entry for a cell an earlier entry filled
  // replaces it (the last colour wins, as in ogt_vox and vengi) and is counted in
  // duplicate_voxels, not here.
  std::uint64_t voxel_count = 0;
  std::uint64_t duplicate_voxels = 0;
};

// One node of the version-200 scene graph.
struct VoxSceneNode {
  enum class Kind { Transform, Group, Shape };
  Kind kind = Kind::Transform;
  int id = 0;
  std::string name;              // the "_name" attribute, if any
  std::vector<int> children;     // transform: its one child; group: its children
  std::vector<int> model_ids;    // shape: the models it shows (one per animation frame)
  glm::ivec3 translation{0};     // transform: "_t" of its first frame, .vox axes
  // transform: "_r" of its first frame, MagicaVoxel's packed rotation (bits 0-1: column of
  // row 0's non-zero entry, bits 2-3: row 1's, bits 4-6: signs of rows 0-2); 4 = identity.
  std::uint8_t rotation = 4;
  int layer = -1;                // transform: layer id
  bool hidden = false;           // the node's "_hidden" attribute
};

// The rotation of a transform node as a matrix of -1/0/1 (row-major, .vox axes); identity for
// a byte that names no rotation.
std::array<glm::ivec3, 3> vox_rotation_rows(std::uint8_t packed);

// One instance of the scene graph (a shape node reached from the root, as ogt_vox lists them):
// the model (its index in the file) of the shape's first frame, the rotation and translation
// accumulated from the root (.vox axes; MagicaVoxel's nTRN order: a child's transform first,
// then its parents'), the name of its own transform node ("_name", may be empty), its layer,
// and whether it is hidden: its node, its layer, or a group or transform above it.
struct VoxPlacedModel {
  int model = 0;
  std::array<glm::ivec3, 3> rotation{glm::ivec3(1, 0, 0), glm::ivec3(0, 1, 0), glm::ivec3(0, 0, 1)};
  glm::ivec3 translation{0};
  std::string name;
  int layer = -1;
  bool hidden = false;
};

// Where voxel `v` (.vox axes, 0..size-1) of a model of `size` lands in MagicaVoxel's world
// (.vox axes, z up, integer cells), as MagicaVoxel, ogt_vox and vengi place it: the voxel's cell
// [v - pivot, v - pivot + 1] turned and moved, pivot = floor(size / 2), i.e. the cell
// floor(R (v + 1/2 - pivot) + t).
glm::ivec3 vox_world_cell(const VoxPlacedModel& p, glm::ivec3 size, glm::ivec3 v);

struct VoxFile {
  int version = 0;
  std::vector<VoxModel> models;   // in file order; animation frames when from a PACK
  Palette palette;                // RGBA chunk, or the default palette
  bool has_palette = false;       // false: the default palette was used
  int pack_models = -1;           // model count a PACK chunk declared, -1 without PACK
  std::map<std::string, int> chunk_counts;  // every chunk id seen, MAIN included
  std::vector<VoxSceneNode> scene;
  int layer_count = 0;
  std::vector<int> hidden_layers;  // ids of LAYR chunks whose "_hidden" is 1
  // Every instance, in the scene graph's walk order (depth first from node 0, children in file
  // order), hidden ones included; instances of empty models (0 voxels) are dropped, as ogt_vox
  // drops them. Without a scene graph: one instance of the first model that holds voxels (a PACK
  // animation's frame 0), never its frames stacked.
  std::vector<VoxPlacedModel> instances;

  // Model i as a material volume with the file's palette.
  MaterialVolume material(std::size_t i, std::string_view name) const;
  // The instances that are not hidden, in walk order: what the scene shows.
  std::vector<VoxPlacedModel> placed_models() const;
  // The world cells (vox_world_cell) the voxels of instance `p` occupy: their low and high
  // corners, inclusive. The model must hold voxels.
  void placed_cells(const VoxPlacedModel& p, glm::ivec3& cells_min, glm::ivec3& cells_max) const;
  // Model `p.model` turned and moved as placed, in our axes: the volume, and the voxel (our
  // axes, may be negative) where its low corner lands.
  MaterialVolume placed_material(const VoxPlacedModel& p, glm::ivec3& low_corner) const;
};

// Parses .vox bytes; `source` names the file in errors.
Result<VoxFile> parse_vox(std::span<const std::uint8_t> bytes, std::string_view source,
                          const VoxLimits& limits = {});
Result<VoxFile> load_vox(const std::filesystem::path& path, const VoxLimits& limits = {});

}  // namespace rubble::voxel
