#include "rubble/render/shader_program.hpp"

#include <glm/gtc/type_ptr.hpp>

#include "gl.hpp"
#include "rubble/render/shader_source.hpp"

namespace rubble::render {
namespace {

Result<GLuint> compile(GLenum stage, const std::string& file, const std::vector<std::string>& defines) {
  RUBBLE_TRY(const ShaderSource source, load_shader_source(file, defines));
  const GLuint shader = glCreateShader(stage);
  const char* text = source.text.c_str();
  glShaderSource(shader, 1, &text, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok == GL_FALSE) {
    GLint length = 0;
    glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<std::size_t>(length > 0 ? length : 1), '\0');
    glGetShaderInfoLog(shader, length, nullptr, log.data());
    glDeleteShader(shader);
    return make_error("shader ", file, " does not compile:\n", map_shader_log(log.c_str(), source.files));
  }
  return shader;
}

}  // namespace

// Links the compiled stages into a program (the stages are deleted either way).
Result<ShaderProgram> ShaderProgram::link(std::initializer_list<std::uint32_t> stages, const std::string& failure) {
  const GLuint program = glCreateProgram();
  for (std::uint32_t stage : stages) glAttachShader(program, stage);
  glLinkProgram(program);
  for (std::uint32_t stage : stages) glDeleteShader(stage);
  GLint ok = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (ok == GL_FALSE) {
    GLint length = 0;
    glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<std::size_t>(length > 0 ? length : 1), '\0');
    glGetProgramInfoLog(program, length, nullptr, log.data());
    glDeleteProgram(program);
    return make_error(failure, ":\n", log.c_str());
  }
  ShaderProgram p;
  p.id_ = program;
  return p;
}

Result<ShaderProgram> ShaderProgram::build(const std::string& vertex_file, const std::string& fragment_file,
                                           const std::vector<std::string>& defines) {
  RUBBLE_TRY(const GLuint vs, compile(GL_VERTEX_SHADER, vertex_file, defines));
  auto fs = compile(GL_FRAGMENT_SHADER, fragment_file, defines);
  if (!fs) {
    glDeleteShader(vs);
    return fs.error();
  }
  return link({vs, fs.value()}, "shaders " + vertex_file + " + " + fragment_file + " do not link");
}

Result<ShaderProgram> ShaderProgram::build_compute(const std::string& compute_file,
                                                   const std::vector<std::string>& defines) {
  RUBBLE_TRY(const GLuint cs, compile(GL_COMPUTE_SHADER, compute_file, defines));
  return link({cs}, "shader " + compute_file + " does not link");
}

ShaderProgram::~ShaderProgram() {
  if (id_ != 0) glDeleteProgram(id_);
}

ShaderProgram::ShaderProgram(ShaderProgram&& other) noexcept
    : id_(other.id_), locations_(std::move(other.locations_)) {
  other.id_ = 0;
}

ShaderProgram& ShaderProgram::operator=(ShaderProgram&& other) noexcept {
  if (this != &other) {
    if (id_ != 0) glDeleteProgram(id_);
    id_ = other.id_;
    locations_ = std::move(other.locations_);
    other.id_ = 0;
  }
  return *this;
}

void ShaderProgram::use() const { glUseProgram(id_); }

int ShaderProgram::location(const char* name) {
  auto it = locations_.find(name);
  if (it != locations_.end()) return it->second;
  const int loc = glGetUniformLocation(id_, name);
  locations_.emplace(name, loc);
  return loc;
}

void ShaderProgram::set(const char* name, int v) { glProgramUniform1i(id_, location(name), v); }
void ShaderProgram::set(const char* name, float v) { glProgramUniform1f(id_, location(name), v); }
void ShaderProgram::set(const char* name, glm::ivec3 v) { glProgramUniform3i(id_, location(name), v.x, v.y, v.z); }
void ShaderProgram::set(const char* name, glm::vec3 v) { glProgramUniform3f(id_, location(name), v.x, v.y, v.z); }
void ShaderProgram::set(const char* name, glm::vec4 v) { glProgramUniform4f(id_, location(name), v.x, v.y, v.z, v.w); }
void ShaderProgram::set(const char* name, const glm::mat3& m) {
  glProgramUniformMatrix3fv(id_, location(name), 1, GL_FALSE, glm::value_ptr(m));
}
void ShaderProgram::set(const char* name, const glm::mat4& m) {
  glProgramUniformMatrix4fv(id_, location(name), 1, GL_FALSE, glm::value_ptr(m));
}
void ShaderProgram::set(const char* name, std::span<const glm::vec2> v) {
  RUBBLE_ASSERT(!v.empty(), "ShaderProgram::set: an empty uniform array");
  glProgramUniform2fv(id_, location(name), static_cast<GLsizei>(v.size()), glm::value_ptr(v[0]));
}

}  // namespace rubble::render
