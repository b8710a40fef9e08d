#include "rubble/render/gpu_octree.hpp"

#include <algorithm>
#include <utility>

#include "gl.hpp"
#include "rubble/core/assert.hpp"

namespace rubble::render {
namespace {

// (Re)creates `buffer` with at least `bytes` (never 0: an empty SSBO cannot be bound).
void ensure_capacity(GLuint& buffer, std::size_t& capacity, std::size_t bytes) {
  bytes = std::max<std::size_t>(bytes, 16);
  if (buffer != 0 && capacity >= bytes) return;
  if (buffer != 0) glDeleteBuffers(1, &buffer);
  // Room to spare: a crater in a solid object adds nodes, and an edit that grows the tree a
  // little should still update in place.
  const std::size_t allocate = bytes + bytes / 2 + 4096;
  glCreateBuffers(1, &buffer);
  glNamedBufferStorage(buffer, static_cast<GLsizeiptr>(allocate), nullptr, GL_DYNAMIC_STORAGE_BIT);
  capacity = allocate;
}

}  // namespace

GpuOctree::GpuOctree(const octree::Octree& tree) { upload(tree); }

GpuOctree::~GpuOctree() { release(); }

void GpuOctree::release() {
  if (node_buffer_ != 0) glDeleteBuffers(1, &node_buffer_);
  if (brick_buffer_ != 0) glDeleteBuffers(1, &brick_buffer_);
  node_buffer_ = brick_buffer_ = 0;
  node_capacity_ = brick_capacity_ = 0;
}

GpuOctree::GpuOctree(GpuOctree&& other) noexcept { *this = std::move(other); }

GpuOctree& GpuOctree::operator=(GpuOctree&& other) noexcept {
  if (this != &other) {
    release();
    node_buffer_ = std::exchange(other.node_buffer_, 0u);
    brick_buffer_ = std::exchange(other.brick_buffer_, 0u);
    node_capacity_ = std::exchange(other.node_capacity_, 0u);
    brick_capacity_ = std::exchange(other.brick_capacity_, 0u);
    dims_ = other.dims_;
    max_level_ = other.max_level_;
    depth_ = other.depth_;
    root_subdivided_ = other.root_subdivided_;
    uses_bricks_ = other.uses_bricks_;
    root_filled_ = other.root_filled_;
    uploaded_bytes_ = other.uploaded_bytes_;
  }
  return *this;
}

void GpuOctree::take_header(const octree::Octree& tree) {
  dims_ = tree.dims;
  max_level_ = tree.max_level;
  depth_ = tree.depth;
  root_subdivided_ = tree.root_subdivided;
  uses_bricks_ = tree.uses_bricks();
  root_filled_ = tree.root_filled;
}

void GpuOctree::upload(const octree::Octree& tree) {
  RUBBLE_ASSERT(!tree.nodes.empty(), "GpuOctree: an octree always has its root");
  take_header(tree);
  const std::size_t node_bytes = tree.nodes.size() * sizeof(octree::Node);
  const std::size_t brick_bytes = tree.bricks.size() * sizeof(std::uint64_t);
  ensure_capacity(node_buffer_, node_capacity_, node_bytes);
  ensure_capacity(brick_buffer_, brick_capacity_, brick_bytes);
  glNamedBufferSubData(node_buffer_, 0, static_cast<GLsizeiptr>(node_bytes), tree.nodes.data());
  if (brick_bytes > 0)
    glNamedBufferSubData(brick_buffer_, 0, static_cast<GLsizeiptr>(brick_bytes), tree.bricks.data());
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
  return read_buffer<octree::Node>(node_buffer_, node_capacity_, nodes);
}

std::vector<std::uint64_t> GpuOctree::download_bricks(std::size_t bricks) const {
  return read_buffer<std::uint64_t>(brick_buffer_, brick_capacity_, bricks);
}

bool GpuOctree::fits(const octree::Octree& tree) const {
  return node_buffer_ != 0 && tree.nodes.size() * sizeof(octree::Node) <= node_capacity_ &&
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
    glNamedBufferSubData(node_buffer_, static_cast<GLintptr>(first * sizeof(octree::Node)),
                         static_cast<GLsizeiptr>(count * sizeof(octree::Node)), tree.nodes.data() + first);
  if (brick_count > 0)
    glNamedBufferSubData(brick_buffer_, static_cast<GLintptr>(first_brick * sizeof(std::uint64_t)),
                         static_cast<GLsizeiptr>(brick_count * sizeof(std::uint64_t)),
                         tree.bricks.data() + first_brick);
  uploaded_bytes_ += count * sizeof(octree::Node) + brick_count * sizeof(std::uint64_t);
}

}  // namespace rubble::render
