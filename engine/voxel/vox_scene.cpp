// The MagicaVoxel scene graph (nTRN/nGRP/nSHP, version 200) flattened into placed models, and a
// placed model turned into a volume of our axes.

#include <algorithm>
#include <limits>
#include <unordered_map>

#include <glm/common.hpp>
#include <glm/vector_relational.hpp>

#include "rubble/voxel/vox_io.hpp"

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

struct Walker {
  const VoxFile& file;
  std::unordered_map<int, std::size_t> index;  // node id -> position in file.scene
  std::vector<VoxPlacedModel> out;
  int visits = 0;

  bool layer_hidden(int layer) const {
    return std::find(file.hidden_layers.begin(), file.hidden_layers.end(), layer) != file.hidden_layers.end();
  }

  void visit(int id, const Rows& rot, glm::ivec3 t, const std::string& name, int depth) {
    // A malformed graph may loop or nest without end: stop where no real scene goes.
    if (depth > 64 || ++visits > 1 << 20) return;
    const auto it = index.find(id);
    if (it == index.end()) return;
    const VoxSceneNode& n = file.scene[it->second];
    const std::string here = n.name.empty() ? name : n.name;
    switch (n.kind) {
      case VoxSceneNode::Kind::Transform: {
        if (n.hidden || layer_hidden(n.layer)) return;
        // Offsets beyond any real scene (MagicaVoxel's world is +-1024) would overflow below:
        // such a subtree is left out.
        constexpr int kFar = 1 << 24;
        const auto far = [](glm::ivec3 v) {  // no abs(): INT_MIN has none
          return glm::any(glm::greaterThan(v, glm::ivec3(kFar))) || glm::any(glm::lessThan(v, glm::ivec3(-kFar)));
        };
        if (far(n.translation) || far(t)) return;
        const Rows r = mul(rot, vox_rotation_rows(n.rotation));
        const glm::ivec3 moved = mul(rot, n.translation) + t;
        for (int c : n.children) visit(c, r, moved, here, depth + 1);
        break;
      }
      case VoxSceneNode::Kind::Group:
        if (n.hidden) return;
        for (int c : n.children) visit(c, rot, t, here, depth + 1);
        break;
      case VoxSceneNode::Kind::Shape:
        if (!n.model_ids.empty()) out.push_back({n.model_ids.front(), rot, t, here});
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

std::vector<VoxPlacedModel> VoxFile::placed_models() const {
  if (scene.empty()) {
    std::vector<VoxPlacedModel> all;
    for (std::size_t i = 0; i < models.size(); ++i) all.push_back({static_cast<int>(i), kIdentity, glm::ivec3(0), ""});
    return all;
  }
  Walker w{*this, {}, {}, 0};
  for (std::size_t i = 0; i < scene.size(); ++i) w.index.emplace(scene[i].id, i);
  w.visit(0, kIdentity, glm::ivec3(0), "", 0);
  return std::move(w.out);
}

MaterialVolume VoxFile::placed_material(const VoxPlacedModel& p, glm::ivec3& low_corner) const {
  RUBBLE_ASSERT(p.model >= 0 && static_cast<std::size_t>(p.model) < models.size(), "placed_material: no such model");
  const VoxModel& m = models[static_cast<std::size_t>(p.model)];
  const glm::ivec3 s = m.vox_size;
  const glm::ivec3 pivot = s / 2;  // MagicaVoxel turns and places a model about floor(size / 2)
  // Where each voxel lands, in our axes: .vox (x, y, z) -> ours (x, z, -1 - y) (z-up to y-up).
  const auto land = [&](glm::ivec3 ours_local) {
    const glm::ivec3 vox(ours_local.x, s.y - 1 - ours_local.z, ours_local.y);
    const glm::ivec3 w = mul(p.rotation, vox - pivot) + p.translation;
    return glm::ivec3(w.x, w.z, -1 - w.y);
  };
  const glm::ivec3 d = m.indices.dims();
  glm::ivec3 lo(std::numeric_limits<int>::max()), hi(std::numeric_limits<int>::min());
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
