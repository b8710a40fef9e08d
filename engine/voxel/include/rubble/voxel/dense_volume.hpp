#pragma once
// DenseVolume<T>: the ground truth of an object, a dense x-fastest grid of T (uint8_t or
// uint16_t) with per-axis spacing and an edit version. Any mutable access bumps the version,
// so octrees and collision shapes derived from an older version are known to be stale.

#include <cstddef>
#include <cstdint>
#include <span>
#include <variant>
#include <vector>

#include <glm/vec3.hpp>

#include "rubble/core/result.hpp"

namespace rubble::voxel {

// Size limits checked before any allocation. Defaults: 4096 voxels per axis (any axis, any
// value 1..4096, not only powers of two) and 4 GiB of voxel data.
struct VolumeLimits {
  int max_axis = 4096;
  std::uint64_t max_bytes = 4ull << 30;
};

// Checks that dims are positive, each axis within limits, and the data fits max_bytes.
// `what` names the file or object in the message.
Result<void> check_volume_dims(glm::ivec3 dims, std::size_t bytes_per_voxel,
                               const VolumeLimits& limits, std::string_view what);

// Human form "197x233x189".
std::string dims_string(glm::ivec3 dims);

template <class T>
class DenseVolume {
  static_assert(std::is_same_v<T, std::uint8_t> || std::is_same_v<T, std::uint16_t>,
                "DenseVolume holds 8- or 16-bit voxels");

 public:
  using value_type = T;

  // An empty 0x0x0 volume; use create() for a real one.
  DenseVolume() = default;

  // A zero-filled volume, or an error if dims break the limits.
  static Result<DenseVolume> create(glm::ivec3 dims, glm::vec3 spacing = glm::vec3(1.0f),
                                    const VolumeLimits& limits = {}) {
    if (auto ok = check_volume_dims(dims, sizeof(T), limits, "volume"); !ok) return ok.error();
    DenseVolume v;
    v.dims_ = dims;
    v.spacing_ = spacing;
    v.data_.assign(static_cast<std::size_t>(dims.x) * dims.y * dims.z, T{0});
    return v;
  }

  glm::ivec3 dims() const { return dims_; }
  glm::vec3 spacing() const { return spacing_; }
  void set_spacing(glm::vec3 spacing) { spacing_ = spacing; }
  std::size_t voxel_count() const { return data_.size(); }
  std::uint64_t version() const { return version_; }
  void bump_version() { ++version_; }

  bool contains(int x, int y, int z) const {
    return x >= 0 && y >= 0 && z >= 0 && x < dims_.x && y < dims_.y && z < dims_.z;
  }
  std::size_t index(int x, int y, int z) const {
    return (static_cast<std::size_t>(z) * dims_.y + y) * dims_.x + x;
  }
  T get(int x, int y, int z) const {
    RUBBLE_ASSERT(contains(x, y, z), "DenseVolume::get outside the volume");
    return data_[index(x, y, z)];
  }
  // Single-voxel write; bumps the version. Edits in edits.hpp cover boxes and spheres.
  void set(int x, int y, int z, T value) {
    RUBBLE_ASSERT(contains(x, y, z), "DenseVolume::set outside the volume");
    data_[index(x, y, z)] = value;
    ++version_;
  }

  std::span<const T> data() const { return data_; }
  // Mutable access for bulk writers (loaders, edits); bumps the version.
  std::span<T> mutable_data() {
    ++version_;
    return data_;
  }

 private:
  glm::ivec3 dims_{0};
  glm::vec3 spacing_{1.0f};
  std::uint64_t version_ = 0;
  std::vector<T> data_;
};

using Volume8 = DenseVolume<std::uint8_t>;
using Volume16 = DenseVolume<std::uint16_t>;
// A scanned scalar volume of either bit depth, as a .raw file gives it.
using ScalarVolume = std::variant<Volume8, Volume16>;

inline int bit_depth(const ScalarVolume& v) { return std::holds_alternative<Volume8>(v) ? 8 : 16; }
inline glm::ivec3 dims_of(const ScalarVolume& v) {
  return std::visit([](const auto& vol) { return vol.dims(); }, v);
}

}  // namespace rubble::voxel
