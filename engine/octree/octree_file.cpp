#include "rubble/octree/octree_file.hpp"

#include <cmath>
#include <cstring>

#include "rubble/core/file.hpp"
#include "rubble/core/hash.hpp"

namespace rubble::octree {
namespace {

constexpr char kMagic[8] = {'R', 'B', 'L', 'O', 'C', 'T', 'R', 'E'};
constexpr std::uint64_t kMaxFileBytes = 4ull << 30;

#pragma pack(push, 1)
struct Header {
  char magic[8];
  std::uint32_t version;
  std::int32_t dims[3];
  std::int32_t max_level;
  std::int32_t depth;
  float threshold;
  std::uint8_t root_subdivided;
  std::uint8_t rule;  // SubdivisionRule
  std::uint8_t root_filled;
  std::uint8_t reserved;
  std::uint64_t volume_hash;
  std::uint64_t alpha_hash;
  std::uint64_t volume_version;
  std::uint32_t node_levels;
  std::uint32_t reserved2;
  std::uint64_t node_count;
  std::uint64_t brick_count;
};
#pragma pack(pop)

template <class V>
void append(std::vector<std::uint8_t>& out, const V* data, std::size_t count) {
  // resize + memcpy: GCC 12 warns falsely (stringop-overflow) on vector::insert here.
  const std::size_t at = out.size(), bytes = count * sizeof(V);
  out.resize(at + bytes);
  if (bytes > 0) std::memcpy(out.data() + at, data, bytes);
}

// Checks the structure: every child range lies in the next level, every brick index in range.
Result<void> validate_structure(const Octree& t, std::string_view name) {
  if (t.level_begin.front() != 0 || t.level_begin.back() != t.nodes.size() || t.level_begin[1] != 1)
    return make_error(name, ": level offsets do not match the node count");
  for (std::size_t i = 1; i < t.level_begin.size(); ++i)
    if (t.level_begin[i] <= t.level_begin[i - 1])
      return make_error(name, ": level ", i - 1, " is empty or out of order");
  const bool bricked = t.uses_bricks();
  std::uint64_t bricks_used = 0;
  for (int d = 0; d < t.node_levels; ++d) {
    const bool brick_level = bricked && d == t.node_levels - 1;
    const std::uint32_t next_begin = d + 1 < t.node_levels ? t.level_begin[static_cast<std::size_t>(d) + 1] : 0;
    std::uint32_t expected_child = next_begin;
    for (std::uint32_t j = t.level_begin[static_cast<std::size_t>(d)]; j < t.level_begin[static_cast<std::size_t>(d) + 1]; ++j) {
      const Node& n = t.nodes[j];
      if ((n.leaf_mask & ~n.child_mask) != 0) return make_error(name, ": node ", j, " has leaf bits without children");
      if (brick_level) {
        if (n.leaf_mask == n.child_mask) {
          if (n.first_child != kNoBrick) return make_error(name, ": node ", j, " points at a brick it does not need");
          continue;
        }
        if (n.first_child != bricks_used) return make_error(name, ": node ", j, " has brick index ", n.first_child, ", expected ", bricks_used);
        ++bricks_used;
        continue;
      }
      const auto kids = static_cast<std::uint32_t>(__builtin_popcount(n.child_mask));
      if (kids == 0) continue;
      if (d + 1 >= t.node_levels || n.first_child != expected_child)
        return make_error(name, ": node ", j, " has first child ", n.first_child, ", expected ", expected_child);
      expected_child += kids;
    }
    if (!brick_level && d + 1 < t.node_levels && expected_child != t.level_begin[static_cast<std::size_t>(d) + 2])
      return make_error(name, ": level ", d + 1, " holds ", t.level_begin[static_cast<std::size_t>(d) + 2] - next_begin,
                        " nodes but its parents have ", expected_child - next_begin, " children");
  }
  if (bricks_used != t.bricks.size()) return make_error(name, ": ", t.bricks.size(), " bricks stored, ", bricks_used, " used");
  return success();
}

}  // namespace

template <class T>
std::uint64_t volume_hash(const voxel::DenseVolume<T>& volume) {
  StateHasher h(0x766f6c);
  const glm::ivec3 d = volume.dims();
  h.add(d.x);
  h.add(d.y);
  h.add(d.z);
  h.add_span(volume.data());
  return h.digest();
}
template std::uint64_t volume_hash(const voxel::Volume8&);
template std::uint64_t volume_hash(const voxel::Volume16&);

std::vector<std::uint8_t> serialize_octree(const Octree& tree, const OctreeSource& source) {
  RUBBLE_ASSERT(tree.complete, "only a complete octree can be saved");
  // Files hold the breadth-first layout (format unchanged): an edited tree is laid out again.
  Octree scratch;
  const Octree& t = breadth_first_view(tree, scratch);
  Header h{};
  std::memcpy(h.magic, kMagic, 8);
  h.version = kOctreeFileVersion;
  h.dims[0] = t.dims.x;
  h.dims[1] = t.dims.y;
  h.dims[2] = t.dims.z;
  h.max_level = t.max_level;
  h.depth = t.depth;
  h.threshold = t.threshold;
  h.root_subdivided = t.root_subdivided ? 1 : 0;
  h.rule = static_cast<std::uint8_t>(t.rule);
  h.root_filled = t.root_filled ? 1 : 0;
  h.volume_hash = source.volume_hash;
  h.alpha_hash = source.alpha_hash;
  h.volume_version = t.volume_version;
  h.node_levels = static_cast<std::uint32_t>(t.node_levels);
  h.node_count = t.nodes.size();
  h.brick_count = t.bricks.size();
  std::vector<std::uint8_t> out;
  append(out, &h, 1);
  append(out, t.level_begin.data(), t.level_begin.size());
  append(out, t.nodes.data(), t.nodes.size());
  append(out, t.bricks.data(), t.bricks.size());
  const std::uint64_t checksum = hash_bytes(out.data(), out.size());
  append(out, &checksum, 1);
  return out;
}

Result<Octree> parse_octree(std::span<const std::uint8_t> bytes, std::string_view name,
                            const std::optional<OctreeSource>& expected) {
  if (bytes.size() < sizeof(Header) + 8)
    return make_error(name, ": too short for an octree file (", bytes.size(), " bytes)");
  Header h;
  std::memcpy(&h, bytes.data(), sizeof h);
  if (std::memcmp(h.magic, kMagic, 8) != 0) return make_error(name, ": not a Rubble octree file (bad magic)");
  if (h.version == 1)
    return make_error(name, ": octree format version 1 was written under the 2011 study's subdivision rule, which "
                      "draws symmetric objects as blocks; this build reads version ", kOctreeFileVersion,
                      " only: rebuild the octree from its volume and save it again");
  if (h.version != kOctreeFileVersion)
    return make_error(name, ": octree format version ", h.version, " is not supported (this build reads ", kOctreeFileVersion, ")");
  std::uint64_t stored = 0;
  std::memcpy(&stored, bytes.data() + bytes.size() - 8, 8);
  if (hash_bytes(bytes.data(), bytes.size() - 8) != stored) return make_error(name, ": checksum mismatch (the file is corrupt)");

  Octree t;
  t.dims = {h.dims[0], h.dims[1], h.dims[2]};
  if (auto ok = voxel::check_volume_dims(t.dims, 1, {}, name); !ok) return ok.error();
  t.max_level = h.max_level;
  if (t.max_level != max_level_for(t.dims)) return make_error(name, ": level count ", h.max_level, " does not fit dims ", voxel::dims_string(t.dims));
  if (h.depth < 0 || h.depth > t.max_level) return make_error(name, ": depth ", h.depth, " is outside 0..", t.max_level);
  t.depth = h.depth;
  if (!std::isfinite(h.threshold) || h.threshold < 0.0f || h.threshold > 1.0f) return make_error(name, ": threshold ", h.threshold, " is outside 0..1");
  t.threshold = h.threshold;
  if (h.root_subdivided > 1) return make_error(name, ": root flag ", int(h.root_subdivided), " is not 0 or 1");
  t.root_subdivided = h.root_subdivided != 0;
  if (h.rule > static_cast<std::uint8_t>(SubdivisionRule::Study))
    return make_error(name, ": unknown subdivision rule ", int(h.rule), " (0 exact, 1 study)");
  t.rule = static_cast<SubdivisionRule>(h.rule);
  if (h.root_filled > 1) return make_error(name, ": root filled flag ", int(h.root_filled), " is not 0 or 1");
  t.root_filled = h.root_filled != 0;
  t.volume_version = h.volume_version;
  const int node_levels = t.uses_bricks() ? t.max_level - 1 : t.depth + 1;
  if (h.node_levels != static_cast<std::uint32_t>(node_levels))
    return make_error(name, ": ", h.node_levels, " node levels, expected ", node_levels);
  t.node_levels = node_levels;
  const std::uint64_t payload = bytes.size() - sizeof(Header) - 8;
  const std::uint64_t level_bytes = (static_cast<std::uint64_t>(node_levels) + 1) * 4;
  if (h.node_count > payload / sizeof(Node) || h.brick_count > payload / 8 ||
      level_bytes + h.node_count * sizeof(Node) + h.brick_count * 8 != payload)
    return make_error(name, ": array sizes (", h.node_count, " nodes, ", h.brick_count, " bricks) do not match the file size");
  if (h.node_count == 0) return make_error(name, ": no root node");
  const std::uint8_t* p = bytes.data() + sizeof(Header);
  t.level_begin.resize(static_cast<std::size_t>(node_levels) + 1);
  std::memcpy(t.level_begin.data(), p, level_bytes);
  p += level_bytes;
  t.nodes.resize(h.node_count);
  std::memcpy(t.nodes.data(), p, h.node_count * sizeof(Node));
  p += h.node_count * sizeof(Node);
  t.bricks.resize(h.brick_count);
  // A tree without bricks has no array to copy into (memcpy of a null pointer is undefined).
  if (h.brick_count > 0) std::memcpy(t.bricks.data(), p, h.brick_count * 8);
  if (auto ok = validate_structure(t, name); !ok) return ok.error();
  if (expected) {
    if (expected->volume_hash != h.volume_hash)
      return make_error(name, ": this octree was built from another volume (volume hash differs)");
    if (expected->alpha_hash != h.alpha_hash)
      return make_error(name, ": this octree was built with another transfer function (alpha table hash differs)");
  }
  t.ready_level = node_levels - 1;
  t.complete = true;
  return t;
}

Result<void> save_octree(const std::filesystem::path& path, const Octree& tree, const OctreeSource& source) {
  return write_file_bytes(path, serialize_octree(tree, source));
}

Result<Octree> load_octree(const std::filesystem::path& path, const std::optional<OctreeSource>& expected) {
  RUBBLE_TRY(const auto bytes, read_file_bytes(path, kMaxFileBytes));
  return parse_octree(bytes, path.string(), expected);
}

}  // namespace rubble::octree
