#include "rubble/voxel/vox_io.hpp"

#include <charconv>
#include <cstring>

#include "rubble/core/file.hpp"
#include "vox_scene_walk.hpp"

namespace rubble::voxel {
namespace {

// Bounds-checked little-endian reader over one chunk's content. Every read that would pass
// the end sets `failed` and yields zeros, so parsers check once after a group of reads.
class ByteReader {
 public:
  ByteReader(std::span<const std::uint8_t> bytes, std::size_t base_offset)
      : bytes_(bytes), base_(base_offset) {}

  std::int32_t i32() {
    if (!need(4)) return 0;
    std::uint32_t v;
    std::memcpy(&v, bytes_.data() + pos_, 4);  // .vox is little-endian, as is every host we build for
    pos_ += 4;
    return static_cast<std::int32_t>(v);
  }
  std::uint8_t u8() { return need(1) ? bytes_[pos_++] : 0; }
  std::string string() {
    const std::int32_t n = i32();
    if (n < 0 || !need(static_cast<std::size_t>(n))) {
      failed_ = true;
      return {};
    }
    std::string s(reinterpret_cast<const char*>(bytes_.data() + pos_), static_cast<std::size_t>(n));
    pos_ += static_cast<std::size_t>(n);
    return s;
  }
  // A DICT: count, then key/value string pairs.
  std::map<std::string, std::string> dict() {
    std::map<std::string, std::string> d;
    const std::int32_t n = i32();
    if (n < 0) failed_ = true;
    for (std::int32_t i = 0; i < n && !failed_; ++i) {
      std::string k = string();
      std::string v = string();
      if (!failed_) d[std::move(k)] = std::move(v);
    }
    return d;
  }
  std::size_t remaining() const { return bytes_.size() - pos_; }
  bool failed() const { return failed_; }
  std::size_t offset() const { return base_ + pos_; }

