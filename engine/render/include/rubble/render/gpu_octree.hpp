#pragma once
// GpuOctree: an object's octree in two buffers (written as shader storage, read by the ray
// caster as buffer textures), in the engine's layout as it is
// (rubble/octree/octree.hpp: 8-byte nodes, breadth-first or as in-place edits left them,
// 64-bit bit bricks), so publishing a level uploads the changed node range and an in-place
// edit only the ranges it wrote (update_ranges).

#include <array>
#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "rubble/octree/octree.hpp"
#include "rubble/render/gl_handle.hpp"

namespace rubble::render {

// A cell of the surface-box caster (ray_caster.hpp): a node of the box level that exists, or
// a whole (leaf) node above it. Only its faces on the hull of these cells are rasterised (a
// face is left out where the cells across it are all occupied): a ray starts where it enters
// the hull.
struct SurfaceBox {
  glm::ivec3 min{0};
  int size_log2 = 0;       // the cell's side as log2 voxels (it may stick out of the volume)
  std::uint32_t node = 0;  // its node in the node buffer (lookups restart there)
  int level = 0;           // the node's level
  bool filled = false;     // a leaf: filled wherever a ray enters it
  std::uint8_t faces = 0;  // bit 2 * axis + (max side ? 1 : 0): the face is on the hull
};

class GpuOctree {
 public:
  GpuOctree() = default;
  // Uploads the whole tree (a first publish or a rebuild).
  explicit GpuOctree(const octree::Octree& tree);
  ~GpuOctree() = default;
  GpuOctree(GpuOctree&& other) noexcept = default;
  GpuOctree& operator=(GpuOctree&& other) noexcept = default;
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

  // Sends only these ranges of nodes and bricks (OctreeEdit's), for a tree whose sizes fit
  // the buffers as allocated; the header fields are refreshed.
  void update_ranges(const octree::Octree& tree, const std::vector<octree::IndexRange>& node_ranges,
                     const std::vector<octree::IndexRange>& brick_ranges);
  // For trees generated on the GPU (gpu_octree_builder.hpp): buffers of at least `nodes` nodes
  // and `bricks` bricks (contents undefined after growing), and the header of the tree written
  // into them there. Surface boxes are taken from a tree on the CPU, so such a tree has none
  // (the caster then draws the proxy box, as with `surface_boxes` off).
  void reserve(std::size_t nodes, std::size_t bricks);
  void set_gpu_header(glm::ivec3 dims, int max_level, int depth, bool root_subdivided, bool root_filled);

