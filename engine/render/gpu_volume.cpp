#include "rubble/render/gpu_volume.hpp"

#include <utility>

#include "gl.hpp"

namespace rubble::render {
namespace {

GLuint make_volume_texture(GLenum internal_format, glm::ivec3 dims) {
  GLuint tex = 0;
  glCreateTextures(GL_TEXTURE_3D, 1, &tex);
  glTextureStorage3D(tex, 1, internal_format, dims.x, dims.y, dims.z);
  // Integer indices are fetched exactly; scalars are filtered trilinearly by the marcher.
  const GLint filter = internal_format == GL_R8UI ? GL_NEAREST : GL_LINEAR;
  glTextureParameteri(tex, GL_TEXTURE_MIN_FILTER, filter);
  glTextureParameteri(tex, GL_TEXTURE_MAG_FILTER, filter);
  glTextureParameteri(tex, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTextureParameteri(tex, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTextureParameteri(tex, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
  return tex;
}

// Sends the voxels of `box` straight from the volume's x-fastest array.
template <class T>
std::size_t upload_box(GLuint tex, const voxel::DenseVolume<T>& volume, const voxel::DirtyBox& dirty,
                       GLenum format, GLenum type) {
  const voxel::DirtyBox box = dirty.clamped(volume.dims());
  if (box.empty()) return 0;
  const T* first = volume.data().data() + volume.index(box.min.x, box.min.y, box.min.z);
  texture_sub_box(tex, volume.dims(), box.min, box.size(), format, type, first);
  return static_cast<std::size_t>(box.voxel_count()) * sizeof(T);
}

}  // namespace

GpuVolume GpuVolume::from_material(const voxel::MaterialVolume& material) {
  GpuVolume v;
  v.kind_ = VolumeKind::Material;
  v.dims_ = material.indices.dims();
  v.spacing_ = material.indices.spacing();
  v.volume_tex_ = make_volume_texture(GL_R8UI, v.dims_);
  v.update_region(material.indices, {glm::ivec3(0), v.dims_});
  v.set_palette(material.palette);
  return v;
}

GpuVolume GpuVolume::from_scalar(const voxel::ScalarVolume& volume, const voxel::TransferFunction& tf) {
  GpuVolume v;
  std::visit([&](const auto& vol) {
    using T = typename std::decay_t<decltype(vol)>::value_type;
    v.kind_ = sizeof(T) == 1 ? VolumeKind::Scalar8 : VolumeKind::Scalar16;
    v.dims_ = vol.dims();
    v.spacing_ = vol.spacing();
    v.volume_tex_ = make_volume_texture(sizeof(T) == 1 ? GL_R8 : GL_R16, v.dims_);
    v.update_region(vol, {glm::ivec3(0), v.dims_});
  }, volume);
  v.set_transfer_function(tf);
  return v;
}

GpuVolume::~GpuVolume() { release(); }

void GpuVolume::release() {
  if (volume_tex_ != 0) glDeleteTextures(1, &volume_tex_);
  if (lookup_tex_ != 0) glDeleteTextures(1, &lookup_tex_);
  volume_tex_ = lookup_tex_ = 0;
}

GpuVolume::GpuVolume(GpuVolume&& other) noexcept { *this = std::move(other); }

GpuVolume& GpuVolume::operator=(GpuVolume&& other) noexcept {
  if (this != &other) {
    release();
    kind_ = other.kind_;
    dims_ = other.dims_;
    spacing_ = other.spacing_;
    window_lo_ = other.window_lo_;
    window_hi_ = other.window_hi_;
    volume_tex_ = std::exchange(other.volume_tex_, 0u);
    lookup_tex_ = std::exchange(other.lookup_tex_, 0u);
    uploaded_bytes_ = other.uploaded_bytes_;
  }
  return *this;
}

std::size_t GpuVolume::update_region(const voxel::Volume8& volume, const voxel::DirtyBox& box) {
  RUBBLE_ASSERT(volume.dims() == dims_ && kind_ != VolumeKind::Scalar16,
                "GpuVolume::update_region: volume does not match the texture");
  const GLenum format = kind_ == VolumeKind::Material ? GL_RED_INTEGER : GL_RED;
  const std::size_t bytes = upload_box(volume_tex_, volume, box, format, GL_UNSIGNED_BYTE);
  uploaded_bytes_ += bytes;
  return bytes;
}

std::size_t GpuVolume::update_region(const voxel::Volume16& volume, const voxel::DirtyBox& box) {
  RUBBLE_ASSERT(volume.dims() == dims_ && kind_ == VolumeKind::Scalar16,
                "GpuVolume::update_region: volume does not match the texture");
  const std::size_t bytes = upload_box(volume_tex_, volume, box, GL_RED, GL_UNSIGNED_SHORT);
  uploaded_bytes_ += bytes;
  return bytes;
}

std::vector<std::uint8_t> GpuVolume::download8() const {
  RUBBLE_ASSERT(kind_ != VolumeKind::Scalar16, "GpuVolume::download8: a 16-bit texture");
  std::vector<std::uint8_t> out(static_cast<std::size_t>(dims_.x) * dims_.y * dims_.z);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glGetTextureImage(volume_tex_, 0, kind_ == VolumeKind::Material ? GL_RED_INTEGER : GL_RED, GL_UNSIGNED_BYTE,
                    static_cast<GLsizei>(out.size()), out.data());
  return out;
}

void GpuVolume::upload_lookup(const void* rgba256) {
  if (lookup_tex_ == 0) {
    glCreateTextures(GL_TEXTURE_1D, 1, &lookup_tex_);
    glTextureStorage1D(lookup_tex_, 1, GL_RGBA8, 256);
    glTextureParameteri(lookup_tex_, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  }
  // A palette is fetched by index; a transfer function is read between entries.
  const GLint filter = kind_ == VolumeKind::Material ? GL_NEAREST : GL_LINEAR;
  glTextureParameteri(lookup_tex_, GL_TEXTURE_MIN_FILTER, filter);
  glTextureParameteri(lookup_tex_, GL_TEXTURE_MAG_FILTER, filter);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glTextureSubImage1D(lookup_tex_, 0, 0, 256, GL_RGBA, GL_UNSIGNED_BYTE, rgba256);
}

void GpuVolume::set_palette(const voxel::Palette& palette) {
  static_assert(sizeof(voxel::Rgba8) == 4, "palette entries are uploaded as RGBA8");
  upload_lookup(palette.colours.data());
}

void GpuVolume::set_transfer_function(const voxel::TransferFunction& tf) {
  const auto table = tf.to_rgba8();
  if (kind_ == VolumeKind::Scalar16) {
    window_lo_ = tf.window().lo / 65535.0f;
    window_hi_ = tf.window().hi / 65535.0f;
  } else {
    window_lo_ = 0.0f;
    window_hi_ = 1.0f;
  }
  upload_lookup(table.data());
}

}  // namespace rubble::render
