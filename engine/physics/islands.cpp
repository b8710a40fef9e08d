#include "rubble/physics/islands.hpp"

#include <algorithm>
#include <array>
#include <limits>

namespace rubble::physics {

void find_islands(const voxel::Volume8& volume, const voxel::DirtyBox& anchor_in, IslandMap& out) {
  const glm::ivec3 d = volume.dims();
  const voxel::DirtyBox anchor = anchor_in.clamped(d);
  const auto data = volume.data();
  // The buffer keeps the largest size seen, so a later local pass on a bigger object need not
  // grow (and zero) it; the whole-object pass clears only this volume's part.
  if (out.labels.size() < data.size()) out.labels.resize(data.size());
  std::fill(out.labels.begin(), out.labels.begin() + static_cast<std::ptrdiff_t>(data.size()), 0u);
  out.islands.clear();
  const std::size_t sx = 1, sy = static_cast<std::size_t>(d.x),
                    sz = static_cast<std::size_t>(d.x) * d.y;
  for (std::size_t seed = 0; seed < data.size(); ++seed) {
    if (data[seed] == 0 || out.labels[seed] != 0) continue;
    Island island;
    island.label = static_cast<std::uint32_t>(out.islands.size() + 1);
    out.labels[seed] = island.label;
    out.stack.clear();
    out.stack.push_back(static_cast<std::uint32_t>(seed));
    bool first = true;
    while (!out.stack.empty()) {
      const std::size_t i = out.stack.back();
      out.stack.pop_back();
      const int x = static_cast<int>(i % sy);
      const int y = static_cast<int>((i / sy) % static_cast<std::size_t>(d.y));
      const int z = static_cast<int>(i / sz);
      const glm::ivec3 p(x, y, z);
      ++island.voxels;
      if (first) {
        island.bounds = {p, p + 1};
        first = false;
      } else {
        island.bounds.min = glm::min(island.bounds.min, p);
        island.bounds.max = glm::max(island.bounds.max, p + 1);
      }
      if (!island.anchored && anchor.contains(p)) island.anchored = true;
      auto visit = [&](bool inside, std::size_t j) {
        if (inside && data[j] != 0 && out.labels[j] == 0) {
          out.labels[j] = island.label;
          out.stack.push_back(static_cast<std::uint32_t>(j));
        }
      };
      visit(x > 0, i - sx);
      visit(x + 1 < d.x, i + sx);
      visit(y > 0, i - sy);
      visit(y + 1 < d.y, i + sy);
      visit(z > 0, i - sz);
      visit(z + 1 < d.z, i + sz);
    }
    out.islands.push_back(island);
  }
  // Never lowered: labels past this volume's part may be from a local pass on a bigger one.
  out.next_label = std::max(out.next_label, static_cast<std::uint32_t>(out.islands.size() + 1));
}

namespace {

// The state of one find_detached_islands pass.
class LocalFlood {
 public:
  LocalFlood(const voxel::Volume8& volume, const std::optional<voxel::DirtyBox>& anchor,
             IslandMap& out, std::uint32_t base)
      : v_(volume), data_(volume.data()), d_(volume.dims()), out_(out), s_(out.local),
        base_(base), sy_(static_cast<std::size_t>(d_.x)),
        sz_(static_cast<std::size_t>(d_.x) * static_cast<std::size_t>(d_.y)) {
    if (anchor) {
      has_anchor_ = true;
      anchor_ = anchor->clamped(d_);
      directed_ = !anchor_.empty();
    }
  }

  // Labels a seed as a new group of its own.
  void add_seed(std::uint32_t i) {
    const auto g = static_cast<std::uint32_t>(s_.groups.size());
    FloodGroup group;
    group.parent = g;
    group.first = std::numeric_limits<std::uint32_t>::max();
    s_.groups.push_back(group);
    out_.labels[i] = base_ + g;
    s_.seeds.push_back(i);
  }

