#include "rubble/octree/seed_octree.hpp"

#include <algorithm>
#include <atomic>
#include <queue>
#include <thread>

#include <glm/common.hpp>

namespace rubble::octree {
namespace {

template <class T>
struct SeedContext {
  const voxel::DenseVolume<T>& volume;
  const AlphaLut& alpha;
  int depth;
  float threshold;
  std::atomic<std::size_t> nodes{0};
};

glm::ivec3 octant_offset(int i) { return {i & 1, (i >> 1) & 1, (i >> 2) & 1}; }

// Sum of alpha over the cell [origin, origin + size)^3, clipped to the volume: the study
// recomputes every node's average from its voxels.
template <class T>
std::uint64_t cell_alpha_sum(const SeedContext<T>& ctx, glm::ivec3 origin, int size) {
  const glm::ivec3 d = ctx.volume.dims();
  const glm::ivec3 hi = glm::min(origin + size, d);
  std::uint64_t sum = 0;
  const auto data = ctx.volume.data();
  for (int z = origin.z; z < hi.z; ++z)
    for (int y = origin.y; y < hi.y; ++y) {
      const std::size_t row = ctx.volume.index(0, y, z);
      for (int x = origin.x; x < hi.x; ++x) sum += ctx.alpha(data[row + static_cast<std::size_t>(x)]);
    }
  return sum;
}

glm::ivec3 origin_of(const SeedNode& n) { return glm::ivec3(n.centre - n.width * 0.5f); }

// Applies the study's two rules to one node: decides whether it is subdivided and creates the
// children whose average alpha is above the threshold.
template <class T>
void expand(SeedContext<T>& ctx, SeedNode& node) {
  node.subdivided = false;
  if (node.level >= ctx.depth) return;
  const int half = static_cast<int>(node.width) / 2;
  const glm::ivec3 origin = origin_of(node);
  std::array<std::uint64_t, 8> sums;
  for (int i = 0; i < 8; ++i) sums[static_cast<std::size_t>(i)] = cell_alpha_sum(ctx, origin + octant_offset(i) * half, half);
  if (std::all_of(sums.begin(), sums.end(), [&](std::uint64_t s) { return s == sums[0]; })) return;
  node.subdivided = true;
  const std::uint64_t count = static_cast<std::uint64_t>(half) * half * half;
  for (int i = 0; i < 8; ++i) {
    const std::uint64_t s = sums[static_cast<std::size_t>(i)];
    if (!exists_at(s, count, ctx.threshold)) continue;
    auto child = std::make_unique<SeedNode>();
    child->width = static_cast<float>(half);
    child->centre = glm::vec3(origin + octant_offset(i) * half) + child->width * 0.5f;
    child->level = node.level + 1;
    child->alpha_sum = s;
    child->average = static_cast<float>(static_cast<double>(s) / (255.0 * static_cast<double>(count)));
    node.children[static_cast<std::size_t>(i)] = std::move(child);
    ctx.nodes.fetch_add(1, std::memory_order_relaxed);
  }
}

template <class T>
void build_bfs_recursive(SeedContext<T>& ctx, const std::vector<SeedNode*>& level_nodes) {
  if (level_nodes.empty()) return;
  std::vector<SeedNode*> next;
  for (SeedNode* n : level_nodes) {
    expand(ctx, *n);
    for (auto& c : n->children)
      if (c) next.push_back(c.get());
  }
  build_bfs_recursive(ctx, next);
}

template <class T>
void build_bfs_queue(SeedContext<T>& ctx, SeedNode* root) {
  std::queue<SeedNode*> queue;
  queue.push(root);
  while (!queue.empty()) {
    SeedNode* n = queue.front();
    queue.pop();
    expand(ctx, *n);
    for (auto& c : n->children)
      if (c) queue.push(c.get());
  }
}

template <class T>
void build_dfs(SeedContext<T>& ctx, SeedNode* node) {
  expand(ctx, *node);
  for (auto& c : node->children)
    if (c) build_dfs(ctx, c.get());
}

}  // namespace

const char* seed_builder_name(SeedBuilder b) {
  switch (b) {
    case SeedBuilder::BfsRecursive: return "seed-bfs-recursive";
    case SeedBuilder::BfsQueue: return "seed-bfs-queue";
    case SeedBuilder::Dfs: return "seed-dfs";
    case SeedBuilder::Octants: return "seed-octants";
  }
  return "?";
}

template <class T>
SeedOctree build_seed_octree(const voxel::DenseVolume<T>& volume, const AlphaLut& alpha,
                             const BuildSettings& settings, SeedBuilder builder) {
  RUBBLE_ASSERT(alpha.bits() == 8 * static_cast<int>(sizeof(T)), "AlphaLut bit depth must match the volume");
  RUBBLE_ASSERT(settings.rule == SubdivisionRule::Study, "the seed builders implement the study's rule only");
  SeedOctree tree;
  tree.dims = volume.dims();
  tree.max_level = max_level_for(volume.dims());
  tree.depth = settings.depth < 0 ? tree.max_level : std::min(settings.depth, tree.max_level);
  tree.threshold = settings.threshold;
  SeedContext<T> ctx{volume, alpha, tree.depth, settings.threshold};

  const int side = 1 << tree.max_level;
  tree.root = std::make_unique<SeedNode>();
  tree.root->width = static_cast<float>(side);
  tree.root->centre = glm::vec3(tree.root->width * 0.5f);
  tree.root->alpha_sum = cell_alpha_sum(ctx, glm::ivec3(0), side);
  const double count = static_cast<double>(side) * side * side;
  tree.root->average = static_cast<float>(static_cast<double>(tree.root->alpha_sum) / (255.0 * count));
  ctx.nodes = 1;

  switch (builder) {
    case SeedBuilder::BfsRecursive: build_bfs_recursive(ctx, {tree.root.get()}); break;
    case SeedBuilder::BfsQueue: build_bfs_queue(ctx, tree.root.get()); break;
    case SeedBuilder::Dfs: build_dfs(ctx, tree.root.get()); break;
    case SeedBuilder::Octants: {
      expand(ctx, *tree.root);
      // The study's own thread model, which this builder measures: one thread per root octant
      // beside the calling one (9 in all), not the pool (core/parallel.hpp).
      std::vector<std::thread> workers;
      for (auto& c : tree.root->children)
        if (c) workers.emplace_back([&ctx, node = c.get()] { build_dfs(ctx, node); });
      for (auto& w : workers) w.join();
      break;
    }
  }
  tree.node_count = ctx.nodes.load();
  return tree;
}

template SeedOctree build_seed_octree(const voxel::Volume8&, const AlphaLut&, const BuildSettings&, SeedBuilder);
template SeedOctree build_seed_octree(const voxel::Volume16&, const AlphaLut&, const BuildSettings&, SeedBuilder);

}  // namespace rubble::octree
