#include "rubble/render/ray_caster.hpp"

#include <algorithm>
#include <array>

#include <utility>
#include <vector>

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/geometric.hpp>
#include <glm/vector_relational.hpp>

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
  switch (traversal) {
    case Traversal::BruteForce: return "bruteforce";
    case Traversal::Octree: return "octree";
    case Traversal::OctreeV1: return "octree-v1";
  }
  return "?";
}

glm::mat4 object_model(glm::ivec3 dims, glm::vec3 spacing, glm::vec3 rotation_degrees, glm::vec3 position) {
  glm::mat4 m = glm::translate(glm::mat4(1.0f), position);
  m = glm::rotate(m, glm::radians(rotation_degrees.z), glm::vec3(0, 0, 1));
  m = glm::rotate(m, glm::radians(rotation_degrees.y), glm::vec3(0, 1, 0));
  m = glm::rotate(m, glm::radians(rotation_degrees.x), glm::vec3(1, 0, 0));
  m = glm::scale(m, spacing);
  return glm::translate(m, -0.5f * glm::vec3(dims));
}

Camera camera_reaching(const Camera& camera, std::span<const RenderObject> objects) {
  Camera c = camera;
  float farthest = 0.0f;
  for (const RenderObject& o : objects) {
    RUBBLE_ASSERT(o.volume != nullptr, "RenderObject without a volume");
    const glm::vec3 dims(o.volume->dims());
    for (int i = 0; i < 8; ++i) {
      const glm::vec3 corner(i & 1 ? dims.x : 0.0f, i & 2 ? dims.y : 0.0f, i & 4 ? dims.z : 0.0f);
      farthest = std::max(farthest, glm::length(glm::vec3(o.model * glm::vec4(corner, 1.0f)) - camera.eye));
    }
  }
  // A margin for the depth of a corner seen off-axis (its view depth is at most its distance)
  // and for rounding.
  c.far_plane = std::max(c.far_plane, 1.01f * farthest + 1.0f);
  return c;
}

Result<RayCaster> RayCaster::create() {
  RayCaster rc;
  // The proxy box is generated from gl_VertexID; core profile still needs a bound VAO.
  glCreateVertexArrays(1, &rc.vao_);
  glCreateBuffers(1, &rc.box_buffer_);
  return rc;
}

RayCaster::~RayCaster() {
  if (vao_ != 0) glDeleteVertexArrays(1, &vao_);
  if (box_buffer_ != 0) glDeleteBuffers(1, &box_buffer_);
}

RayCaster::RayCaster(RayCaster&& other) noexcept
    : vao_(std::exchange(other.vao_, 0u)),
      box_buffer_(std::exchange(other.box_buffer_, 0u)),
      box_buffer_bytes_(std::exchange(other.box_buffer_bytes_, 0u)),
      programs_(std::move(other.programs_)) {}

RayCaster& RayCaster::operator=(RayCaster&& other) noexcept {
  if (this != &other) {
    if (vao_ != 0) glDeleteVertexArrays(1, &vao_);
    if (box_buffer_ != 0) glDeleteBuffers(1, &box_buffer_);
    vao_ = std::exchange(other.vao_, 0u);
    box_buffer_ = std::exchange(other.box_buffer_, 0u);
    box_buffer_bytes_ = std::exchange(other.box_buffer_bytes_, 0u);
    programs_ = std::move(other.programs_);
  }
  return *this;
}

Result<ShaderProgram*> RayCaster::program(const ProgramKey& key) {
  auto it = programs_.find(key);
  if (it != programs_.end()) return &it->second;
  const char* fragment = key.traversal == Traversal::OctreeV1 ? "baseline/solid_octree_v1.frag"
                         : key.mode == RenderMode::Solid       ? "solid.frag"
                         : key.mode == RenderMode::Volume      ? "volume.frag"
                                                               : "iso.frag";
  std::vector<std::string> defines;
  if (key.traversal == Traversal::Octree) defines.emplace_back("USE_OCTREE 1");
  if (key.surface_boxes) defines.emplace_back("SURFACE_BOXES 1");
  if (key.diagonal_slabs) defines.emplace_back("DIAGONAL_SLABS 1");
  if (key.count_steps) defines.emplace_back("COUNT_STEPS 1");
  if (key.brick_grid) defines.emplace_back("BRICK_GRID 1");
  RUBBLE_TRY(ShaderProgram built,
             ShaderProgram::build(key.surface_boxes ? "surface_boxes.vert" : "proxy_box.vert", fragment, defines));
  return &programs_.emplace(key, std::move(built)).first->second;
}

