#include "rubble/render/debug_lines.hpp"

#include <algorithm>
#include <bit>
#include <cstddef>
#include <utility>

#include "gl.hpp"
#include "rubble/render/render_target.hpp"

namespace rubble::render {

Result<DebugLines> DebugLines::create() {
  DebugLines d;
  RUBBLE_TRY(d.program_, ShaderProgram::build("lines.vert", "lines.frag"));
  glCreateVertexArrays(1, &d.vao_);
  glEnableVertexArrayAttrib(d.vao_, 0);
  glEnableVertexArrayAttrib(d.vao_, 1);
  glVertexArrayAttribFormat(d.vao_, 0, 3, GL_FLOAT, GL_FALSE, static_cast<GLuint>(offsetof(Vertex, position)));
  glVertexArrayAttribFormat(d.vao_, 1, 4, GL_FLOAT, GL_FALSE, static_cast<GLuint>(offsetof(Vertex, colour)));
  glVertexArrayAttribBinding(d.vao_, 0, 0);
  glVertexArrayAttribBinding(d.vao_, 1, 0);
  return d;
}

DebugLines::~DebugLines() {
  if (vbo_ != 0) glDeleteBuffers(1, &vbo_);
  if (vao_ != 0) glDeleteVertexArrays(1, &vao_);
}

DebugLines::DebugLines(DebugLines&& other) noexcept { *this = std::move(other); }

DebugLines& DebugLines::operator=(DebugLines&& other) noexcept {
  if (this != &other) {
    if (vbo_ != 0) glDeleteBuffers(1, &vbo_);
    if (vao_ != 0) glDeleteVertexArrays(1, &vao_);
    vertices_ = std::move(other.vertices_);
    program_ = std::move(other.program_);
    vao_ = std::exchange(other.vao_, 0u);
    vbo_ = std::exchange(other.vbo_, 0u);
    capacity_ = std::exchange(other.capacity_, 0u);
  }
  return *this;
}

void DebugLines::add_line(glm::vec3 a, glm::vec3 b, glm::vec4 colour) {
  vertices_.push_back({a, colour});
  vertices_.push_back({b, colour});
}

void DebugLines::add_box(const glm::mat4& model, glm::vec3 lo, glm::vec3 hi, glm::vec4 colour) {
  glm::vec3 corner[8];
  for (int i = 0; i < 8; ++i) {
    const glm::vec3 p((i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y, (i & 4) ? hi.z : lo.z);
    corner[i] = glm::vec3(model * glm::vec4(p, 1.0f));
  }
  for (int i = 0; i < 8; ++i)
    for (int axis = 0; axis < 3; ++axis)
      if ((i & (1 << axis)) == 0) add_line(corner[i], corner[i | (1 << axis)], colour);
}

void DebugLines::draw(RenderTarget& target, const Camera& camera) {
  if (vertices_.empty()) return;
  if (vertices_.size() > capacity_) {
    if (vbo_ != 0) glDeleteBuffers(1, &vbo_);
    capacity_ = std::max<std::size_t>(vertices_.size(), 1024);
    glCreateBuffers(1, &vbo_);
    glNamedBufferStorage(vbo_, static_cast<GLsizeiptr>(capacity_ * sizeof(Vertex)), nullptr, GL_DYNAMIC_STORAGE_BIT);
    glVertexArrayVertexBuffer(vao_, 0, vbo_, 0, sizeof(Vertex));
  }
  glNamedBufferSubData(vbo_, 0, static_cast<GLsizeiptr>(vertices_.size() * sizeof(Vertex)), vertices_.data());
  target.bind();
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDisable(GL_CULL_FACE);
  program_.use();
  program_.set("u_view_proj", camera.projection(float(target.width()) / float(target.height())) * camera.view());
  glBindVertexArray(vao_);
  glDrawArrays(GL_LINES, 0, static_cast<GLsizei>(vertices_.size()));
  glBindVertexArray(0);
}

std::size_t add_octree_level(DebugLines& lines, const octree::Octree& tree, int level, const glm::mat4& model,
                             glm::vec4 colour) {
  RUBBLE_ASSERT(!tree.nodes.empty(), "an octree always has its root");
  level = std::clamp(level, 0, std::min(tree.node_levels - 1, tree.depth));
  // Walk down from the root, keeping each node's cell, to the requested level.
  struct Cell {
    std::uint32_t node;
    glm::ivec3 origin;
  };
  std::vector<Cell> current{{0, glm::ivec3(0)}}, next;
  for (int d = 0; d < level; ++d) {
    next.clear();
    const int child_size = tree.side() >> (d + 1);
    for (const Cell& c : current) {
      const octree::Node& n = tree.nodes[c.node];
      if (d == 0 && !tree.root_subdivided) continue;
      std::uint32_t k = 0;
      for (unsigned bit = 0; bit < 8; ++bit) {
        if ((n.child_mask & (1u << bit)) == 0) continue;
        const glm::ivec3 o = c.origin + child_size * glm::ivec3(bit & 1, (bit >> 1) & 1, (bit >> 2) & 1);
        // A leaf child has no children of its own: it is drawn at its level only.
        if ((n.leaf_mask & (1u << bit)) == 0 || d + 1 == level) next.push_back({n.first_child + k, o});
        ++k;
      }
    }
    std::swap(current, next);
  }
  const int size = tree.side() >> level;
  const glm::vec3 dims(tree.dims);
  for (const Cell& c : current) {
    const glm::vec3 lo = glm::vec3(c.origin);
    lines.add_box(model, glm::min(lo, dims), glm::min(lo + float(size), dims), colour);
  }
  return current.size();
}

}  // namespace rubble::render
