#include "rubble/octree/error_metrics.hpp"

#include <cmath>

#include <glm/common.hpp>

#include "octree_math.hpp"

namespace rubble::octree {
namespace {

using namespace detail;

template <class T>
struct Reconstruction {
  const voxel::DenseVolume<T>& volume;
  const AlphaLut& alpha;
  const Octree& tree;
  int depth;
  double threshold;
  // Voxels no node covers are reconstructed as 0: their error is their alpha. So sum the
  // error of covered voxels, and the (integer, exact) alpha of covered voxels to subtract.
  double abs_error_covered = 0.0;
  std::uint64_t alpha_covered = 0;
  std::uint64_t misclassified = 0;  // starts as the count of voxels above the threshold

  double voxel_alpha(int x, int y, int z) const { return alpha(volume.get(x, y, z)) / 255.0; }

  // The voxels of the cell take `value` instead of 0.
  void fill(glm::ivec3 origin, int size, double value) {
    const glm::ivec3 hi = glm::min(origin + size, volume.dims());
    const bool value_in = value > threshold;
    for (int z = origin.z; z < hi.z; ++z)
      for (int y = origin.y; y < hi.y; ++y)
        for (int x = origin.x; x < hi.x; ++x) {
          const std::uint8_t a8 = alpha(volume.get(x, y, z));
          const double a = a8 / 255.0;
          abs_error_covered += std::abs(value - a);
          alpha_covered += a8;
          const bool truth = a > threshold;
          misclassified += (value_in != truth) ? 1 : 0;
          misclassified -= truth ? 1 : 0;  // the 0-assumption had counted it
        }
  }

  double cell_average(glm::ivec3 origin, int size) const {
    const glm::ivec3 hi = glm::min(origin + size, volume.dims());
    double s = 0.0;
    for (int z = origin.z; z < hi.z; ++z)
      for (int y = origin.y; y < hi.y; ++y)
        for (int x = origin.x; x < hi.x; ++x) s += voxel_alpha(x, y, z);
    return s / (static_cast<double>(size) * size * size);
  }

  void visit(std::uint32_t index, int level, glm::ivec3 cell, bool subdivided) {
    const Node& n = tree.nodes[index];
    const int size = tree.side() >> level;
    if (level == depth || !subdivided) {
      fill(cell * size, size, n.average / 65535.0);
      return;
    }
    const bool brick_level = tree.uses_bricks() && level == tree.max_level - 2;
    std::uint32_t child = n.first_child;
    for (int i = 0; i < 8; ++i) {
      if (!(n.child_mask & bit8(i))) continue;
      const glm::ivec3 c = cell * 2 + octant_offset(i);
      const bool child_sub = !(n.leaf_mask & bit8(i));
      if (!brick_level) {
        visit(child++, level + 1, c, child_sub);
        continue;
      }
      const int half = size / 2;  // 2: the sub-cell of level L-1
      if (level + 1 == depth || !child_sub) {
        fill(c * half, half, cell_average(c * half, half));
        continue;
      }
      const std::uint64_t bits = tree.bricks[n.first_child];
      for (int v = 0; v < 8; ++v) {
        const glm::ivec3 local = octant_offset(i) * 2 + octant_offset(v);
        if (!(bits & (std::uint64_t{1} << brick_bit(local)))) continue;
        const glm::ivec3 p = cell * 4 + local;
        if (p.x < volume.dims().x && p.y < volume.dims().y && p.z < volume.dims().z)
          fill(p, 1, voxel_alpha(p.x, p.y, p.z));
      }
    }
  }
};

}  // namespace

template <class T>
std::vector<DepthError> error_per_depth(const voxel::DenseVolume<T>& volume, const AlphaLut& alpha,
                                        const Octree& tree) {
  RUBBLE_ASSERT(tree.complete && tree.depth == tree.max_level && tree.dims == volume.dims(),
                "error_per_depth needs the complete full-depth octree of this volume");
  std::uint64_t total_alpha = 0, above = 0;
  for (T v : volume.data()) {
    total_alpha += alpha(v);
    above += alpha(v) / 255.0 > tree.threshold ? 1 : 0;
  }
  std::vector<DepthError> out;
  const double n = static_cast<double>(volume.voxel_count());
  for (int d = 0; d <= tree.max_level; ++d) {
    Reconstruction<T> r{volume, alpha, tree, d, tree.threshold};
    r.misclassified = above;
    r.visit(0, 0, glm::ivec3(0), tree.root_subdivided);
    const double uncovered = static_cast<double>(total_alpha - r.alpha_covered) / 255.0;
    out.push_back({d, (r.abs_error_covered + uncovered) / n, static_cast<double>(r.misclassified) / n, r.misclassified});
  }
  return out;
}

template std::vector<DepthError> error_per_depth(const voxel::Volume8&, const AlphaLut&, const Octree&);
template std::vector<DepthError> error_per_depth(const voxel::Volume16&, const AlphaLut&, const Octree&);

}  // namespace rubble::octree