  // Joins face-adjacent seeds, then gives each root a work list with its seeds.
  void start() {
    for (std::uint32_t i : s_.seeds) {
      const glm::ivec3 p = coords(i);
      const std::uint32_t g = out_.labels[i] - base_;
      if (p.x + 1 < d_.x && mine(i + 1)) join(g, out_.labels[i + 1] - base_);
      if (p.y + 1 < d_.y && mine(i + sy_)) join(g, out_.labels[i + sy_] - base_);
      if (p.z + 1 < d_.z && mine(i + sz_)) join(g, out_.labels[i + sz_] - base_);
    }
    std::size_t used = 0;
    for (std::uint32_t i : s_.seeds) {
      const std::uint32_t r = find(out_.labels[i] - base_);
      FloodGroup& g = s_.groups[r];
      if (g.turn == 0) {
        g.turn = 1;
        if (used == s_.frontiers.size()) s_.frontiers.emplace_back();
        g.frontier = static_cast<std::uint32_t>(used++);
        s_.frontiers[g.frontier].clear();
        s_.active.push_back(r);
      }
      s_.frontiers[g.frontier].push_back(i);
    }
  }

  // Round-robin until the floods that are left decide the answer.
  void run(int per_turn) {
    const std::size_t stop_at = has_anchor_ ? 0 : 1;
    std::uint32_t turn = 1;
    while (s_.active.size() > stop_at) {
      ++turn;
      s_.next_active.clear();
      for (std::uint32_t g : s_.active) {
        std::uint32_t r = find(g);
        if (s_.groups[r].turn == turn) continue;  // already had its turn this round
        r = flood(r, static_cast<std::uint64_t>(per_turn), std::numeric_limits<std::uint64_t>::max());
        FloodGroup& root = s_.groups[r];
        if (root.turn != turn && live(root)) {
          root.turn = turn;
          s_.next_active.push_back(r);
        }
      }
      // Entries merged away after their own turn this round are not roots any more.
      std::size_t k = 0;
      for (std::uint32_t g : s_.next_active)
        if (s_.groups[g].parent == g) s_.next_active[k++] = g;
      s_.next_active.resize(k);
      std::swap(s_.active, s_.next_active);
    }
    if (has_anchor_) return;
    // Props: the one flood still running stays the body if it is already the largest piece.
    std::uint64_t largest = 0;
    bool any_finished = false;
    for (std::uint32_t g = 0; g < s_.groups.size(); ++g)
      if (s_.groups[g].parent == g && !live(s_.groups[g])) {
        largest = std::max(largest, s_.groups[g].voxels);
        any_finished = true;
      }
    if (!s_.active.empty()) {
      std::uint32_t r = s_.active[0];
      if (any_finished && s_.groups[r].voxels <= largest)
        r = flood(r, std::numeric_limits<std::uint64_t>::max(), largest + 1);
      survivor_ = live(s_.groups[r]) ? static_cast<std::int64_t>(r) : -1;
    }
    if (survivor_ < 0) {  // every piece exhausted: the largest stays, the first of equals
      for (std::uint32_t g = 0; g < s_.groups.size(); ++g) {
        const FloodGroup& c = s_.groups[g];
        if (c.parent != g) continue;
        if (survivor_ < 0) {
          survivor_ = g;
          continue;
        }
        const FloodGroup& best = s_.groups[static_cast<std::size_t>(survivor_)];
        if (c.voxels > best.voxels || (c.voxels == best.voxels && c.first < best.first))
          survivor_ = g;
      }
    }
  }

