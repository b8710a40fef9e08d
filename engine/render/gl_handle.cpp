#include "rubble/render/gl_handle.hpp"

#include "gl.hpp"

namespace rubble::render {

void delete_gl_buffer(std::uint32_t name) { glDeleteBuffers(1, &name); }
void delete_gl_texture(std::uint32_t name) { glDeleteTextures(1, &name); }

}  // namespace rubble::render
