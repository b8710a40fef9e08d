#pragma once
// AlphaReader: reads a volume's voxels as 8-bit alpha, one row of 4x4x4 bricks at a time, for
// the octree builder. One virtual call per brick row keeps the builder independent of the
// voxel type without a call per voxel.
//
// A row is read once: a vectorised min/max pass over its raw values gives each brick's value
// range, and the transfer function's alpha range over it (AlphaLut::alpha_range) decides every
// brick whose alphas are all equal (empty space, solid interiors) without a table lookup per
// voxel. Only the other bricks go through the table, from cache, once.

#include <cstdint>
#include <memory>

#include "rubble/octree/alpha_lut.hpp"
#include "rubble/voxel/dense_volume.hpp"

namespace rubble::octree {

// The voxel pass's vector code: AVX2 where the CPU has it (chosen at run time; the build
// targets baseline x86-64), or SSE2 alone. Both give the same summaries; the tests run both,
// so a machine with AVX2 also checks the SSE2 path. Set it before builds start, not during one.
enum class VoxelPassSimd { Best, Sse2 };
void set_voxel_pass_simd(VoxelPassSimd simd);

// Where a brick row's summaries go. `sums` is always written; the others when not null.
struct BrickRowOutput {
  std::uint32_t* sums = nullptr;    // alpha sum per brick
  std::uint16_t* ranges = nullptr;  // alpha range, min | max << 8
  // Written only for a brick whose alphas are not all equal (the only bricks whose two bottom
  // levels the exact rule emits), so that emission never reads their voxels again:
  std::uint64_t* voxel_bits = nullptr;  // bit x | y << 2 | z << 4: alpha >= `exists_from`
  std::uint8_t* uniform = nullptr;      // bit i: the 8 alphas of 2^3 sub-cell i are equal
  unsigned exists_from = 256;           // the smallest alpha above the threshold (256: none)
};

class AlphaReader {
 public:
  virtual ~AlphaReader() = default;
  virtual glm::ivec3 dims() const = 0;
  virtual std::uint64_t version() const = 0;
  // Summaries of each brick bx in [bx0, bx1) of brick row (by, bz), written at [bx - bx0] of
  // each array `out` names (voxels outside the volume count as alpha 0); see BrickRowOutput.
  virtual void brick_summaries(int bx0, int bx1, int by, int bz, const BrickRowOutput& out) const = 0;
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
  void brick_summaries(int bx0, int bx1, int by, int bz, const BrickRowOutput& out) const override;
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
  void brick_summaries(int bx0, int bx1, int by, int bz, const BrickRowOutput& out) const override {
    reader_.brick_summaries(bx0, bx1, by, bz, out);
  }
  void read_brick(glm::ivec3 brick, std::uint8_t* out) const override { reader_.read_brick(brick, out); }

 private:
  std::shared_ptr<const voxel::DenseVolume<T>> volume_;
  std::shared_ptr<const AlphaLut> alpha_;
  VolumeAlphaReader<T> reader_;
};

}  // namespace rubble::octree
