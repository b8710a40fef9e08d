#pragma once
// GpuVolume: one object's dense volume on the GPU as a 3D texture (8-bit palette indices for
// game objects, 8- or 16-bit scalars for scanned data), with its palette or transfer function
// as a 1D texture. After an edit only the dirty box is uploaded (glTexSubImage3D).

#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "rubble/voxel/dense_volume.hpp"
#include "rubble/voxel/dirty_box.hpp"
#include "rubble/voxel/material_volume.hpp"
#include "rubble/voxel/transfer_function.hpp"

namespace rubble::render {

enum class VolumeKind {
  Material,  // R8UI palette indices, 0 = empty; drawn in solid mode
  Scalar8,   // R8 normalised scalars
  Scalar16,  // R16 normalised scalars
};

class GpuVolume {
 public:
  GpuVolume() = default;
  static GpuVolume from_material(const voxel::MaterialVolume& material);
  static GpuVolume from_scalar(const voxel::ScalarVolume& volume, const voxel::TransferFunction& tf);
  ~GpuVolume();
  GpuVolume(GpuVolume&& other) noexcept;
  GpuVolume& operator=(GpuVolume&& other) noexcept;
  GpuVolume(const GpuVolume&) = delete;
  GpuVolume& operator=(const GpuVolume&) = delete;

  // Uploads the voxels of `box` (clamped to the volume) from `volume`, which must have the
  // dims and kind this texture was made with. Returns the bytes sent.
  std::size_t update_region(const voxel::Volume8& volume, const voxel::DirtyBox& box);
  std::size_t update_region(const voxel::Volume16& volume, const voxel::DirtyBox& box);
  void set_palette(const voxel::Palette& palette);
  // Reads the 8-bit texture back, x fastest (tests: what the GPU holds).
  std::vector<std::uint8_t> download8() const;
  void set_transfer_function(const voxel::TransferFunction& tf);

  VolumeKind kind() const { return kind_; }
  glm::ivec3 dims() const { return dims_; }
  glm::vec3 spacing() const { return spacing_; }
  // The 16-bit window mapped onto the table, as fractions of 65535 (0..1 for 8-bit data).
  float window_lo() const { return window_lo_; }
  float window_hi() const { return window_hi_; }
  std::uint32_t volume_texture() const { return volume_tex_; }
  std::uint32_t lookup_texture() const { return lookup_tex_; }  // palette or transfer function
  // Bytes sent by uploads since creation (the first full upload included).
  std::uint64_t uploaded_bytes() const { return uploaded_bytes_; }

 private:
  void release();
  void upload_lookup(const void* rgba256);
  VolumeKind kind_ = VolumeKind::Material;
  glm::ivec3 dims_{0};
  glm::vec3 spacing_{1.0f};
  float window_lo_ = 0.0f;
  float window_hi_ = 1.0f;
  std::uint32_t volume_tex_ = 0;
  std::uint32_t lookup_tex_ = 0;
  std::uint64_t uploaded_bytes_ = 0;
};

}  // namespace rubble::render