  std::uint32_t node_buffer() const { return node_buffer_.get(); }
  std::uint32_t brick_buffer() const { return brick_buffer_.get(); }
  // The same buffers as RG32UI buffer textures: what the ray caster reads.
  std::uint32_t node_texture() const { return node_texture_.get(); }
  std::uint32_t brick_texture() const { return brick_texture_.get(); }
  int max_level() const { return max_level_; }
  int depth() const { return depth_; }
  bool root_subdivided() const { return root_subdivided_; }
  bool uses_bricks() const { return uses_bricks_; }
  bool root_filled() const { return root_filled_; }
  glm::ivec3 dims() const { return dims_; }
  std::uint64_t uploaded_bytes() const { return uploaded_bytes_; }
  // The cells of the surface-box level (the level whose cells have 2^kSurfaceBoxLog2 voxels a
  // side, or the deepest present level if shallower), taken from the tree at each upload or
  // update; empty when the root is not subdivided or no level below it is present.
  static constexpr int kSurfaceBoxLog2 = 4;
  const std::vector<SurfaceBox>& surface_boxes() const { return surface_boxes_; }
  int surface_level() const { return surface_level_; }
  // The box of the cells that hold content, at the level occupied_level() (the children of the
  // deepest nodes with child masks: 2-voxel cells of a complete tree with bricks, the leaves of
  // a tree cut at its depth, a progressive build's ready level), clipped to the volume: what
  // the octree casters (Traversal::Octree, every mode) rasterise instead of the volume's box;
  // solid mode only when it draws at that level or deeper (a coarser block can stick out of
  // it). The whole volume for trees generated on the GPU and trees with nothing to draw.
  glm::ivec3 occupied_min() const { return occupied_min_; }
  glm::ivec3 occupied_max() const { return occupied_max_; }
  int occupied_level() const { return occupied_level_; }
  // With the occupied box, the slabs lo <= n . x <= hi that the same cells lie in across the
  // ten diagonal directions n (kDiagonals, the order shaders/include/ray_common.glsl's
  // kDiagonals has): the box with its edges and corners cut off, 26 planes that follow a round
  // object far closer than the box's 6. Rays outside them miss the object; others start where
  // they enter them. The volume's whole box when occupied_level() is 0.
  static constexpr std::array<glm::ivec3, 10> kDiagonals{
      glm::ivec3(1, 1, 0), glm::ivec3(1, -1, 0), glm::ivec3(1, 0, 1), glm::ivec3(1, 0, -1), glm::ivec3(0, 1, 1),
      glm::ivec3(0, 1, -1), glm::ivec3(1, 1, 1), glm::ivec3(1, 1, -1), glm::ivec3(1, -1, 1), glm::ivec3(-1, 1, 1)};
  const std::array<glm::ivec2, kDiagonals.size()>& diagonal_slabs() const { return diagonal_slabs_; }
  // Whether the slabs cut enough off the occupied box to pay for testing them per pixel: on
  // some diagonal, at least a tenth of the box's extent along it (a ball's cut 42 % along a
  // body diagonal; walls, crates and the building, cuboids, nothing).
  bool diagonal_slabs_pay() const { return diagonal_slabs_pay_; }
  // The level grid (level_grid.hpp) as a 3D RG32UI texture of 2^grid_level() texels a side,
  // at level level_grid_level(tree, kLevelGridCap) (32^3 texels, 256 KB, at most), taken at
  // each upload or update; only the box of the cells that changed is sent (and counted in
  // uploaded_bytes()). grid_level() 0: none (trees generated on the GPU, and trees with no
  // level below the root that has child masks: a root that is one leaf, a progressive build
  // published to level 1, a tree cut at depth 1).
  static constexpr int kLevelGridCap = 5;
  int grid_level() const { return grid_level_; }
  std::uint32_t grid_texture() const { return grid_texture_.get(); }
  std::uint64_t grid_uploaded_bytes() const { return grid_uploaded_bytes_; }  // of uploaded_bytes()
  // Reads the grid back, x fastest (tests: what the GPU holds); empty without a grid.
  std::vector<glm::uvec2> download_grid() const;
  // For a tree complete to its voxels with bricks (has_brick_mask_grid) of at most
  // 2^kBrickGridMaxLevel cells a side, what a lookup finds in each 4^3 cell (brick_mask_grid:
  // its voxels as a 64-bit mask, or the empty or whole cell above it) as a 3D RGBA32UI texture
  // (4 MB for a 256^3 tree), sent as the level grid is. The casters drawing such a tree to its
  // voxels read one texel per lookup, where the descent reads the grid, nodes and the
  // brick (BRICK_GRID).
  static constexpr int kBrickGridMaxLevel = 6;
  bool has_brick_grid() const { return has_brick_grid_; }
  std::uint32_t brick_grid_texture() const { return brick_grid_texture_.get(); }
  std::uint64_t brick_grid_uploaded_bytes() const { return brick_grid_uploaded_bytes_; }  // of uploaded_bytes()
  std::vector<glm::uvec4> download_brick_grid() const;  // x fastest; empty without one

 private:
  void take_header(const octree::Octree& tree);
  void take_surface_boxes(const octree::Octree& tree);
  void take_occupied_box(const octree::Octree& tree);
  void clear_occupied_cells();  // the volume's box and slabs (nothing to cut off)
  void take_level_grid(const octree::Octree& tree);
  void take_brick_grid(const octree::Octree& tree);
  GlBuffer node_buffer_, brick_buffer_;
  GlTexture node_texture_, brick_texture_;
  std::size_t node_capacity_ = 0;   // bytes
  std::size_t brick_capacity_ = 0;  // bytes
  glm::ivec3 dims_{0};
  int max_level_ = 0;
  int depth_ = 0;
  bool root_subdivided_ = false;
  bool uses_bricks_ = false;
  bool root_filled_ = false;
  std::uint64_t uploaded_bytes_ = 0;
  std::vector<SurfaceBox> surface_boxes_;
  int surface_level_ = 0;
  glm::ivec3 occupied_min_{0}, occupied_max_{0};
  int occupied_level_ = 0;
  std::array<glm::ivec2, kDiagonals.size()> diagonal_slabs_{};
  bool diagonal_slabs_pay_ = false;
  GlTexture grid_texture_;
  int grid_level_ = 0;
  std::vector<glm::uvec2> grid_cells_;  // what grid_texture_ holds, to send only what changed
  std::uint64_t grid_uploaded_bytes_ = 0;
  GlTexture brick_grid_texture_;
  bool has_brick_grid_ = false;
  std::vector<glm::uvec4> brick_grid_cells_;  // what brick_grid_texture_ holds
  std::uint64_t brick_grid_uploaded_bytes_ = 0;
};

}  // namespace rubble::render