 private:
  bool need(std::size_t n) {
    if (failed_ || bytes_.size() - pos_ < n) {
      failed_ = true;
      return false;
    }
    return true;
  }
  std::span<const std::uint8_t> bytes_;
  std::size_t base_;
  std::size_t pos_ = 0;
  bool failed_ = false;
};

// An attribute's value as an error message shows it: at most 32 characters, printable ASCII.
std::string shown_value(const std::string& v) {
  std::string s;
  for (std::size_t i = 0; i < v.size() && i < 32; ++i) s += (v[i] >= 32 && v[i] < 127) ? v[i] : '?';
  return v.size() > 32 ? s + "..." : s;
}

struct Chunk {
  std::string id;
  std::size_t offset = 0;  // of the chunk header in the file
  std::span<const std::uint8_t> content;
  std::span<const std::uint8_t> children;
};

std::string printable_id(const std::uint8_t* p) {
  std::string s;
  for (int i = 0; i < 4; ++i) {
    const char c = static_cast<char>(p[i]);
    s += (c >= 32 && c < 127) ? c : '?';
  }
  return s;
}

// Splits a byte range into chunks, checking every length against the bytes that remain.
Result<std::vector<Chunk>> split_chunks(std::span<const std::uint8_t> bytes, std::size_t base,
                                        std::string_view source) {
  std::vector<Chunk> chunks;
  std::size_t pos = 0;
  while (pos < bytes.size()) {
    const std::size_t at = base + pos;
    if (bytes.size() - pos < 12)
      return make_error(source, ": chunk header at byte ", at, " is cut off (",
                        bytes.size() - pos, " bytes left, 12 needed)");
    Chunk c;
    c.id = printable_id(bytes.data() + pos);
    c.offset = at;
    std::uint32_t content = 0, children = 0;
    std::memcpy(&content, bytes.data() + pos + 4, 4);
    std::memcpy(&children, bytes.data() + pos + 8, 4);
    pos += 12;
    const std::uint64_t left = bytes.size() - pos;
    if (content > left || children > left - content)
      return make_error(source, ": chunk '", c.id, "' at byte ", at, " says it holds ",
                        std::uint64_t{content} + children, " bytes but only ", left,
                        " remain in the file (truncated or corrupt)");
    c.content = bytes.subspan(pos, content);
    c.children = bytes.subspan(pos + content, children);
    pos += std::size_t{content} + children;
    chunks.push_back(c);
  }
  return chunks;
}

Result<glm::ivec3> parse_size(const Chunk& c, std::string_view source, const VoxLimits& limits) {
  ByteReader r(c.content, c.offset + 12);
  glm::ivec3 s;
  for (int i = 0; i < 3; ++i) s[i] = r.i32();  // one by one: argument order is unspecified
  if (r.failed()) return make_error(source, ": SIZE chunk at byte ", c.offset, " is too short");
  if (s.x < 1 || s.y < 1 || s.z < 1 || s.x > limits.max_axis || s.y > limits.max_axis ||
      s.z > limits.max_axis)
    return make_error(source, ": SIZE chunk at byte ", c.offset, " gives model size ",
                      dims_string(s), "; each axis must be 1..", limits.max_axis);
  return s;
}

Result<VoxModel> parse_model(glm::ivec3 size, const Chunk& xyzi, std::string_view source) {
  ByteReader r(xyzi.content, xyzi.offset + 12);
  const std::int32_t n = r.i32();
  if (r.failed() || n < 0 || static_cast<std::uint64_t>(n) * 4 > r.remaining())
    return make_error(source, ": XYZI chunk at byte ", xyzi.offset, " declares ", n,
                      " voxels but holds room for ", r.remaining() / 4);
  VoxModel m;
  m.vox_size = size;
  m.voxel_count = static_cast<std::uint64_t>(n);
  RUBBLE_TRY(m.indices, Volume8::create(glm::ivec3(size.x, size.z, size.y)));
  auto data = m.indices.mutable_data();
  const glm::ivec3 dims = m.indices.dims();
  for (std::int32_t i = 0; i < n; ++i) {
    const int x = r.u8(), y = r.u8(), z = r.u8(), colour = r.u8();
    if (x >= size.x || y >= size.y || z >= size.z)
      return make_error(source, ": voxel ", i, " of the XYZI chunk at byte ", xyzi.offset,
                        " lies at (", x, ",", y, ",", z, "), outside the model size ",
                        dims_string(size));
    if (colour == 0)
      return make_error(source, ": voxel ", i, " of the XYZI chunk at byte ", xyzi.offset,
                        " uses palette index 0, which .vox reserves for empty");
    const int ox = x, oy = z, oz = size.y - 1 - y;  // .vox z-up to our y-up (header comment)
    std::uint8_t& cell = data[(static_cast<std::size_t>(oz) * dims.y + oy) * dims.x + ox];
    if (cell != 0) ++m.duplicate_voxels;  // the last colour wins, as in ogt_vox (header comment)
    cell = static_cast<std::uint8_t>(colour);
  }
  m.voxel_count -= m.duplicate_voxels;
  return m;
}

Result<void> parse_scene_chunk(const Chunk& c, VoxFile& file, std::string_view source, const VoxLimits& limits) {
  ByteReader r(c.content, c.offset + 12);
  VoxSceneNode node;
  node.id = r.i32();
  auto attributes = r.dict();
  if (auto it = attributes.find("_name"); it != attributes.end()) node.name = it->second;
  if (auto it = attributes.find("_hidden"); it != attributes.end()) node.hidden = it->second == "1";
  if (c.id == "nTRN") {
    node.kind = VoxSceneNode::Kind::Transform;
    node.children.push_back(r.i32());
    r.i32();  // reserved id, -1
    node.layer = r.i32();
    const std::int32_t frames = r.i32();
    if (frames < 0 || static_cast<std::uint64_t>(frames) * 4 > r.remaining())
      return make_error(source, ": nTRN chunk at byte ", c.offset, " declares ", frames, " frames");
    for (std::int32_t f = 0; f < frames && !r.failed(); ++f) {
      auto frame = r.dict();
      if (f != 0) continue;
      if (auto rot = frame.find("_r"); rot != frame.end()) {
        int packed = -1;
        const std::string& v = rot->second;
        const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), packed);
        const int i0 = packed & 3, i1 = (packed >> 2) & 3;
        if (ec != std::errc() || end != v.data() + v.size() || packed < 0 || packed > 127 || i0 == 3 || i1 == 3 ||
            i0 == i1)
          return make_error(source, ": nTRN node ", node.id, " at byte ", c.offset, " has rotation _r \"", shown_value(v),
                            "\", which names no rotation (MagicaVoxel's packed signed permutations)");
        node.rotation = static_cast<std::uint8_t>(packed);
      }
      if (auto t = frame.find("_t"); t != frame.end()) {
        const std::string& v = t->second;
        const char* p = v.data();
        const char* const last = v.data() + v.size();
        bool ok = true;
        for (int axis = 0; axis < 3 && ok; ++axis) {
          while (p < last && *p == ' ') ++p;
          const auto [end, ec] = std::from_chars(p, last, node.translation[axis]);
          ok = ec == std::errc() && node.translation[axis] >= -limits.max_translation &&
               node.translation[axis] <= limits.max_translation;
          p = end;
        }
        while (p < last && *p == ' ') ++p;
        if (!ok || p != last)
          return make_error(source, ": nTRN node ", node.id, " at byte ", c.offset, " has translation _t \"", shown_value(v),
                            "\"; expected three whole numbers within +-", limits.max_translation, " (the import limit)");
      }
    }
  } else if (c.id == "nGRP") {
    node.kind = VoxSceneNode::Kind::Group;
    const std::int32_t n = r.i32();
    if (n < 0 || static_cast<std::uint64_t>(n) * 4 > r.remaining())
      return make_error(source, ": nGRP chunk at byte ", c.offset, " declares ", n, " children");
    for (std::int32_t i = 0; i < n; ++i) node.children.push_back(r.i32());
  } else {  // nSHP
    node.kind = VoxSceneNode::Kind::Shape;
    const std::int32_t n = r.i32();
    if (n < 0 || static_cast<std::uint64_t>(n) * 8 > r.remaining())
      return make_error(source, ": nSHP chunk at byte ", c.offset, " declares ", n, " models");
    for (std::int32_t i = 0; i < n && !r.failed(); ++i) {
      node.model_ids.push_back(r.i32());
      r.dict();  // model attributes (frame index)
    }
  }
  if (r.failed())
    return make_error(source, ": ", c.id, " chunk at byte ", c.offset, " is cut off or corrupt");
  file.scene.push_back(std::move(node));
  return success();
}

}  // namespace

