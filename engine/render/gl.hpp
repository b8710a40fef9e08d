#pragma once
// The GL entry points (libepoxy), for this module's sources only: public headers keep GL out so
// that users of rubble::render need no GL headers.
#include <epoxy/gl.h>

#include <glm/vec3.hpp>

namespace rubble::render {

// Sends the box [min, min + size) of a 3D texture straight from an x-fastest array of the
// texture's `dims` (`first` points at the box's first texel in it): the unpack row length and
// image height let GL pick the box out of the whole array without a staging copy.
inline void texture_sub_box(GLuint texture, glm::ivec3 dims, glm::ivec3 min, glm::ivec3 size, GLenum format,
                            GLenum type, const void* first) {
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, dims.x);
  glPixelStorei(GL_UNPACK_IMAGE_HEIGHT, dims.y);
  glTextureSubImage3D(texture, 0, min.x, min.y, min.z, size.x, size.y, size.z, format, type, first);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glPixelStorei(GL_UNPACK_IMAGE_HEIGHT, 0);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
}

}  // namespace rubble::render