std::vector<std::string> RayCaster::program_names() const {
  std::vector<std::string> names;
  for (const auto& [key, program] : programs_)
    names.push_back(std::string(render_mode_name(key.mode)) + "/" + traversal_name(key.traversal) +
                    (key.surface_boxes ? "+boxes" : "") + (key.diagonal_slabs ? "+slabs" : "") +
                    (key.brick_grid ? "+brickgrid" : "") + (key.count_steps ? "+steps" : ""));
  return names;
}

Result<void> RayCaster::prepare(RenderMode mode, Traversal traversal) {
  for (bool slabs : {false, true})
    for (bool brick_grid : {false, true}) {
      if ((slabs || brick_grid) && traversal != Traversal::Octree) break;
      auto p = program({mode, traversal, false, slabs, false, brick_grid});
      if (!p) return p.error();
    }
  return success();
}

namespace {

// Whether `object` is drawn as its surface boxes this frame: it has them, it is published
// below the box level, and the camera is well outside its box (no box face is behind the eye
// or cut by the near plane, where the proxy box's back faces are still right).
bool use_surface_boxes(const RenderObject& o, const Camera& camera, const RenderSettings& settings,
                       glm::vec3 eye_voxel) {
  const GpuOctree& t = *o.octree;
  if (t.surface_boxes().empty() || std::min(settings.draw_level, o.draw_level) <= t.surface_level()) return false;
  const float voxel = std::min({glm::length(glm::vec3(o.model[0])), glm::length(glm::vec3(o.model[1])),
                                glm::length(glm::vec3(o.model[2]))});
  if (!(voxel > 0.0f)) return false;
  const float margin = 4.0f * camera.near_plane / voxel + 1.0f;
  const glm::vec3 lo(-margin), hi = glm::vec3(t.dims()) + margin;
  return glm::any(glm::lessThan(eye_voxel, lo)) || glm::any(glm::greaterThan(eye_voxel, hi));
}

// The uniform u_diag_slabs (ray_common.glsl): each of the occupied cells' diagonal slabs as
// (lo, hi) - n . eye, widened by 1/8 in n . x units (0.072-0.088 voxels of distance, n being of
// length sqrt 2 or sqrt 3) so that float error cannot cut a cell off: the bounds and the ray's
// t lose about 1e-7 to 1e-6 of the eye's distance from the object, which uses the margin up
// only some 1e5 voxels away, where the object is far below a pixel. Slabs that cut nothing
// (GLSL's kBig) without a tree.
std::array<glm::vec2, GpuOctree::kDiagonals.size()> diagonal_slabs_from_eye(const GpuOctree* tree, glm::vec3 eye) {
  std::array<glm::vec2, GpuOctree::kDiagonals.size()> out;
  constexpr float kBig = 3.0e38f;
  out.fill(glm::vec2(-kBig, kBig));
  if (tree == nullptr) return out;
  constexpr float kMargin = 0.125f;
  for (std::size_t i = 0; i < out.size(); ++i) {
    const float eye_n = glm::dot(glm::vec3(GpuOctree::kDiagonals[i]), eye);
    const glm::vec2 slab(tree->diagonal_slabs()[i]);
    out[i] = glm::vec2(slab.x - kMargin - eye_n, slab.y + kMargin - eye_n);
  }
  return out;
}

// Whether the octree casters from the proxy box cast `o` in its occupied cells' box (and may
// clip to their diagonal slabs): a solid block drawn coarser than the box's level can stick
// out of it; the sampling casters read the volume, so any level of theirs only skips less and
// the box holds.
bool casts_in_occupied_cells(const RenderObject& o, const RenderSettings& settings) {
  return o.octree != nullptr && (settings.mode != RenderMode::Solid ||
                                 std::min(settings.draw_level, o.draw_level) >= o.octree->occupied_level());
}

// Whether the octree casters look `o` up in its brick mask grid: a tree that has one, drawn to
// its voxels (a coarser solid level draws nodes as blocks, which the masks do not hold).
bool draws_from_brick_grid(const RenderObject& o, const RenderSettings& settings) {
  return settings.traversal == Traversal::Octree && o.octree != nullptr &&
         o.octree->has_brick_grid() && std::min(settings.draw_level, o.draw_level) >= o.octree->depth();
}

// Each object's volume suits the mode and the caster has what it reads.
Result<void> check_objects(std::span<const RenderObject> objects, const RenderSettings& settings) {
  for (const RenderObject& o : objects) {
    RUBBLE_ASSERT(o.volume != nullptr, "RenderObject without a volume");
    const bool material = o.volume->kind() == VolumeKind::Material;
    if (settings.mode == RenderMode::Solid && !material)
      return make_error("solid mode draws palette-indexed objects (.vox); use volume or iso for scalar data");
    if (settings.mode != RenderMode::Solid && material)
      return make_error(render_mode_name(settings.mode), " mode draws scalar volumes (.raw); use solid for .vox");
    if (settings.traversal != Traversal::BruteForce && o.octree == nullptr)
      return make_error("the octree ray caster needs the object's octree");
  }
  if (settings.traversal == Traversal::OctreeV1 && (settings.mode != RenderMode::Solid || settings.surface_boxes))
    return make_error("the first octree caster (octree-v1) draws solid mode from the proxy box only");
  return success();
}

// One object drawn as its surface boxes.
struct BoxDraw {
  std::size_t object;
  int first, count;  // its boxes in the buffer
  float distance2;   // of its centre from the eye
  glm::vec3 eye_voxel;
};

// Surface boxes: which objects get them, nearest object first and each object's boxes
// nearest first (by centre), all in one buffer: (min, size_log2), (node, level, filled, faces).
struct SurfaceBoxPlan {
  std::vector<BoxDraw> draws;
  std::vector<bool> boxed;  // per object: drawn as its boxes
  std::vector<glm::ivec4> staging;
};

SurfaceBoxPlan plan_surface_boxes(const Camera& camera, std::span<const RenderObject> objects,
                                  const RenderSettings& settings) {
  SurfaceBoxPlan plan;
  plan.boxed.assign(objects.size(), false);
  if (!settings.surface_boxes || settings.mode != RenderMode::Solid || settings.traversal != Traversal::Octree)
    return plan;
  std::vector<std::pair<float, std::uint32_t>> order;
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const RenderObject& o = objects[i];
    const glm::vec3 eye = glm::vec3(glm::inverse(o.model) * glm::vec4(camera.eye, 1.0f));
    if (!use_surface_boxes(o, camera, settings, eye)) continue;
    const std::vector<SurfaceBox>& boxes = o.octree->surface_boxes();
    order.clear();
    for (std::uint32_t b = 0; b < boxes.size(); ++b) {
      const glm::vec3 d = glm::vec3(boxes[b].min) + 0.5f * float(1 << boxes[b].size_log2) - eye;
      order.emplace_back(glm::dot(d, d), b);
    }
    std::sort(order.begin(), order.end());
    const int first = static_cast<int>(plan.staging.size() / 2);
    for (const auto& [d2, b] : order) {
      const SurfaceBox& sb = boxes[b];
      plan.staging.emplace_back(sb.min, sb.size_log2);
      plan.staging.emplace_back(static_cast<int>(sb.node), sb.level, sb.filled ? 1 : 0, static_cast<int>(sb.faces));
    }
    const glm::vec3 centre = glm::vec3(o.model * glm::vec4(0.5f * glm::vec3(o.octree->dims()), 1.0f)) - camera.eye;
    plan.draws.push_back({i, first, static_cast<int>(boxes.size()), glm::dot(centre, centre), eye});
    plan.boxed[i] = true;
  }
  std::sort(plan.draws.begin(), plan.draws.end(),
            [](const BoxDraw& a, const BoxDraw& b) { return a.distance2 < b.distance2; });
  return plan;
}

