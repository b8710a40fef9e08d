#pragma once
// GpuOctreeBuilder: generates an object's octree on the GPU from its 3D texture (GpuVolume),
// in the engine's layout exactly (rubble/octree/octree.hpp, the exact subdivision rule), written
// straight into the SSBOs that a GpuOctree binds, so a volume edited or streamed on the GPU
// never has to come back to the CPU. Node for node the tree octree::build_octree makes
// (tests/render/gpu_octree_builder_test.cpp). The passes and their cost: docs/octree.md,
// "Generation on the GPU".
//
// What comes back to the CPU: one 4-byte count per level (the size of the next level's
// dispatch) and the two root flags (the ray caster's uniforms); never a voxel or a node.
// Usage: build() once, then update(box) after each GpuVolume::update_region(box), with the
// same volume, alpha table and settings. The GL context must be current; not thread-safe.

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include <glm/vec3.hpp>

#include "rubble/core/result.hpp"
#include "rubble/octree/alpha_lut.hpp"
#include "rubble/octree/full_build.hpp"
#include "rubble/octree/octree.hpp"
#include "rubble/render/gl_handle.hpp"
#include "rubble/render/gpu_octree.hpp"
#include "rubble/render/gpu_volume.hpp"
#include "rubble/render/shader_program.hpp"
#include "rubble/voxel/dirty_box.hpp"

namespace rubble::render {

// The header of a tree built on the GPU: what octree::Octree holds besides its arrays.
struct GpuBuildInfo {
  glm::ivec3 dims{0};
  int max_level = 0;
  int depth = 0;
  float threshold = 0.0f;
  int node_levels = 0;
  std::vector<std::uint32_t> level_begin;  // node_levels + 1 entries
  std::size_t node_count = 0;
  std::size_t brick_count = 0;
  bool root_subdivided = false;
  bool root_filled = false;
  // Dispatches of the last build or update (bricks, pyramid, emission and scans).
  int dispatches = 0;
};

class GpuOctreeBuilder {
 public:
  // Compiles the passes for the volume kinds on first use; fails with the driver's message.
  static Result<GpuOctreeBuilder> create();
  ~GpuOctreeBuilder() = default;
  GpuOctreeBuilder(GpuOctreeBuilder&& other) noexcept = default;
  GpuOctreeBuilder& operator=(GpuOctreeBuilder&& other) noexcept = default;
  GpuOctreeBuilder(const GpuOctreeBuilder&) = delete;
  GpuOctreeBuilder& operator=(const GpuOctreeBuilder&) = delete;

  // Full build of the texture as it is on the GPU. `alpha` is the table build_octree would
  // take for this volume (its 256 or 65536 entries are uploaded once per build). Only the
  // exact rule; dims up to 1024 a side.
  Result<GpuBuildInfo> build(const GpuVolume& volume, const octree::AlphaLut& alpha,
                             const octree::BuildSettings& settings, GpuOctree& out);
  // After `box` of the texture changed: its base cells and the pyramid cells above them are
  // recomputed, then every level is emitted again (the whole node array; see docs/octree.md).
  Result<GpuBuildInfo> update(const GpuVolume& volume, const voxel::DirtyBox& box, GpuOctree& out);

  // Reads a GPU-built tree back into an octree::Octree (tests and tools; the game never does).
  static octree::Octree download(const GpuOctree& tree, const GpuBuildInfo& info);

 private:
  GpuOctreeBuilder() = default;
  struct Programs {
    ShaderProgram bricks, emit_count, emit_write;
  };
  Result<Programs*> programs_for(VolumeKind kind);
  void allocate(glm::ivec3 dims, int max_level, int depth);
  void run_bricks(const GpuVolume& volume, glm::ivec3 box_min, glm::ivec3 box_max);
  void run_pyramid(int level, glm::ivec3 box_min, glm::ivec3 box_max);
  Result<GpuBuildInfo> emit(const GpuVolume& volume, GpuOctree& out);
  void scan(int offset, int count, int free_offset);
  void run_scan_pass(ShaderProgram& pass, int offset, int count, int sums_offset);
  void dispatch(std::size_t items, int local);
  void bind_common(const GpuVolume& volume);

  std::array<std::unique_ptr<Programs>, 3> programs_;
  ShaderProgram pyramid_, scan_blocks_, scan_add_;
  // Shape of the current build.
  glm::ivec3 dims_{0};
  int max_level_ = 0;
  int depth_ = 0;
  int base_level_ = 0;
  int base_size_ = 1;
  int node_levels_ = 0;
  float threshold_ = 0.0f;
  int a_min_ = 256;
  std::vector<glm::ivec3> grids_;     // cells per axis per level 0..base_level
  std::vector<std::size_t> offsets_;  // first cell per level in the pyramid
  std::size_t max_level_nodes_ = 0;   // the most cells any node level can have
  std::size_t node_bound_ = 0, brick_bound_ = 0;
  int dispatches_ = 0;
  // GL objects.
  GlBuffer alpha_table_, pyramid_buffer_, base_bits_, cells_[2], scan_buffer_, header_, levels_ubo_;
  std::size_t alpha_entries_ = 0;
};

}  // namespace rubble::render
