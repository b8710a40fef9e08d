#pragma once
// Builds .vox files byte by byte, for tests of the importer's good and bad paths.

#include <array>
#include <cstdint>
#include <initializer_list>
#include <cstring>
#include <string>
#include <vector>

namespace rubble::test {

class VoxBuilder {
 public:
  // A chunk with raw content bytes (and optional raw children bytes).
  VoxBuilder& chunk(const std::string& id, const std::vector<std::uint8_t>& content,
                    const std::vector<std::uint8_t>& children = {}) {
    append_chunk(body_, id, content, children);
    return *this;
  }
  VoxBuilder& size(int x, int y, int z) { return chunk("SIZE", ints({x, y, z})); }
  // voxels as {x, y, z, colour} quadruples
  VoxBuilder& xyzi(const std::vector<std::array<std::uint8_t, 4>>& voxels) {
    std::vector<std::uint8_t> c = ints({static_cast<int>(voxels.size())});
    for (const auto& v : voxels) c.insert(c.end(), v.begin(), v.end());
    return chunk("XYZI", c);
  }
  VoxBuilder& rgba(std::uint8_t base) {
    std::vector<std::uint8_t> c(1024);
    for (std::size_t i = 0; i < c.size(); ++i) c[i] = static_cast<std::uint8_t>(base + i);
    return chunk("RGBA", c);
  }
  VoxBuilder& pack(int n) { return chunk("PACK", ints({n})); }

  // The whole file: header, then MAIN holding every chunk added.
  std::vector<std::uint8_t> build(int version = 150) const {
    std::vector<std::uint8_t> out = {'V', 'O', 'X', ' '};
    append_int(out, version);
    append_chunk(out, "MAIN", {}, body_);
    return out;
  }

  static std::vector<std::uint8_t> ints(std::initializer_list<int> values) {
    std::vector<std::uint8_t> out;
    for (int v : values) append_int(out, v);
    return out;
  }
  static void append_int(std::vector<std::uint8_t>& out, int v) {
    const auto u = static_cast<std::uint32_t>(v);
    // Byte by byte: GCC 12 warns falsely (stringop-overflow) on a vector insert here.
    for (int shift = 0; shift < 32; shift += 8) out.push_back(static_cast<std::uint8_t>(u >> shift));
  }
  static void append_string(std::vector<std::uint8_t>& out, const std::string& s) {
    append_int(out, static_cast<int>(s.size()));
    out.insert(out.end(), s.begin(), s.end());
  }

 private:
  static void append_chunk(std::vector<std::uint8_t>& out, const std::string& id,
                           const std::vector<std::uint8_t>& content,
                           const std::vector<std::uint8_t>& children) {
    out.insert(out.end(), id.begin(), id.begin() + 4);
    append_int(out, static_cast<int>(content.size()));
    append_int(out, static_cast<int>(children.size()));
    out.insert(out.end(), content.begin(), content.end());
    out.insert(out.end(), children.begin(), children.end());
  }
  std::vector<std::uint8_t> body_;
};

}  // namespace rubble::test