// What every object of one image is drawn with.
struct FrameView {
  const Camera& camera;
  const RenderSettings& settings;
  glm::mat4 view_proj;
  WindowRays rays;
};

// Makes `p` current with the frame's uniforms.
void use_frame(ShaderProgram* p, const FrameView& f) {
  const RenderSettings& settings = f.settings;
  p->use();
  p->set("u_view_proj", f.view_proj);
  p->set("u_camera_world", f.camera.eye);
  p->set("u_max_steps", settings.max_steps);
  p->set("u_light_dir", glm::normalize(settings.light_dir));
  p->set("u_ambient", settings.ambient);
  p->set("u_background", settings.background);
  p->set("u_step", settings.step);
  p->set("u_iso", settings.iso_value);
  p->set("u_iso_colour", settings.iso_colour);
  p->set("u_block_colour", settings.block_colour);
}

// The object's uniforms and textures. `tight`: the octree casters from the proxy box cast in
// the box of the object's occupied cells (solid mode: when it draws at their level or deeper).
void set_object(ShaderProgram* p, const RenderObject& o, bool tight, const FrameView& f) {
  const RenderSettings& settings = f.settings;
  const glm::mat4 inv_model = glm::inverse(o.model);
  const glm::mat3 normal_matrix = glm::inverseTranspose(glm::mat3(o.model));
  const glm::mat4 clip = f.view_proj * o.model;
  p->set("u_model", o.model);
  p->set("u_inv_model", inv_model);
  p->set("u_normal_matrix", normal_matrix);
  const glm::vec3 eye_obj(inv_model * glm::vec4(f.camera.eye, 1.0f));
  p->set("u_eye_obj", eye_obj);
  const glm::mat3 to_obj(inv_model);
  p->set("u_ray_dx", to_obj * f.rays.dx);
  p->set("u_ray_dy", to_obj * f.rays.dy);
  p->set("u_ray_base", to_obj * f.rays.base);
  p->set("u_clip_z", glm::vec4(clip[0][2], clip[1][2], clip[2][2], clip[3][2]));
  p->set("u_clip_w", glm::vec4(clip[0][3], clip[1][3], clip[2][3], clip[3][3]));
  const glm::vec3 light = glm::normalize(settings.light_dir);
  p->set("u_axis_diffuse", glm::vec3(glm::dot(glm::normalize(normal_matrix[0]), light),
                                     glm::dot(glm::normalize(normal_matrix[1]), light),
                                     glm::dot(glm::normalize(normal_matrix[2]), light)));
  p->set("u_dims", o.volume->dims());
  const bool occupied = tight && casts_in_occupied_cells(o, settings);
  p->set("u_box_min", occupied ? o.octree->occupied_min() : glm::ivec3(0));
  p->set("u_box_max", occupied ? o.octree->occupied_max() : o.volume->dims());
  p->set("u_diag_slabs", diagonal_slabs_from_eye(occupied ? o.octree : nullptr, eye_obj));
  p->set("u_window_lo", o.volume->window_lo());
  p->set("u_window_hi", o.volume->window_hi());
  glBindTextureUnit(0, o.volume->volume_texture());
  glBindTextureUnit(1, o.volume->lookup_texture());
  if (settings.traversal == Traversal::BruteForce) return;
  const GpuOctree& t = *o.octree;
  RUBBLE_ASSERT(t.dims() == o.volume->dims(), "octree and volume of an object differ in dims");
  p->set("u_oct_max_level", t.max_level());
  p->set("u_oct_depth", t.depth());
  p->set("u_oct_draw_level", std::min(settings.draw_level, o.draw_level));
  p->set("u_oct_root_subdivided", t.root_subdivided() ? 1 : 0);
  p->set("u_oct_uses_bricks", t.uses_bricks() ? 1 : 0);
  p->set("u_oct_root_filled", t.root_filled() ? 1 : 0);
  p->set("u_oct_grid_level", t.grid_level());
  glBindTextureUnit(2, t.node_texture());
  glBindTextureUnit(3, t.brick_texture());
  glBindTextureUnit(4, t.grid_texture());
  glBindTextureUnit(5, t.brick_grid_texture());
  if (settings.traversal == Traversal::OctreeV1) {
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, t.node_buffer());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, t.brick_buffer());
  }
}

}  // namespace

