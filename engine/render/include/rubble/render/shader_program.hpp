#pragma once
// ShaderProgram: a linked GLSL program built from files in shaders/ (see shader_source.hpp),
// with uniform setters by name. Compile and link errors come back as Result errors naming the
// file, line and the driver's message.

#include <cstdint>
#include <initializer_list>
#include <span>
#include <string>
#include <unordered_map>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "rubble/core/result.hpp"

namespace rubble::render {

class ShaderProgram {
 public:
  ShaderProgram() = default;
  // Vertex + fragment program; `defines` select a variant ("MODE_SOLID", "USE_OCTREE 1").
  static Result<ShaderProgram> build(const std::string& vertex_file, const std::string& fragment_file,
                                     const std::vector<std::string>& defines = {});
  // Compute program (GLSL 4.50 compute shaders, e.g. the octree generation passes).
  static Result<ShaderProgram> build_compute(const std::string& compute_file,
                                             const std::vector<std::string>& defines = {});
  ~ShaderProgram();
  ShaderProgram(ShaderProgram&& other) noexcept;
  ShaderProgram& operator=(ShaderProgram&& other) noexcept;
  ShaderProgram(const ShaderProgram&) = delete;
  ShaderProgram& operator=(const ShaderProgram&) = delete;

  bool valid() const { return id_ != 0; }
  std::uint32_t id() const { return id_; }
  void use() const;
  // Setters on the bound program; a name the linker removed is ignored.
  void set(const char* name, int v);
  void set(const char* name, float v);
  void set(const char* name, glm::ivec3 v);
  void set(const char* name, glm::vec3 v);
  void set(const char* name, glm::vec4 v);
  void set(const char* name, const glm::mat3& m);
  void set(const char* name, const glm::mat4& m);
  void set(const char* name, std::span<const glm::vec2> v);  // a vec2 array from its first element

 private:
  // Links compiled stages (GL shader names; deleted either way); `failure` starts the error.
  static Result<ShaderProgram> link(std::initializer_list<std::uint32_t> stages, const std::string& failure);
  int location(const char* name);
  std::uint32_t id_ = 0;
  std::unordered_map<std::string, int> locations_;
};

}  // namespace rubble::render
