#include "modes/view_octree.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "rubble/core/clock.hpp"
#include "rubble/octree/alpha_reader.hpp"
#include "rubble/octree/build.hpp"
#include "rubble/octree/inspect.hpp"
#include "rubble/render/render_octree.hpp"

namespace rubble::modes {
namespace {

constexpr const char* kBuilders[] = {"seed-bfs-recursive", "seed-bfs-queue", "seed-dfs", "seed-octants",
                                     "rubble", "rubble-octants"};
constexpr octree::SeedBuilder kSeedBuilders[] = {octree::SeedBuilder::BfsRecursive, octree::SeedBuilder::BfsQueue,
                                                 octree::SeedBuilder::Dfs, octree::SeedBuilder::Octants};

template <class F>
auto with_volume(const scenes::LoadedVolume& v, F&& f) {
  if (v.material) return f(v.material->indices);
  return std::visit([&](const auto& vol) { return f(vol); }, *v.scalar);
}

template <class T>
void clear_below_x(voxel::DenseVolume<T>& v, int cut) {
  const glm::ivec3 d = v.dims();
  auto data = v.mutable_data();
  for (int z = 0; z < d.z; ++z)
    for (int y = 0; y < d.y; ++y)
      std::fill_n(data.begin() + (static_cast<std::ptrdiff_t>(z) * d.y + y) * d.x, cut, T{0});
}

void add_seed_level(render::DebugLines& lines, const octree::SeedNode& n, int level, glm::vec3 dims,
                    const glm::mat4& model, std::size_t& count) {
  if (n.level == level) {
    const glm::vec3 lo = n.centre - 0.5f * n.width, hi = n.centre + 0.5f * n.width;
    lines.add_box(model, glm::min(lo, dims), glm::min(hi, dims), glm::vec4(1.0f, 0.9f, 0.2f, 1.0f));
    ++count;
    return;
  }
  for (const auto& c : n.children)
    if (c) add_seed_level(lines, *c, level, dims, model, count);
}

}  // namespace

std::span<const char* const> view_builder_names() { return kBuilders; }

octree::AlphaLut view_alpha_lut(const scenes::LoadedVolume& volume, const voxel::TransferFunction& tf) {
  if (volume.material) return octree::AlphaLut::solid8();
  return voxel::bit_depth(*volume.scalar) == 16 ? octree::AlphaLut::from_transfer_function16(tf)
                                                : octree::AlphaLut::from_transfer_function8(tf);
}

PanelOctree build_panel_octree(const scenes::LoadedVolume& volume, const octree::AlphaLut& lut, int index, int depth,
                               float threshold) {
  PanelOctree out;
  index = std::clamp(index, 0, static_cast<int>(std::size(kBuilders)) - 1);
  out.builder = kBuilders[index];
  const std::int64_t start = now_ns();
  with_volume(volume, [&](const auto& vol) {
    if (index < 4) {
      out.seed = octree::build_seed_octree(vol, lut, {depth, threshold, octree::SubdivisionRule::Study},
                                           kSeedBuilders[index]);
    } else {
      const octree::BuildSettings s{depth, threshold, octree::SubdivisionRule::Exact};
      out.tree = index == 4 ? octree::build_octree(vol, lut, s) : octree::build_octree_octants(vol, lut, s);
    }
  });
  out.build_ms = ns_to_ms(now_ns() - start);
  if (out.seed) {
    out.nodes = out.seed->node_count;
    out.bytes = out.seed->bytes();
    out.depth = out.seed->depth;
  } else {
    out.nodes = out.tree->nodes.size() + out.tree->bricks.size();
    out.bytes = out.tree->bytes();
    out.depth = out.tree->depth;
  }
  return out;
}

octree::OctreeSource octree_source(const scenes::LoadedVolume& volume, const octree::AlphaLut& lut) {
  return {with_volume(volume, [](const auto& vol) { return octree::volume_hash(vol); }), lut.hash()};
}

Result<PanelOctree> load_panel_octree(const std::string& path, const scenes::LoadedVolume& volume,
                                      const octree::AlphaLut& lut) {
  const std::int64_t start = now_ns();
  RUBBLE_TRY(octree::Octree tree, octree::load_octree(path, octree_source(volume, lut)));
  PanelOctree out;
  out.builder = std::filesystem::path(path).filename().string();
  out.build_ms = ns_to_ms(now_ns() - start);
  out.nodes = tree.nodes.size() + tree.bricks.size();
  out.bytes = tree.bytes();
  out.depth = tree.depth;
  out.tree = std::move(tree);
  return out;
}

Result<OctreeOnly> load_octree_only(const std::string& path) {
  const std::int64_t start = now_ns();
  RUBBLE_TRY(octree::Octree tree, octree::load_octree(path));
  // A few bytes can claim any dims (one filled root is a valid 1024^3 tree): the dense volume
  // drawn from it is counted before it is made.
  const std::uint64_t voxels = static_cast<std::uint64_t>(tree.dims.x) * static_cast<std::uint64_t>(tree.dims.y) *
                               static_cast<std::uint64_t>(tree.dims.z);
  if (voxels > kMaxOctreeOnlyVoxels)
    return make_error(path, ": an octree of ", voxel::dims_string(tree.dims),
                      " is drawn on its own from a volume of as many voxels (", voxels, "), over the limit of ",
                      kMaxOctreeOnlyVoxels, " (2^28); view it with its volume FILE");
  if (!tree.complete) return make_error(path, ": holds a partial octree (levels 0..", tree.ready_level, " only)");
  OctreeOnly out;
  RUBBLE_TRY(voxel::Volume8 indices, voxel::Volume8::create(tree.dims));
  const std::vector<std::uint8_t> drawn = octree::drawn_voxels(tree);
  std::copy(drawn.begin(), drawn.end(), indices.mutable_data().begin());
  voxel::MaterialVolume m{std::move(indices), {}, std::filesystem::path(path).filename().string()};
  m.palette.size = 2;
  m.palette.colours[1] = {200, 190, 170, 255};
  out.volume.material = std::move(m);
  out.panel.builder = std::filesystem::path(path).filename().string();
  out.panel.build_ms = ns_to_ms(now_ns() - start);
  out.panel.nodes = tree.nodes.size() + tree.bricks.size();
  out.panel.bytes = tree.bytes();
  out.panel.depth = tree.depth;
  out.panel.tree = std::move(tree);
  return out;
}

std::size_t add_panel_level(render::DebugLines& lines, const PanelOctree& built, int level, const glm::mat4& model) {
  if (built.tree) return render::add_octree_level(lines, *built.tree, level, model);
  std::size_t count = 0;
  if (built.seed && built.seed->root)
    add_seed_level(lines, *built.seed->root, std::clamp(level, 0, built.seed->depth), glm::vec3(built.seed->dims),
                   model, count);
  return count;
}

std::shared_ptr<const voxel::Volume8> render_mask(const scenes::LoadedVolume& volume, render::RenderMode mode,
                                                  const voxel::TransferFunction& tf, float iso_normalised) {
  if (volume.material) {
    auto mask = std::make_shared<voxel::Volume8>(volume.material->indices);
    for (auto& v : mask->mutable_data()) v = v != 0 ? 1 : 0;
    return mask;
  }
  return std::make_shared<voxel::Volume8>(render::scalar_render_mask(*volume.scalar, mode, tf, iso_normalised));
}

std::unique_ptr<octree::ProgressiveBuild> start_render_build(std::shared_ptr<const voxel::Volume8> mask) {
  auto lut = std::make_shared<const octree::AlphaLut>(octree::AlphaLut::solid8());
  auto reader = std::make_shared<octree::SnapshotAlphaReader<std::uint8_t>>(std::move(mask), std::move(lut));
  return std::make_unique<octree::ProgressiveBuild>(std::move(reader), octree::BuildSettings{});
}

scenes::LoadedVolume clipped_along_x(const scenes::LoadedVolume& volume, float percent) {
  scenes::LoadedVolume out = volume;
  const int cut = std::clamp(static_cast<int>(std::floor(percent / 100.0f * static_cast<float>(volume.dims().x))), 0,
                             volume.dims().x);
  if (cut == 0) return out;
  if (out.material)
    clear_below_x(out.material->indices, cut);
  else
    std::visit([&](auto& vol) { clear_below_x(vol, cut); }, *out.scalar);
  return out;
}

}  // namespace rubble::modes
