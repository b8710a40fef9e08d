#pragma once
// AlphaReader: reads a volume's voxels as 8-bit alpha, one row of 4x4x4 bricks at a time, for
// the octree builder. One virtual call per brick row keeps the builder independent of the
// voxel type without a call per voxel.

#include <cstdint>
#include <memory>

#include "rubble/octree/alpha_lut.hpp"
#include "rubble/voxel/dense_volume.hpp"

namespace rubble::octree {

class AlphaReader {
 public:
  virtual ~AlphaReader() = default;
  virtual glm::ivec3 dims() const = 0;
  virtual std::uint64_t version() const = 0;
  // Sum of the alphas of each brick bx in [bx0, bx1) of brick row (by, bz) into out[bx - bx0];
  // if `ranges` is not null, also the brick's alpha range there, as min | max << 8 (voxels
  // outside the volume count as alpha 0).
  virtual void brick_sums(int bx0, int bx1, int by, int bz, std::uint32_t* out, std::uint16_t* ranges) const = 0;
  // The 64 alphas of one brick: out[x + 4y + 16z] for voxel 4 * brick + (x, y, z), 0 outside.
  virtual void read_brick(glm::ivec3 brick, std::uint8_t* out) const = 0;
};

// Reads a DenseVolume through an AlphaLut. Holds references: both must outlive it.
template <class T>
class VolumeAlphaReader final : public AlphaReader {
 public:
  VolumeAlphaReader(const voxel::DenseVolume<T>& volume, const AlphaLut& alpha);
  glm::ivec3 dims() const override { return volume_.dims(); }
  std::uint64_t version() const override { return volume_.version(); }
  void brick_sums(int bx0, int bx1, int by, int bz, std::uint32_t* out, std::uint16_t* ranges) const override;
  void read_brick(glm::ivec3 brick, std::uint8_t* out) const override;

 private:
  const voxel::DenseVolume<T>& volume_;
  const AlphaLut& alpha_;
};

// Same, owning a snapshot of the volume, for jobs that run while the game edits the original.
template <class T>
class SnapshotAlphaReader final : public AlphaReader {
 public:
  SnapshotAlphaReader(std::shared_ptr<const voxel::DenseVolume<T>> volume, std::shared_ptr<const AlphaLut> alpha)
      : volume_(std::move(volume)), alpha_(std::move(alpha)), reader_(*volume_, *alpha_) {}
  glm::ivec3 dims() const override { return reader_.dims(); }
  std::uint64_t version() const override { return reader_.version(); }
  void brick_sums(int bx0, int bx1, int by, int bz, std::uint32_t* out, std::uint16_t* ranges) const override {
    reader_.brick_sums(bx0, bx1, by, bz, out, ranges);
  }
  void read_brick(glm::ivec3 brick, std::uint8_t* out) const override { reader_.read_brick(brick, out); }

 private:
  std::shared_ptr<const voxel::DenseVolume<T>> volume_;
  std::shared_ptr<const AlphaLut> alpha_;
  VolumeAlphaReader<T> reader_;
};

}  // namespace rubble::octree