  // Every exhausted, unanchored group other than the survivor, relabelled to its root's label.
  void report() {
    for (std::uint32_t g = 0; g < s_.groups.size(); ++g) {
      const FloodGroup& c = s_.groups[g];
      if (c.parent != g || c.anchored || live(c) || static_cast<std::int64_t>(g) == survivor_) continue;
      const std::uint32_t label = base_ + g;
      const voxel::DirtyBox& b = c.bounds;
      for (int z = b.min.z; z < b.max.z; ++z)
        for (int y = b.min.y; y < b.max.y; ++y)
          for (int x = b.min.x; x < b.max.x; ++x) {
            const std::size_t i = v_.index(x, y, z);
            const std::uint32_t l = out_.labels[i];
            if (l != label && mine(i) && find(l - base_) == g) out_.labels[i] = label;
          }
      Island island;
      island.label = label;
      island.voxels = c.voxels;
      island.bounds = b;
      out_.islands.push_back(island);
    }
    // find_islands' order: by the island's first voxel in raster order.
    std::sort(out_.islands.begin(), out_.islands.end(), [&](const Island& a, const Island& b) {
      return s_.groups[a.label - base_].first < s_.groups[b.label - base_].first;
    });
  }

  std::uint64_t visited() const { return visited_; }
  std::uint32_t group_count() const { return static_cast<std::uint32_t>(s_.groups.size()); }

 private:
  glm::ivec3 coords(std::size_t i) const {
    return {static_cast<int>(i % sy_), static_cast<int>((i / sy_) % static_cast<std::size_t>(d_.y)),
            static_cast<int>(i / sz_)};
  }
  bool mine(std::size_t i) const { return out_.labels[i] >= base_; }
  // Still flooding: neither anchored nor exhausted (roots only).
  bool live(const FloodGroup& g) const { return !g.anchored && !s_.frontiers[g.frontier].empty(); }

  std::uint32_t find(std::uint32_t g) {
    std::uint32_t r = g;
    while (s_.groups[r].parent != r) r = s_.groups[r].parent;
    while (s_.groups[g].parent != r) {
      const std::uint32_t next = s_.groups[g].parent;
      s_.groups[g].parent = r;
      g = next;
    }
    return r;
  }
  // Before start(): seeds only, no work lists yet.
  void join(std::uint32_t a, std::uint32_t b) {
    a = find(a);
    b = find(b);
    if (a != b) s_.groups[std::max(a, b)].parent = std::min(a, b);
  }
  // While flooding: the root keeps the longer work list, the other's is appended.
  std::uint32_t unite(std::uint32_t a, std::uint32_t b) {
    FloodGroup* ga = &s_.groups[a];
    FloodGroup* gb = &s_.groups[b];
    if (s_.frontiers[ga->frontier].size() < s_.frontiers[gb->frontier].size()) {
      std::swap(a, b);
      std::swap(ga, gb);
    }
    gb->parent = a;
    ga->voxels += gb->voxels;
    ga->bounds = ga->bounds.merged(gb->bounds);
    ga->first = std::min(ga->first, gb->first);
    ga->anchored = ga->anchored || gb->anchored;
    auto& fa = s_.frontiers[ga->frontier];
    auto& fb = s_.frontiers[gb->frontier];
    fa.insert(fa.end(), fb.begin(), fb.end());
    fb.clear();
    if (ga->anchored) fa.clear();
    return a;
  }

  // Pops up to `budget` voxels of root r's flood (stopping once it has `enough` voxels);
  // returns the root afterwards (joins may change it).
  std::uint32_t flood(std::uint32_t r, std::uint64_t budget, std::uint64_t enough);

