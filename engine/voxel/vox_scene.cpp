// The MagicaVoxel scene graph (nTRN/nGRP/nSHP, version 200) walked into instances, and an
// instance turned into a volume of our axes.

#include <algorithm>
#include <limits>
#include <unordered_map>

#include <glm/common.hpp>

#include "rubble/voxel/vox_io.hpp"
#include "vox_scene_walk.hpp"

namespace rubble::voxel {
namespace {

using Rows = std::array<glm::ivec3, 3>;

constexpr Rows kIdentity{glm::ivec3(1, 0, 0), glm::ivec3(0, 1, 0), glm::ivec3(0, 0, 1)};

glm::ivec3 mul(const Rows& r, glm::ivec3 v) {
  return {r[0].x * v.x + r[0].y * v.y + r[0].z * v.z, r[1].x * v.x + r[1].y * v.y + r[1].z * v.z,
          r[2].x * v.x + r[2].y * v.y + r[2].z * v.z};
}

Rows mul(const Rows& a, const Rows& b) {
  Rows out{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      int s = 0;
      for (int k = 0; k < 3; ++k) s += a[static_cast<std::size_t>(i)][k] * b[static_cast<std::size_t>(k)][j];
      out[static_cast<std::size_t>(i)][j] = s;
    }
  return out;
}

std::uint64_t model_cells(const VoxModel& m) {
  return static_cast<std::uint64_t>(m.vox_size.x) * static_cast<std::uint64_t>(m.vox_size.y) *
         static_cast<std::uint64_t>(m.vox_size.z);
}

// What a node's subtree places, saturated just above the limits so that no sum overflows.
struct Tally {
  std::uint64_t instances = 0;
  std::uint64_t voxels = 0;
  int height = 0;  // nodes on the longest path down from this node, itself included
};

struct Graph {
  const VoxFile& file;
  std::string_view source;
  const VoxLimits& limits;
  std::unordered_map<int, std::size_t> index;  // node id -> position in file.scene
  std::vector<int> state;                      // 0 not seen, 1 on the current path, 2 tallied
  std::vector<Tally> tally;
  std::vector<VoxPlacedModel> out;

  bool layer_hidden(int layer) const {
    return std::find(file.hidden_layers.begin(), file.hidden_layers.end(), layer) != file.hidden_layers.end();
  }

  Result<std::size_t> find(int id, int parent) const {
    const auto it = index.find(id);
    if (it == index.end())
      return make_error(source, ": scene node ", parent, " names child node ", id, ", which the file does not hold");
    return it->second;
  }

  Error too_deep() const {
    return make_error(source, ": the scene graph nests more than ", limits.max_scene_depth,
                      " nodes deep (the import limit)");
  }

  // Depth first, each node once (a shared node's tally is reused): linear in the file's size.
  Result<Tally> count(std::size_t at, int depth) {
    if (depth > limits.max_scene_depth) return too_deep();
    if (state[at] == 1)
      return make_error(source, ": scene node ", file.scene[at].id, " contains itself (the scene graph has a cycle)");
    if (state[at] == 2) {
      if (depth - 1 + tally[at].height > limits.max_scene_depth) return too_deep();
      return tally[at];
    }
    state[at] = 1;
    const VoxSceneNode& n = file.scene[at];
    Tally t;
    if (n.kind == VoxSceneNode::Kind::Shape) {
      if (!n.model_ids.empty()) {
        const VoxModel& m = file.models[static_cast<std::size_t>(n.model_ids.front())];
        if (m.voxel_count > 0) t = {1, model_cells(m), 0};
      }
    } else {
      for (int c : n.children) {
        RUBBLE_TRY(const std::size_t child, find(c, n.id));
        RUBBLE_TRY(const Tally below, count(child, depth + 1));
        t.instances = std::min(t.instances + below.instances, limits.max_instances + 1);
        t.voxels = std::min(t.voxels + below.voxels, limits.max_placed_voxels + 1);
        t.height = std::max(t.height, below.height);
      }
    }
    t.height += 1;
    state[at] = 2;
    tally[at] = t;
    return t;
  }

