#include "rubble/render/gpu_octree.hpp"

#include <algorithm>
#include <array>
#include <limits>

#include <glm/common.hpp>
#include <glm/vector_relational.hpp>

#include "gl.hpp"
#include "rubble/core/assert.hpp"
#include "rubble/render/level_grid.hpp"

namespace rubble::render {
namespace {

// (Re)creates `buffer` with at least `bytes`, and `texture`, the buffer texture the ray
// caster reads it through (RG32UI: one node or one brick per texel). Texel fetches, unlike
// SSBO loads, are gathered for a whole SIMD group on software renderers (llvmpipe reads an
// SSBO lane by lane) and go through the texture cache on hardware.
void ensure_capacity(GlBuffer& buffer, GlTexture& texture, std::size_t& capacity, std::size_t bytes) {
  bytes = std::max<std::size_t>(bytes, 16);
  if (buffer && capacity >= bytes) return;
  // Room to spare: a crater in a solid object adds nodes, and an edit that grows the tree a
  // little should still update in place.
  GLint max_texels = 0;
  glGetIntegerv(GL_MAX_TEXTURE_BUFFER_SIZE, &max_texels);
  const std::size_t max_bytes = static_cast<std::size_t>(max_texels) * 8;
  RUBBLE_ASSERT(bytes <= max_bytes, "GpuOctree: the octree has more nodes or bricks than a buffer texture holds "
                                    "(GL_MAX_TEXTURE_BUFFER_SIZE)");
  const std::size_t allocate = std::min(bytes + bytes / 2 + 4096, max_bytes);
  buffer = create_storage_buffer(allocate);
  capacity = allocate;
  GLuint name = 0;
  glCreateTextures(GL_TEXTURE_BUFFER, 1, &name);
  glTextureBuffer(name, GL_RG32UI, buffer.get());
  texture.reset(name);
}

}  // namespace

GpuOctree::GpuOctree(const octree::Octree& tree) { upload(tree); }

void GpuOctree::take_header(const octree::Octree& tree) {
  dims_ = tree.dims;
  max_level_ = tree.max_level;
  depth_ = tree.depth;
  root_subdivided_ = tree.root_subdivided;
  uses_bricks_ = tree.uses_bricks();
  root_filled_ = tree.root_filled;
  take_surface_boxes(tree);
  take_occupied_box(tree);
  take_level_grid(tree);
  take_brick_grid(tree);
}

namespace {

// Keeps `texture`, a 3D integer texture of side^3 texels, equal to `cells` (x fastest), `kept`
// being what it holds: a new texture when there is none (a move took it) or the size changed,
// else only the box of the cells that changed is sent (an edit changes a few of a grid's cells:
// those above it). Returns the bytes sent.
template <class Cell>
std::uint64_t keep_grid_texture(GlTexture& texture, GLenum internal_format, GLenum format, GLenum type, int side,
                                std::vector<Cell> cells, std::vector<Cell>& kept) {
  const bool fresh = !texture || kept.size() != cells.size();
  if (fresh) {
    GLuint name = 0;
    glCreateTextures(GL_TEXTURE_3D, 1, &name);
    glTextureStorage3D(name, 1, internal_format, side, side, side);
    // An integer texture with the default (linear) filters is incomplete and reads 0.
    glTextureParameteri(name, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTextureParameteri(name, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    texture.reset(name);
  }
  glm::ivec3 lo(0), hi(side - 1);
  if (!fresh) {
    lo = glm::ivec3(side);
    hi = glm::ivec3(-1);
    for (int z = 0, i = 0; z < side; ++z)
      for (int y = 0; y < side; ++y)
        for (int x = 0; x < side; ++x, ++i)
          if (cells[static_cast<std::size_t>(i)] != kept[static_cast<std::size_t>(i)]) {
            lo = glm::min(lo, glm::ivec3(x, y, z));
            hi = glm::max(hi, glm::ivec3(x, y, z));
          }
  }
  std::uint64_t bytes = 0;
  if (hi.x >= 0) {
    const glm::ivec3 size = hi - lo + 1;
    const Cell* first = cells.data() + (static_cast<std::size_t>(lo.z) * side + lo.y) * side + lo.x;
    texture_sub_box(texture.get(), glm::ivec3(side), lo, size, format, type, first);
    bytes = static_cast<std::uint64_t>(size.x) * size.y * size.z * sizeof(Cell);
  }
  kept = std::move(cells);
  return bytes;
}

}  // namespace

void GpuOctree::take_level_grid(const octree::Octree& tree) {
  grid_level_ = level_grid_level(tree, kLevelGridCap);
  if (grid_level_ == 0) return;
  const std::uint64_t bytes = keep_grid_texture(grid_texture_, GL_RG32UI, GL_RG_INTEGER, GL_UNSIGNED_INT,
                                                1 << grid_level_, level_grid(tree, grid_level_), grid_cells_);
  uploaded_bytes_ += bytes;
  grid_uploaded_bytes_ += bytes;
}

void GpuOctree::take_brick_grid(const octree::Octree& tree) {
  has_brick_grid_ = has_brick_mask_grid(tree) && tree.max_level - 2 <= kBrickGridMaxLevel;
  if (!has_brick_grid_) return;
  const std::uint64_t bytes = keep_grid_texture(brick_grid_texture_, GL_RGBA32UI, GL_RGBA_INTEGER, GL_UNSIGNED_INT,
                                                1 << (tree.max_level - 2), brick_mask_grid(tree), brick_grid_cells_);
  uploaded_bytes_ += bytes;
  brick_grid_uploaded_bytes_ += bytes;
}

namespace {

// The range of n . x over the box [lo, hi].
glm::ivec2 box_extent(glm::ivec3 n, glm::ivec3 lo, glm::ivec3 hi) {
  glm::ivec2 e(0);
  for (int i = 0; i < 3; ++i) {
    e.x += n[i] * (n[i] > 0 ? lo[i] : hi[i]);
    e.y += n[i] * (n[i] > 0 ? hi[i] : lo[i]);
  }
  return e;
}

constexpr int kNoExtent = std::numeric_limits<int>::min();

// How far the drawn cells of `tree` reach in direction `n` (components -1, 0 or 1): the
// largest n . x over the points x of any of them. Cells are the children of nodes down to
// `mask_level` (leaves higher up), clipped to the volume; the result is an integer, as cell
// corners are. Depth first with the child that reaches furthest taken first, and a subtree
// skipped when its cell cannot reach past the best so far, so only the nodes along that side
// are visited, not the tree. kNoExtent when no cell is drawn (never negated: the caller stops
// at the first kNoExtent, and a tree with one drawn cell has an extent in every direction).
int drawn_extent(const octree::Octree& tree, int mask_level, glm::ivec3 n) {
  struct Item {
    std::uint32_t node;
    glm::ivec3 min;
    int level;
  };
  auto reach = [&](const glm::ivec3& cmin, int log2) {  // max of n . x over the clipped cell
    return box_extent(n, cmin, glm::min(cmin + (1 << log2), tree.dims)).y;
  };
  int best = kNoExtent;
  std::vector<Item> todo{{0u, glm::ivec3(0), 0}};
  std::array<std::pair<int, Item>, 8> children;
  while (!todo.empty()) {
    const Item it = todo.back();
    todo.pop_back();
    const int child_log2 = tree.max_level - it.level - 1;
    if (reach(it.min, child_log2 + 1) <= best) continue;
    const octree::Node& node = tree.nodes[it.node];
    std::size_t count = 0;
    int rank = 0;
    for (int c = 0; c < 8; ++c) {
      if ((node.child_mask & (1u << c)) == 0) continue;
      const std::uint32_t child = node.first_child + static_cast<std::uint32_t>(rank++);
      const glm::ivec3 cmin = it.min + glm::ivec3(c & 1, (c >> 1) & 1, (c >> 2) & 1) * (1 << child_log2);
      if (glm::any(glm::greaterThanEqual(cmin, tree.dims))) continue;  // holds no voxel
      const int r = reach(cmin, child_log2);
      if (r <= best) continue;
      if ((node.leaf_mask & (1u << c)) != 0 || it.level + 1 > mask_level)
        best = r;
      else {  // kept sorted by reach (insertion: at most 8)
        std::size_t at = count++;
        for (; at > 0 && children[at - 1].first > r; --at) children[at] = children[at - 1];
        children[at] = {r, Item{child, cmin, it.level + 1}};
      }
    }
    // The child that reaches furthest is pushed last, so it is taken first.
    for (std::size_t i = 0; i < count; ++i)
      if (children[i].first > best) todo.push_back(children[i].second);
  }
  return best;
}

}  // namespace

void GpuOctree::take_occupied_box(const octree::Octree& tree) {
  clear_occupied_cells();
  const int mask_level = deepest_masked_level(tree);
  if (!tree.root_subdivided || mask_level < 0 || tree.nodes.empty()) return;
  glm::ivec3 lo, hi;
  for (int axis = 0; axis < 3; ++axis) {
    glm::ivec3 n(0);
    n[axis] = 1;
    hi[axis] = drawn_extent(tree, mask_level, n);
    if (hi[axis] == kNoExtent) return;  // nothing drawn: the whole box is as good
    lo[axis] = -drawn_extent(tree, mask_level, -n);
  }
  occupied_min_ = lo;
  occupied_max_ = hi;
  occupied_level_ = mask_level + 1;
  for (std::size_t i = 0; i < kDiagonals.size(); ++i) {
    const glm::ivec3 n = kDiagonals[i];
    const glm::ivec2 slab(-drawn_extent(tree, mask_level, -n), drawn_extent(tree, mask_level, n));
    diagonal_slabs_[i] = slab;
    const glm::ivec2 box = box_extent(n, lo, hi);
    if (10 * ((slab.x - box.x) + (box.y - slab.y)) >= box.y - box.x) diagonal_slabs_pay_ = true;
  }
}

void GpuOctree::clear_occupied_cells() {
  // The volume's box, and the slabs it reaches across: nothing cut off it.
  occupied_min_ = glm::ivec3(0);
  occupied_max_ = dims_;
  occupied_level_ = 0;
  for (std::size_t i = 0; i < kDiagonals.size(); ++i) diagonal_slabs_[i] = box_extent(kDiagonals[i], glm::ivec3(0), dims_);
  diagonal_slabs_pay_ = false;
}

void GpuOctree::take_surface_boxes(const octree::Octree& tree) {
  surface_boxes_.clear();
  // The deepest level whose nodes are all there with their children's masks: a progressive
  // build has levels 0..ready_level; nodes at the tree's depth are leaves.
  int present = std::min(tree.depth, tree.node_levels - 1);
  if (!tree.complete) present = std::min(present, tree.ready_level);
  surface_level_ = std::min(tree.max_level - kSurfaceBoxLog2, present);
  if (!tree.root_subdivided || surface_level_ < 1 || tree.nodes.empty()) {
    surface_level_ = 0;
    return;
  }
  struct Item {
    std::uint32_t node;
    glm::ivec3 min;
    int level;
  };
  std::vector<Item> todo{{0u, glm::ivec3(0), 0}};
  while (!todo.empty()) {
    const Item it = todo.back();
    todo.pop_back();
    const octree::Node& n = tree.nodes[it.node];
    const int child_log2 = tree.max_level - it.level - 1;
    int rank = 0;
    for (int c = 0; c < 8; ++c) {
      if ((n.child_mask & (1u << c)) == 0) continue;
      const std::uint32_t child = n.first_child + static_cast<std::uint32_t>(rank++);
      const glm::ivec3 cmin = it.min + glm::ivec3(c & 1, (c >> 1) & 1, (c >> 2) & 1) * (1 << child_log2);
      if (glm::any(glm::greaterThanEqual(cmin, tree.dims))) continue;  // holds no voxel
      const bool leaf = (n.leaf_mask & (1u << c)) != 0 || it.level + 1 >= tree.depth;
      if (leaf || it.level + 1 == surface_level_)
        surface_boxes_.push_back({cmin, child_log2, child, it.level + 1, leaf});
      else
        todo.push_back({child, cmin, it.level + 1});
    }
  }
  // The hull faces: a face is kept unless every cell of the box level across it is occupied.
  const int n = 1 << surface_level_;
  const int cell_log2 = tree.max_level - surface_level_;
  std::vector<std::uint8_t> occupied(static_cast<std::size_t>(n) * n * n, 0);
  auto at = [&](glm::ivec3 c) { return (static_cast<std::size_t>(c.z) * n + c.y) * n + c.x; };
  for (const SurfaceBox& b : surface_boxes_) {
    const glm::ivec3 lo = b.min >> cell_log2;
    const int k = 1 << (b.size_log2 - cell_log2);
    for (int z = 0; z < k; ++z)
      for (int y = 0; y < k; ++y)
        for (int x = 0; x < k; ++x) occupied[at(lo + glm::ivec3(x, y, z))] = 1;
  }
  for (SurfaceBox& b : surface_boxes_) {
    const glm::ivec3 lo = b.min >> cell_log2;
    const int k = 1 << (b.size_log2 - cell_log2);
    b.faces = 0;
    for (int axis = 0; axis < 3; ++axis)
      for (int side = 0; side < 2; ++side) {
        const int across = side == 0 ? lo[axis] - 1 : lo[axis] + k;
        bool covered = across >= 0 && across < n;
        const int u = (axis + 1) % 3, w = (axis + 2) % 3;
        for (int i = 0; covered && i < k; ++i)
          for (int j = 0; covered && j < k; ++j) {
            glm::ivec3 c = lo;
            c[axis] = across;
            c[u] += i;
            c[w] += j;
            covered = occupied[at(c)] != 0;
          }
        if (!covered) b.faces = static_cast<std::uint8_t>(b.faces | (1u << (2 * axis + side)));
      }
  }
  std::erase_if(surface_boxes_, [](const SurfaceBox& b) { return b.faces == 0; });
}

void GpuOctree::reserve(std::size_t nodes, std::size_t bricks) {
  ensure_capacity(node_buffer_, node_texture_, node_capacity_, nodes * sizeof(octree::Node));
  ensure_capacity(brick_buffer_, brick_texture_, brick_capacity_, bricks * sizeof(std::uint64_t));
}

void GpuOctree::set_gpu_header(glm::ivec3 dims, int max_level, int depth, bool root_subdivided, bool root_filled) {
  dims_ = dims;
  max_level_ = max_level;
  depth_ = depth;
  root_subdivided_ = root_subdivided;
  uses_bricks_ = max_level >= 2 && depth >= max_level - 1;
  root_filled_ = root_filled;
  surface_boxes_.clear();
  surface_level_ = 0;
  clear_occupied_cells();
  grid_level_ = 0;
  has_brick_grid_ = false;
}

void GpuOctree::upload(const octree::Octree& tree) {
  RUBBLE_ASSERT(!tree.nodes.empty(), "GpuOctree: an octree always has its root");
  take_header(tree);
  const std::size_t node_bytes = tree.nodes.size() * sizeof(octree::Node);
  const std::size_t brick_bytes = tree.bricks.size() * sizeof(std::uint64_t);
  ensure_capacity(node_buffer_, node_texture_, node_capacity_, node_bytes);
  ensure_capacity(brick_buffer_, brick_texture_, brick_capacity_, brick_bytes);
  glNamedBufferSubData(node_buffer_.get(), 0, static_cast<GLsizeiptr>(node_bytes), tree.nodes.data());
  if (brick_bytes > 0)
    glNamedBufferSubData(brick_buffer_.get(), 0, static_cast<GLsizeiptr>(brick_bytes), tree.bricks.data());
  uploaded_bytes_ += node_bytes + brick_bytes;
}

namespace {
// The first `count` elements of a buffer of `capacity` bytes.
template <class T>
std::vector<T> read_buffer(GLuint buffer, std::size_t capacity, std::size_t count) {
  RUBBLE_ASSERT(count * sizeof(T) <= capacity, "GpuOctree download: more than the buffer holds");
  std::vector<T> out(count);
  if (count > 0) glGetNamedBufferSubData(buffer, 0, static_cast<GLsizeiptr>(count * sizeof(T)), out.data());
  return out;
}
}  // namespace

std::vector<octree::Node> GpuOctree::download_nodes(std::size_t nodes) const {
  return read_buffer<octree::Node>(node_buffer_.get(), node_capacity_, nodes);
}

std::vector<glm::uvec2> GpuOctree::download_grid() const {
  if (grid_level_ == 0) return {};
  const std::size_t side = std::size_t{1} << grid_level_;
  std::vector<glm::uvec2> cells(side * side * side);
  glGetTextureImage(grid_texture_.get(), 0, GL_RG_INTEGER, GL_UNSIGNED_INT,
                    static_cast<GLsizei>(cells.size() * sizeof(glm::uvec2)), cells.data());
  return cells;
}

std::vector<glm::uvec4> GpuOctree::download_brick_grid() const {
  if (!has_brick_grid_) return {};
  const std::size_t side = std::size_t{1} << (max_level_ - 2);
  std::vector<glm::uvec4> cells(side * side * side);
  glGetTextureImage(brick_grid_texture_.get(), 0, GL_RGBA_INTEGER, GL_UNSIGNED_INT,
                    static_cast<GLsizei>(cells.size() * sizeof(glm::uvec4)), cells.data());
  return cells;
}

std::vector<std::uint64_t> GpuOctree::download_bricks(std::size_t bricks) const {
  return read_buffer<std::uint64_t>(brick_buffer_.get(), brick_capacity_, bricks);
}

bool GpuOctree::fits(const octree::Octree& tree) const {
  return node_buffer_ && tree.nodes.size() * sizeof(octree::Node) <= node_capacity_ &&
         tree.bricks.size() * sizeof(std::uint64_t) <= brick_capacity_;
}

void GpuOctree::update_range(const octree::Octree& tree, std::size_t first, std::size_t count,
                             std::size_t first_brick, std::size_t brick_count) {
  RUBBLE_ASSERT(first + count <= tree.nodes.size() && (first + count) * sizeof(octree::Node) <= node_capacity_,
                "GpuOctree::update_range: node range outside the uploaded buffer");
  RUBBLE_ASSERT(first_brick + brick_count <= tree.bricks.size() &&
                    (first_brick + brick_count) * sizeof(std::uint64_t) <= brick_capacity_,
                "GpuOctree::update_range: brick range outside the uploaded buffer");
  take_header(tree);
  if (count > 0)
    glNamedBufferSubData(node_buffer_.get(), static_cast<GLintptr>(first * sizeof(octree::Node)),
                         static_cast<GLsizeiptr>(count * sizeof(octree::Node)), tree.nodes.data() + first);
  if (brick_count > 0)
    glNamedBufferSubData(brick_buffer_.get(), static_cast<GLintptr>(first_brick * sizeof(std::uint64_t)),
                         static_cast<GLsizeiptr>(brick_count * sizeof(std::uint64_t)),
                         tree.bricks.data() + first_brick);
  uploaded_bytes_ += count * sizeof(octree::Node) + brick_count * sizeof(std::uint64_t);
}

void GpuOctree::update_ranges(const octree::Octree& tree, const std::vector<octree::IndexRange>& node_ranges,
                              const std::vector<octree::IndexRange>& brick_ranges) {
  RUBBLE_ASSERT(fits(tree), "GpuOctree::update_ranges: the tree outgrew the uploaded buffers");
  take_header(tree);
  const auto send = [this](GLuint buffer, const auto& items, const std::vector<octree::IndexRange>& ranges) {
    constexpr std::size_t size = sizeof(items[0]);
    for (const octree::IndexRange& r : ranges) {
      RUBBLE_ASSERT(std::size_t{r.first} + r.count <= items.size(), "GpuOctree::update_ranges: range outside the tree");
      glNamedBufferSubData(buffer, static_cast<GLintptr>(std::size_t{r.first} * size),
                           static_cast<GLsizeiptr>(std::size_t{r.count} * size), items.data() + r.first);
      uploaded_bytes_ += std::size_t{r.count} * size;
    }
  };
  send(node_buffer_.get(), tree.nodes, node_ranges);
  send(brick_buffer_.get(), tree.bricks, brick_ranges);
}

}  // namespace rubble::render