  const voxel::Volume8& v_;
  std::span<const std::uint8_t> data_;
  glm::ivec3 d_;
  IslandMap& out_;
  LocalFloodScratch& s_;
  std::uint32_t base_;
  std::size_t sy_, sz_;
  bool has_anchor_ = false;
  bool directed_ = false;  // a non-empty anchor to dive toward
  voxel::DirtyBox anchor_;
  std::uint64_t visited_ = 0;
  std::int64_t survivor_ = -1;
};

std::uint32_t LocalFlood::flood(std::uint32_t r, std::uint64_t budget, std::uint64_t enough) {
  FloodGroup* g = &s_.groups[r];
  std::vector<std::uint32_t>* f = &s_.frontiers[g->frontier];
  std::uint32_t own = base_ + r;  // the label this flood writes
  bool stop = false;              // joined an anchored flood
  // A solid neighbour j: label it for this flood, or join the flood that holds it.
  auto visit = [&](std::size_t j) {
    if (data_[j] == 0) return;
    const std::uint32_t l = out_.labels[j];
    if (l == own) return;
    if (l < base_) {
      out_.labels[j] = own;
      f->push_back(static_cast<std::uint32_t>(j));
      return;
    }
    const std::uint32_t other = find(l - base_);
    if (other == r) return;
    r = unite(r, other);
    g = &s_.groups[r];
    f = &s_.frontiers[g->frontier];
    own = base_ + r;
    stop = g->anchored;
  };
  for (std::uint64_t n = 0; n < budget; ++n) {
    if (g->anchored || g->voxels >= enough || f->empty()) break;
    const std::uint32_t i = f->back();  // depth first: dives toward the anchor (walls)
    f->pop_back();
    const glm::ivec3 p = coords(i);
    ++visited_;
    if (g->voxels++ == 0) {
      g->bounds = {p, p + 1};
    } else {
      g->bounds.min = glm::min(g->bounds.min, p);
      g->bounds.max = glm::max(g->bounds.max, p + 1);
    }
    g->first = std::min(g->first, i);
    if (has_anchor_ && anchor_.contains(p)) {
      g->anchored = true;
      f->clear();
      break;
    }
    // Neighbour k = 0..5: -x +x -y +y -z +z.
    auto go = [&](int k) {
      switch (k) {
        case 0: if (p.x > 0) visit(i - 1); break;
        case 1: if (p.x + 1 < d_.x) visit(i + 1); break;
        case 2: if (p.y > 0) visit(i - sy_); break;
        case 3: if (p.y + 1 < d_.y) visit(i + sy_); break;
        case 4: if (p.z > 0) visit(i - sz_); break;
        default: if (p.z + 1 < d_.z) visit(i + sz_); break;
      }
      return stop;
    };
    if (!directed_) {
      if (go(0) || go(1) || go(2) || go(3) || go(4) || go(5)) break;
      continue;
    }
    // Walls: neighbours toward the anchor are pushed last, so popped first, the one along the
    // axis with the farthest to go on top.
    const glm::ivec3 delta = glm::clamp(p, anchor_.min, anchor_.max - 1) - p;
    std::array<int, 3> toward{};
    std::array<int, 3> far{};
    int n_toward = 0;
    bool joined = false;
    for (int a = 0; a < 3 && !joined; ++a) {
      const int dv = delta[a];
      if (dv == 0) {
        joined = go(2 * a) || go(2 * a + 1);
        continue;
      }
      const int k_toward = dv < 0 ? 2 * a : 2 * a + 1;
      joined = go(k_toward ^ 1);
      // Insertion by distance still to go, nearest first.
      int at = n_toward++;
      const int dist = dv < 0 ? -dv : dv;
      while (at > 0 && far[static_cast<std::size_t>(at - 1)] > dist) {
        toward[static_cast<std::size_t>(at)] = toward[static_cast<std::size_t>(at - 1)];
        far[static_cast<std::size_t>(at)] = far[static_cast<std::size_t>(at - 1)];
        --at;
      }
      toward[static_cast<std::size_t>(at)] = k_toward;
      far[static_cast<std::size_t>(at)] = dist;
    }
    for (int t = 0; t < n_toward && !joined; ++t) joined = go(toward[static_cast<std::size_t>(t)]);
    if (joined) break;
  }
  return r;
}

}  // namespace

DetachStats find_detached_islands(const voxel::Volume8& volume, const voxel::DirtyBox& carved_in,
                                  const std::optional<voxel::DirtyBox>& anchor, IslandMap& out,
                                  int voxels_per_turn) {
  DetachStats stats;
  out.islands.clear();
  const glm::ivec3 d = volume.dims();
  const auto data = volume.data();
  if (out.labels.size() < data.size()) out.labels.resize(data.size(), 0);
  const voxel::DirtyBox carved = carved_in.clamped(d);
  if (carved.empty()) return stats;
  const voxel::DirtyBox grown = voxel::DirtyBox{carved.min - 1, carved.max + 1}.clamped(d);
  // Every seed may become a group, each with its own label: restart the labels before the
  // counter could wrap (the only time the buffer is cleared in full).
  const auto most = static_cast<std::uint64_t>(grown.voxel_count());
  if (out.next_label == 0 ||
      most + out.next_label >= std::numeric_limits<std::uint32_t>::max()) {
    std::fill(out.labels.begin(), out.labels.end(), 0u);
    out.next_label = 1;
  }
  const std::uint32_t base = out.next_label;
  LocalFloodScratch& s = out.local;
  s.groups.clear();
  s.seeds.clear();
  s.active.clear();
  LocalFlood flood(volume, anchor, out, base);
  const std::size_t sy = static_cast<std::size_t>(d.x), sz = sy * static_cast<std::size_t>(d.y);
  auto carved_empty = [&](glm::ivec3 q, std::size_t j) { return carved.contains(q) && data[j] == 0; };
  for (int z = grown.min.z; z < grown.max.z; ++z)
    for (int y = grown.min.y; y < grown.max.y; ++y)
      for (int x = grown.min.x; x < grown.max.x; ++x) {
        const std::size_t i = volume.index(x, y, z);
        if (data[i] == 0) continue;
        const glm::ivec3 p(x, y, z);
        if (carved_empty(p - glm::ivec3(1, 0, 0), i - 1) || carved_empty(p + glm::ivec3(1, 0, 0), i + 1) ||
            carved_empty(p - glm::ivec3(0, 1, 0), i - sy) || carved_empty(p + glm::ivec3(0, 1, 0), i + sy) ||
            carved_empty(p - glm::ivec3(0, 0, 1), i - sz) || carved_empty(p + glm::ivec3(0, 0, 1), i + sz))
          flood.add_seed(static_cast<std::uint32_t>(i));
      }
  stats.seeds = s.seeds.size();
  flood.start();
  stats.groups = s.active.size();
  flood.run(std::max(1, voxels_per_turn));
  flood.report();
  out.next_label = base + flood.group_count();
  stats.visited = flood.visited();
  return stats;
}

voxel::MaterialVolume crop_island(const voxel::MaterialVolume& source, const IslandMap& map,
                                  const Island& island) {
  voxel::MaterialVolume result;
  result.palette = source.palette;
  result.name = source.name;
  const glm::ivec3 size = island.bounds.size();
  auto created = voxel::Volume8::create(size, source.indices.spacing());
  RUBBLE_ASSERT(created.ok(), "crop_island: an island is never larger than its source");
  result.indices = std::move(created).value();
  auto dst = result.indices.mutable_data();
  const auto src = source.indices.data();
  for (int z = 0; z < size.z; ++z)
    for (int y = 0; y < size.y; ++y)
      for (int x = 0; x < size.x; ++x) {
        const glm::ivec3 p = island.bounds.min + glm::ivec3(x, y, z);
        const std::size_t i = source.indices.index(p.x, p.y, p.z);
        if (map.labels[i] == island.label) dst[result.indices.index(x, y, z)] = src[i];
      }
  return result;
}

voxel::DirtyBox erase_island(voxel::Volume8& volume, const IslandMap& map, const Island& island) {
  auto data = volume.mutable_data();
  const voxel::DirtyBox& b = island.bounds;
  for (int z = b.min.z; z < b.max.z; ++z)
    for (int y = b.min.y; y < b.max.y; ++y)
      for (int x = b.min.x; x < b.max.x; ++x) {
        const std::size_t i = volume.index(x, y, z);
        if (map.labels[i] == island.label) data[i] = 0;
      }
  return b;
}

}  // namespace rubble::physics