  // The expansion itself, once count() has bounded it.
  void visit(std::size_t at, const Rows& rot, glm::ivec3 t, const std::string& name, int layer, bool hidden) {
    const VoxSceneNode& n = file.scene[at];
    switch (n.kind) {
      case VoxSceneNode::Kind::Transform: {
        const Rows r = mul(rot, vox_rotation_rows(n.rotation));
        const glm::ivec3 moved = mul(rot, n.translation) + t;
        const bool h = hidden || n.hidden || layer_hidden(n.layer);
        for (int c : n.children) visit(index.at(c), r, moved, n.name, n.layer, h);
        break;
      }
      case VoxSceneNode::Kind::Group:
        for (int c : n.children) visit(index.at(c), rot, t, name, layer, hidden || n.hidden);
        break;
      case VoxSceneNode::Kind::Shape:
        if (!n.model_ids.empty() && file.models[static_cast<std::size_t>(n.model_ids.front())].voxel_count > 0)
          out.push_back({n.model_ids.front(), rot, t, name, layer, hidden});
        break;
    }
  }
};

}  // namespace

std::array<glm::ivec3, 3> vox_rotation_rows(std::uint8_t packed) {
  const int i0 = packed & 3, i1 = (packed >> 2) & 3;
  if (i0 == 3 || i1 == 3 || i0 == i1) return kIdentity;
  const int i2 = 3 - i0 - i1;
  Rows r{glm::ivec3(0), glm::ivec3(0), glm::ivec3(0)};
  r[0][i0] = (packed >> 4) & 1 ? -1 : 1;
  r[1][i1] = (packed >> 5) & 1 ? -1 : 1;
  r[2][i2] = (packed >> 6) & 1 ? -1 : 1;
  return r;
}

glm::ivec3 vox_world_cell(const VoxPlacedModel& p, glm::ivec3 size, glm::ivec3 v) {
  // R (v + 1/2 - pivot) = R (v - pivot) + (R 1) / 2, and each row of a signed permutation sums
  // to +1 or -1: floor(k + 1/2) = k, floor(k - 1/2) = k - 1. Integer arithmetic, exactly.
  const glm::ivec3 turned = mul(p.rotation, v - size / 2) + p.translation;
  const glm::ivec3 row_sums = mul(p.rotation, glm::ivec3(1));
  return turned + glm::ivec3(row_sums.x < 0 ? -1 : 0, row_sums.y < 0 ? -1 : 0, row_sums.z < 0 ? -1 : 0);
}

Result<void> walk_vox_scene(VoxFile& file, std::string_view source, const VoxLimits& limits) {
  file.instances.clear();
  if (file.scene.empty()) {
    for (std::size_t i = 0; i < file.models.size(); ++i)
      if (file.models[i].voxel_count > 0) {
        file.instances.push_back({static_cast<int>(i), kIdentity, glm::ivec3(0), "", -1, false});
        break;
      }
    return success();
  }
  Graph g{file, source, limits, {}, std::vector<int>(file.scene.size(), 0), std::vector<Tally>(file.scene.size()), {}};
  for (std::size_t i = 0; i < file.scene.size(); ++i)
    if (!g.index.emplace(file.scene[i].id, i).second)
      return make_error(source, ": two scene nodes have the id ", file.scene[i].id);
  const auto root = g.index.find(0);
  if (root == g.index.end()) return make_error(source, ": the scene graph has no root (node 0)");
  RUBBLE_TRY(const Tally all, g.count(root->second, 1));
  if (all.instances > limits.max_instances)
    return make_error(source, ": the scene graph places more than ", limits.max_instances,
                      " instances (the import limit; a node shared by several parents is placed once for each)");
  if (all.voxels > limits.max_placed_voxels)
    return make_error(source, ": the scene graph's instances hold more than ", limits.max_placed_voxels,
                      " voxels in all (the import limit; each instance is a volume of its model's size)");
  g.out.reserve(all.instances);
  g.visit(root->second, kIdentity, glm::ivec3(0), "", -1, false);
  file.instances = std::move(g.out);
  return success();
}

std::vector<VoxPlacedModel> VoxFile::placed_models() const {
  std::vector<VoxPlacedModel> shown;
  for (const VoxPlacedModel& p : instances)
    if (!p.hidden) shown.push_back(p);
  return shown;
}

void VoxFile::placed_cells(const VoxPlacedModel& p, glm::ivec3& cells_min, glm::ivec3& cells_max) const {
  RUBBLE_ASSERT(p.model >= 0 && static_cast<std::size_t>(p.model) < models.size(), "placed_cells: no such model");
  const VoxModel& m = models[static_cast<std::size_t>(p.model)];
  RUBBLE_ASSERT(m.voxel_count > 0, "placed_cells: an empty model has no cells");
  const glm::ivec3 s = m.vox_size;
  const glm::ivec3 d = m.indices.dims();
  cells_min = glm::ivec3(std::numeric_limits<int>::max());
  cells_max = glm::ivec3(std::numeric_limits<int>::min());
  for (int z = 0; z < d.z; ++z)
    for (int y = 0; y < d.y; ++y)
      for (int x = 0; x < d.x; ++x) {
        if (m.indices.get(x, y, z) == 0) continue;
        const glm::ivec3 w = vox_world_cell(p, s, glm::ivec3(x, s.y - 1 - z, y));  // ours -> .vox axes
        cells_min = glm::min(cells_min, w);
        cells_max = glm::max(cells_max, w);
      }
}

MaterialVolume VoxFile::placed_material(const VoxPlacedModel& p, glm::ivec3& low_corner) const {
  RUBBLE_ASSERT(p.model >= 0 && static_cast<std::size_t>(p.model) < models.size(), "placed_material: no such model");
  const VoxModel& m = models[static_cast<std::size_t>(p.model)];
  const glm::ivec3 s = m.vox_size;
  // Where each voxel lands, in our axes: .vox (x, y, z) -> ours (x, z, -1 - y) (z-up to y-up).
  const auto land = [&](glm::ivec3 ours_local) {
    const glm::ivec3 w = vox_world_cell(p, s, glm::ivec3(ours_local.x, s.y - 1 - ours_local.z, ours_local.y));
    return glm::ivec3(w.x, w.z, -1 - w.y);
  };
  const glm::ivec3 d = m.indices.dims();
  glm::ivec3 lo(std::numeric_limits<int>::max()), hi(std::numeric_limits<int>::min());
  // land() is affine on each axis, so the box's corners bound every voxel.
  for (glm::ivec3 corner : {glm::ivec3(0), d - 1, glm::ivec3(d.x - 1, 0, 0), glm::ivec3(0, d.y - 1, 0),
                            glm::ivec3(0, 0, d.z - 1), glm::ivec3(d.x - 1, d.y - 1, 0), glm::ivec3(d.x - 1, 0, d.z - 1),
                            glm::ivec3(0, d.y - 1, d.z - 1)}) {
    const glm::ivec3 q = land(corner);
    lo = glm::min(lo, q);
    hi = glm::max(hi, q);
  }
  MaterialVolume out;
  out.palette = palette;
  out.indices = Volume8::create(hi - lo + 1).value();  // a rotation keeps the voxel count
  for (int z = 0; z < d.z; ++z)
    for (int y = 0; y < d.y; ++y)
      for (int x = 0; x < d.x; ++x) {
        const std::uint8_t v = m.indices.get(x, y, z);
        if (v == 0) continue;
        const glm::ivec3 q = land({x, y, z}) - lo;
        out.indices.set(q.x, q.y, q.z, v);
      }
  low_corner = lo;
  return out;
}

}  // namespace rubble::voxel