MaterialVolume VoxFile::material(std::size_t i, std::string_view name) const {
  RUBBLE_ASSERT(i < models.size(), "VoxFile::material: no such model");
  return MaterialVolume{models[i].indices, palette, std::string(name)};
}

Result<VoxFile> parse_vox(std::span<const std::uint8_t> bytes, std::string_view source,
                          const VoxLimits& limits) {
  if (bytes.size() < 8 || std::memcmp(bytes.data(), "VOX ", 4) != 0)
    return make_error(source, ": not a MagicaVoxel file (it does not start with \"VOX \")");
  VoxFile file;
  std::int32_t version = 0;
  std::memcpy(&version, bytes.data() + 4, 4);
  file.version = version;
  if (version < 150 || version > 200)
    return make_error(source, ": .vox format version ", version, " is not supported (150..200)");

  RUBBLE_TRY(const auto top, split_chunks(bytes.subspan(8), 8, source));
  if (top.empty() || top[0].id != "MAIN")
    return make_error(source, ": the first chunk must be MAIN");
  if (top.size() > 1)
    return make_error(source, ": ", top.size() - 1, " chunk(s) follow the MAIN chunk");
  file.chunk_counts["MAIN"] = 1;
  RUBBLE_TRY(const auto chunks, split_chunks(top[0].children, top[0].offset + 12 + top[0].content.size(), source));

  // The memory budget, from the chunk headers alone, before any model or node is made.
  {
    std::uint64_t models = 0, nodes = 0, estimate = 0;
    for (const Chunk& c : chunks) {
      if (c.id == "SIZE") {
        RUBBLE_TRY(const glm::ivec3 s, parse_size(c, source, limits));
        ++models;
        estimate += static_cast<std::uint64_t>(s.x) * static_cast<std::uint64_t>(s.y) * static_cast<std::uint64_t>(s.z) +
                    kVoxModelOverheadBytes;
      } else if (c.id == "nTRN" || c.id == "nGRP" || c.id == "nSHP") {
        ++nodes;
        estimate += kVoxNodeOverheadBytes;
      }
    }
    if (estimate > limits.max_memory_bytes)
      return make_error(source, ": loading it would need about ", (estimate + (1u << 20) - 1) >> 20, " MiB (", models,
                        " models, ", nodes, " scene nodes), over the import budget of ", limits.max_memory_bytes >> 20,
                        " MiB");
  }
  std::uint64_t total_voxels = 0;
  const Chunk* pending_size = nullptr;
  glm::ivec3 size(0);
  for (const Chunk& c : chunks) {
    ++file.chunk_counts[c.id];
    if (c.id == "PACK") {
      ByteReader r(c.content, c.offset + 12);
      file.pack_models = r.i32();
      if (r.failed() || file.pack_models < 1)
        return make_error(source, ": PACK chunk at byte ", c.offset, " gives no valid model count");
    } else if (c.id == "SIZE") {
      if (pending_size != nullptr)
        return make_error(source, ": SIZE chunk at byte ", c.offset,
                          " follows another SIZE without its XYZI");
      RUBBLE_TRY(size, parse_size(c, source, limits));
      total_voxels += static_cast<std::uint64_t>(size.x) * size.y * size.z;
      if (total_voxels > limits.max_total_voxels)
        return make_error(source, ": models hold more than ", limits.max_total_voxels,
                          " voxels in all, over the import limit");
      pending_size = &c;
    } else if (c.id == "XYZI") {
      if (pending_size == nullptr)
        return make_error(source, ": XYZI chunk at byte ", c.offset, " has no SIZE before it");
      RUBBLE_TRY(VoxModel m, parse_model(size, c, source));
      file.models.push_back(std::move(m));
      pending_size = nullptr;
    } else if (c.id == "RGBA") {
      ByteReader r(c.content, c.offset + 12);
      if (c.content.size() < 256 * 4)
        return make_error(source, ": RGBA chunk at byte ", c.offset, " holds ", c.content.size(),
                          " bytes, 1024 needed");
      // RGBA entry i is the colour of palette index i + 1 (the format's quirk); entry 255 unused.
      for (int i = 0; i < 255; ++i)
        file.palette.colours[static_cast<std::size_t>(i + 1)] = Rgba8{r.u8(), r.u8(), r.u8(), r.u8()};
      file.palette.colours[0] = Rgba8{};
      file.has_palette = true;
    } else if (c.id == "nTRN" || c.id == "nGRP" || c.id == "nSHP") {
      if (auto ok = parse_scene_chunk(c, file, source, limits); !ok) return ok.error();
    } else if (c.id == "LAYR") {
      ++file.layer_count;
      ByteReader r(c.content, c.offset + 12);
      const std::int32_t id = r.i32();
      auto attributes = r.dict();
      if (r.failed()) return make_error(source, ": LAYR chunk at byte ", c.offset, " is cut off or corrupt");
      if (auto it = attributes.find("_hidden"); it != attributes.end() && it->second == "1") file.hidden_layers.push_back(id);
    }
    // Anything else (MATT, MATL, rOBJ, rCAM, NOTE, IMAP, ...) is skipped by its length.
  }
  if (pending_size != nullptr)
    return make_error(source, ": SIZE chunk at byte ", pending_size->offset, " has no XYZI after it");
  if (file.models.empty()) return make_error(source, ": the file holds no model (no SIZE/XYZI)");
  if (file.pack_models > 0 && static_cast<std::size_t>(file.pack_models) != file.models.size())
    return make_error(source, ": PACK declares ", file.pack_models, " models but the file holds ",
                      file.models.size());
  for (const VoxSceneNode& n : file.scene)
    for (int id : n.model_ids)
      if (id < 0 || static_cast<std::size_t>(id) >= file.models.size())
        return make_error(source, ": scene shape node ", n.id, " refers to model ", id,
                          " but the file holds ", file.models.size());
  if (!file.has_palette) file.palette = Palette::magicavoxel_default();
  RUBBLE_TRY_VOID(walk_vox_scene(file, source, limits));
  return file;
}

Result<VoxFile> load_vox(const std::filesystem::path& path, const VoxLimits& limits) {
  RUBBLE_TRY(const auto bytes, read_file_bytes(path, limits.max_file_bytes));
  return parse_vox(bytes, path.string(), limits);
}

}  // namespace rubble::voxel
