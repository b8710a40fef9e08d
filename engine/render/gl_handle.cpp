#include "rubble/render/gl_handle.hpp"

#include <algorithm>

#include "gl.hpp"

namespace rubble::render {

void delete_gl_buffer(std::uint32_t name) { glDeleteBuffers(1, &name); }
void delete_gl_texture(std::uint32_t name) { glDeleteTextures(1, &name); }

GlBuffer create_storage_buffer(std::size_t bytes) {
  GLuint name = 0;
  glCreateBuffers(1, &name);
  glNamedBufferStorage(name, static_cast<GLsizeiptr>(std::max<std::size_t>(bytes, 16)), nullptr, GL_DYNAMIC_STORAGE_BIT);
  return GlBuffer(name);
}

}  // namespace rubble::render
