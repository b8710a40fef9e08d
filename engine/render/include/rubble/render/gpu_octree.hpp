#pragma once
// GpuOctree: an object's octree in two shader storage buffers, in the engine's layout as it is
// (rubble/octree/octree.hpp: 8-byte nodes, levels in breadth-first order, 64-bit bit bricks),
// so publishing a level or an edit uploads only the changed node range.

#include <cstdint>
#include <vector>

#include "rubble/octree/octree.hpp"

namespace rubble::render {

class GpuOctree {
 public:
  GpuOctree() = default;
  // Uploads the whole tree (a first publish or a rebuild).
  explicit GpuOctree(const octree::Octree& tree);
  ~GpuOctree();
  GpuOctree(GpuOctree&& other) noexcept;
  GpuOctree& operator=(GpuOctree&& other) noexcept;
  GpuOctree(const GpuOctree&) = delete;
  GpuOctree& operator=(const GpuOctree&) = delete;

  // Whole upload; buffers grow when the tree does.
  void upload(const octree::Octree& tree);
  // Reads back the first `nodes` nodes and `bricks` bricks (tests: what the GPU holds).
  std::vector<octree::Node> download_nodes(std::size_t nodes) const;
  std::vector<std::uint64_t> download_bricks(std::size_t bricks) const;
  // True when `tree` fits the buffers as allocated (update_range may be used).
  bool fits(const octree::Octree& tree) const;
  // Sends nodes [first, first + count) and bricks [first_brick, first_brick + brick_count) of
  // `tree`, whose sizes must not exceed what was uploaded; the header fields are refreshed.
  void update_range(const octree::Octree& tree, std::size_t first, std::size_t count,
                    std::size_t first_brick = 0, std::size_t brick_count = 0);

  std::uint32_t node_buffer() const { return node_buffer_; }
  std::uint32_t brick_buffer() const { return brick_buffer_; }
  int max_level() const { return max_level_; }
  int depth() const { return depth_; }
  bool root_subdivided() const { return root_subdivided_; }
  bool uses_bricks() const { return uses_bricks_; }
  bool root_filled() const { return root_filled_; }
  glm::ivec3 dims() const { return dims_; }
  std::uint64_t uploaded_bytes() const { return uploaded_bytes_; }

 private:
  void release();
  void take_header(const octree::Octree& tree);
  std::uint32_t node_buffer_ = 0;
  std::uint32_t brick_buffer_ = 0;
  std::size_t node_capacity_ = 0;   // bytes
  std::size_t brick_capacity_ = 0;  // bytes
  glm::ivec3 dims_{0};
  int max_level_ = 0;
  int depth_ = 0;
  bool root_subdivided_ = false;
  bool uses_bricks_ = false;
  bool root_filled_ = false;
  std::uint64_t uploaded_bytes_ = 0;
};

}  // namespace rubble::render
