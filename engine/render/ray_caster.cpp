#include "rubble/render/ray_caster.hpp"

#include <algorithm>

#include <utility>

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "gl.hpp"
#include "rubble/render/gpu_octree.hpp"
#include "rubble/render/gpu_volume.hpp"
#include "rubble/render/render_target.hpp"

namespace rubble::render {

const char* render_mode_name(RenderMode mode) {
  switch (mode) {
    case RenderMode::Solid: return "solid";
    case RenderMode::Volume: return "volume";
    case RenderMode::Isosurface: return "iso";
  }
  return "?";
}

const char* traversal_name(Traversal traversal) {
  return traversal == Traversal::Octree ? "octree" : "bruteforce";
}

glm::mat4 object_model(glm::ivec3 dims, glm::vec3 spacing, glm::vec3 rotation_degrees, glm::vec3 position) {
  glm::mat4 m = glm::translate(glm::mat4(1.0f), position);
  m = glm::rotate(m, glm::radians(rotation_degrees.z), glm::vec3(0, 0, 1));
  m = glm::rotate(m, glm::radians(rotation_degrees.y), glm::vec3(0, 1, 0));
  m = glm::rotate(m, glm::radians(rotation_degrees.x), glm::vec3(1, 0, 0));
  m = glm::scale(m, spacing);
  return glm::translate(m, -0.5f * glm::vec3(dims));
}

Result<RayCaster> RayCaster::create() {
  RayCaster rc;
  // The proxy box is generated from gl_VertexID; core profile still needs a bound VAO.
  glCreateVertexArrays(1, &rc.vao_);
  return rc;
}

RayCaster::~RayCaster() {
  if (vao_ != 0) glDeleteVertexArrays(1, &vao_);
}

RayCaster::RayCaster(RayCaster&& other) noexcept
    : vao_(std::exchange(other.vao_, 0u)), programs_(std::move(other.programs_)) {}

RayCaster& RayCaster::operator=(RayCaster&& other) noexcept {
  if (this != &other) {
    if (vao_ != 0) glDeleteVertexArrays(1, &vao_);
    vao_ = std::exchange(other.vao_, 0u);
    programs_ = std::move(other.programs_);
  }
  return *this;
}

Result<ShaderProgram*> RayCaster::program(RenderMode mode, Traversal traversal) {
  const auto key = std::make_pair(static_cast<int>(mode), static_cast<int>(traversal));
  auto it = programs_.find(key);
  if (it != programs_.end()) return &it->second;
  const char* fragment = mode == RenderMode::Solid ? "solid.frag" : mode == RenderMode::Volume ? "volume.frag" : "iso.frag";
  std::vector<std::string> defines;
  if (traversal == Traversal::Octree) defines.emplace_back("USE_OCTREE 1");
  RUBBLE_TRY(ShaderProgram built, ShaderProgram::build("proxy_box.vert", fragment, defines));
  return &programs_.emplace(key, std::move(built)).first->second;
}

std::vector<std::string> RayCaster::program_names() const {
  std::vector<std::string> names;
  for (const auto& [key, program] : programs_)
    names.push_back(std::string(render_mode_name(static_cast<RenderMode>(key.first))) + "/" +
                    (static_cast<Traversal>(key.second) == Traversal::Octree ? "octree" : "bruteforce"));
  return names;
}

Result<void> RayCaster::prepare(RenderMode mode, Traversal traversal) {
  auto p = program(mode, traversal);
  if (!p) return p.error();
  return success();
}

Result<void> RayCaster::render(RenderTarget& target, const Camera& camera, std::span<const RenderObject> objects,
                               const RenderSettings& settings) {
  for (const RenderObject& o : objects) {
    RUBBLE_ASSERT(o.volume != nullptr, "RenderObject without a volume");
    const bool material = o.volume->kind() == VolumeKind::Material;
    if (settings.mode == RenderMode::Solid && !material)
      return make_error("solid mode draws palette-indexed objects (.vox); use volume or iso for scalar data");
    if (settings.mode != RenderMode::Solid && material)
      return make_error(render_mode_name(settings.mode), " mode draws scalar volumes (.raw); use solid for .vox");
    if (settings.traversal == Traversal::Octree && o.octree == nullptr)
      return make_error("the octree ray caster needs the object's octree");
  }
  RUBBLE_TRY(ShaderProgram* prog, program(settings.mode, settings.traversal));

  target.bind_and_clear(settings.background);
  const float aspect = float(target.width()) / float(target.height());
  const glm::mat4 view_proj = camera.projection(aspect) * camera.view();
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_FRONT);  // back faces only: correct with the camera inside the box
  glDisable(GL_BLEND);
  glBindVertexArray(vao_);
  prog->use();
  prog->set("u_view_proj", view_proj);
  prog->set("u_camera_world", camera.eye);
  prog->set("u_max_steps", settings.max_steps);
  prog->set("u_light_dir", glm::normalize(settings.light_dir));
  prog->set("u_ambient", settings.ambient);
  prog->set("u_background", settings.background);
  prog->set("u_step", settings.step);
  prog->set("u_iso", settings.iso_value);
  prog->set("u_iso_colour", settings.iso_colour);
  prog->set("u_block_colour", settings.block_colour);
  glBindImageTexture(0, target.step_texture(), 0, GL_FALSE, 0, GL_READ_WRITE, GL_R32UI);
  for (const RenderObject& o : objects) {
    prog->set("u_model", o.model);
    prog->set("u_inv_model", glm::inverse(o.model));
    prog->set("u_normal_matrix", glm::inverseTranspose(glm::mat3(o.model)));
    prog->set("u_dims", o.volume->dims());
    prog->set("u_window_lo", o.volume->window_lo());
    prog->set("u_window_hi", o.volume->window_hi());
    glBindTextureUnit(0, o.volume->volume_texture());
    glBindTextureUnit(1, o.volume->lookup_texture());
    if (settings.traversal == Traversal::Octree) {
      const GpuOctree& t = *o.octree;
      RUBBLE_ASSERT(t.dims() == o.volume->dims(), "octree and volume of an object differ in dims");
      prog->set("u_oct_max_level", t.max_level());
      prog->set("u_oct_depth", t.depth());
      prog->set("u_oct_draw_level", std::min(settings.draw_level, o.draw_level));
      prog->set("u_oct_root_subdivided", t.root_subdivided() ? 1 : 0);
      prog->set("u_oct_uses_bricks", t.uses_bricks() ? 1 : 0);
      prog->set("u_oct_root_filled", t.root_filled() ? 1 : 0);
      glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, t.node_buffer());
      glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, t.brick_buffer());
    }
    glDrawArrays(GL_TRIANGLES, 0, 36);
  }
  // The step image is read back with glGetTextureImage after the draws.
  glMemoryBarrier(GL_TEXTURE_UPDATE_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
  glBindVertexArray(0);
  return success();
}

}  // namespace rubble::render
