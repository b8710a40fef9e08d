#pragma once
// GlBuffer, GlTexture: an owned GL object name, deleted with its owner and moved with it, so
// that classes holding GL objects get their moves and destructor from the compiler instead of
// a hand-kept list of fields. No GL headers here (the public headers keep GL out).

#include <cstddef>
#include <cstdint>
#include <utility>

namespace rubble::render {

void delete_gl_buffer(std::uint32_t name);
void delete_gl_texture(std::uint32_t name);

template <void (*Delete)(std::uint32_t)>
class GlHandle {
 public:
  GlHandle() = default;
  explicit GlHandle(std::uint32_t name) : name_(name) {}
  ~GlHandle() { reset(); }
  GlHandle(GlHandle&& other) noexcept : name_(std::exchange(other.name_, 0u)) {}
  GlHandle& operator=(GlHandle&& other) noexcept {
    if (this != &other) reset(std::exchange(other.name_, 0u));
    return *this;
  }
  GlHandle(const GlHandle&) = delete;
  GlHandle& operator=(const GlHandle&) = delete;

  // Deletes the object held (if any) and takes `name`.
  void reset(std::uint32_t name = 0) {
    if (name_ != 0) Delete(name_);
    name_ = name;
  }
  std::uint32_t get() const { return name_; }
  explicit operator bool() const { return name_ != 0; }

 private:
  std::uint32_t name_ = 0;
};

using GlBuffer = GlHandle<&delete_gl_buffer>;
using GlTexture = GlHandle<&delete_gl_texture>;

// A new immutable buffer of at least `bytes` (never 0: an empty buffer cannot be bound),
// contents undefined, updated with glNamedBufferSubData (GL_DYNAMIC_STORAGE_BIT).
GlBuffer create_storage_buffer(std::size_t bytes);

}  // namespace rubble::render