Result<void> RayCaster::render(RenderTarget& target, const Camera& camera, std::span<const RenderObject> objects,
                               const RenderSettings& settings) {
  RUBBLE_TRY_VOID(check_objects(objects, settings));
  RUBBLE_TRY(ShaderProgram* prog, program({settings.mode, settings.traversal, false, false, settings.count_steps, false}));

  const SurfaceBoxPlan boxes = plan_surface_boxes(camera, objects, settings);
  ShaderProgram* box_prog = nullptr;
  if (!boxes.draws.empty()) {
    RUBBLE_TRY(box_prog, program({settings.mode, settings.traversal, true, false, settings.count_steps, false}));
    const std::size_t bytes = boxes.staging.size() * sizeof(glm::ivec4);
    if (bytes > box_buffer_bytes_) {
      box_buffer_bytes_ = std::max(bytes, 2 * box_buffer_bytes_);
      glNamedBufferData(box_buffer_, static_cast<GLsizeiptr>(box_buffer_bytes_), nullptr, GL_STREAM_DRAW);
    }
    glNamedBufferSubData(box_buffer_, 0, static_cast<GLsizeiptr>(bytes), boxes.staging.data());
  }

  target.bind_and_clear(settings.background);
  const float aspect = float(target.width()) / float(target.height());
  const glm::mat4 view_proj = camera.projection(aspect) * camera.view();
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glEnable(GL_CULL_FACE);
  glDisable(GL_BLEND);
  glBindVertexArray(vao_);
  glBindImageTexture(0, target.step_texture(), 0, GL_FALSE, 0, GL_READ_WRITE, GL_R32UI);
  const FrameView frame{camera, settings, view_proj, window_rays(camera, target.width(), target.height())};
  if (box_prog != nullptr) {
    // surface_boxes.vert emits only the hull faces towards the eye: no culling.
    glDisable(GL_CULL_FACE);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 2, box_buffer_);
    use_frame(box_prog, frame);
    for (const BoxDraw& d : boxes.draws) {
      set_object(box_prog, objects[d.object], false, frame);
      box_prog->set("u_eye_voxel", d.eye_voxel);
      glDrawArrays(GL_TRIANGLES, 18 * d.first, 18 * d.count);
    }
    glEnable(GL_CULL_FACE);
  }
  glCullFace(GL_FRONT);  // back faces only: correct with the camera inside the box
  // Objects whose diagonal slabs pay for their test (round ones) get the variant that clips
  // rays to them. In object order, as brute force draws them: with GL_LESS the first object
  // drawn wins a depth tie.
  const bool octree_caster = settings.traversal == Traversal::Octree;
  ShaderProgram* current = nullptr;
  // The variants by (slabs, brick grid), each looked up at the first object that needs it.
  ShaderProgram* variants[2][2] = {{prog, nullptr}, {nullptr, nullptr}};
  for (std::size_t i = 0; i < objects.size(); ++i) {
    if (boxes.boxed[i]) continue;
    const RenderObject& o = objects[i];
    const bool slabs = octree_caster && casts_in_occupied_cells(o, settings) && o.octree->diagonal_slabs_pay();
    const bool brick_grid = draws_from_brick_grid(o, settings);
    ShaderProgram*& p = variants[slabs ? 1 : 0][brick_grid ? 1 : 0];
    if (p == nullptr) {
      RUBBLE_TRY(p, program({settings.mode, settings.traversal, false, slabs, settings.count_steps, brick_grid}));
    }
    if (p != current) use_frame(p, frame);
    current = p;
    set_object(p, o, octree_caster, frame);
    glDrawArrays(GL_TRIANGLES, 0, 36);
  }
  // The step image is read back with glGetTextureImage after the draws.
  glMemoryBarrier(GL_TEXTURE_UPDATE_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
  glBindVertexArray(0);
  return success();
}

}  // namespace rubble::render
