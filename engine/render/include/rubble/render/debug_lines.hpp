#pragma once
// DebugLines: world-space line segments drawn over the ray-cast objects with depth testing
// against the depth they wrote (gl_FragDepth), for octree wire-frames of one level (the 2011
// study's view) and bounding boxes. Lines are collected on the CPU and sent once per draw.

#include <cstdint>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "rubble/core/result.hpp"
#include "rubble/octree/octree.hpp"
#include "rubble/render/camera.hpp"
#include "rubble/render/shader_program.hpp"

namespace rubble::render {

class RenderTarget;

class DebugLines {
 public:
  static Result<DebugLines> create();
  ~DebugLines();
  DebugLines(DebugLines&& other) noexcept;
  DebugLines& operator=(DebugLines&& other) noexcept;
  DebugLines(const DebugLines&) = delete;
  DebugLines& operator=(const DebugLines&) = delete;

  void clear() { vertices_.clear(); }
  void add_line(glm::vec3 a, glm::vec3 b, glm::vec4 colour);
  // The 12 edges of the box [lo, hi] given in the coordinates `model` maps to world.
  void add_box(const glm::mat4& model, glm::vec3 lo, glm::vec3 hi, glm::vec4 colour);
  std::size_t line_count() const { return vertices_.size() / 2; }
  // Draws over what `target` holds (no clear), depth-tested.
  void draw(RenderTarget& target, const Camera& camera);

 private:
  DebugLines() = default;
  struct Vertex {
    glm::vec3 position;
    glm::vec4 colour;
  };
  std::vector<Vertex> vertices_;
  ShaderProgram program_;
  std::uint32_t vao_ = 0;
  std::uint32_t vbo_ = 0;
  std::size_t capacity_ = 0;  // vertices
};

// The boxes of the nodes of `level` (0..the last level held in `tree.nodes`, clamped), voxel
// coordinates placed by `model`. Returns how many boxes were added.
std::size_t add_octree_level(DebugLines& lines, const octree::Octree& tree, int level, const glm::mat4& model,
                             glm::vec4 colour = glm::vec4(1.0f, 0.9f, 0.2f, 1.0f));

}  // namespace rubble::render
