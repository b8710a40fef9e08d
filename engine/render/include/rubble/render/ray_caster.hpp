#pragma once
// RayCaster: draws volume objects by rasterising each object's box and casting one ray per
// pixel in a fragment shader. Two traversals of the same shading: the 2011 study's brute-force
// marcher over the 3D texture, and the octree traversal with empty-space skipping. Only the
// shader variants a frame uses are compiled (on first use).

#include <compare>
#include <map>
#include <span>
#include <utility>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "rubble/core/result.hpp"
#include "rubble/render/camera.hpp"
#include "rubble/render/shader_program.hpp"

namespace rubble::render {

class GpuVolume;
class GpuOctree;
class RenderTarget;

enum class RenderMode { Solid, Volume, Isosurface };
// OctreeV1: the solid octree caster as it was before the ray-casting work of issue 16
// (shaders/baseline/solid_octree_v1.frag, frozen), solid mode only; a measured baseline for
// `bench render`, never drawn in play. It always adds its steps to the step image, as it did.
enum class Traversal { BruteForce, Octree, OctreeV1 };

const char* render_mode_name(RenderMode mode);      // "solid", "volume", "iso"
const char* traversal_name(Traversal traversal);    // "bruteforce", "octree", "octree-v1"

struct RenderSettings {
  RenderMode mode = RenderMode::Solid;
  Traversal traversal = Traversal::BruteForce;
  int max_steps = 4096;        // per ray; steps = cells visited (solid) or samples + lookups
  float step = 0.5f;           // volume / iso sample spacing in voxels
  float iso_value = 0.5f;      // iso: normalised value (raw / 255 or raw / 65535)
  int draw_level = 1 << 20;    // octree: deepest level to descend to (clamped to its depth)
  glm::vec3 light_dir{0.4f, 0.8f, 0.45f};  // towards the light, world space
  float ambient = 0.3f;
  glm::vec4 background{0.08f, 0.09f, 0.11f, 1.0f};
  glm::vec3 iso_colour{0.85f, 0.8f, 0.7f};
  glm::vec3 block_colour{0.6f, 0.6f, 0.6f};
  // Solid octree: rays start at the surface. Each object is drawn as the hull of its surface
  // boxes (GpuOctree::surface_boxes: coarse cells that hold voxels; their faces towards the
  // eye that no occupied cell covers, nearest first) instead of its proxy box, and its rays
  // start where they enter that hull. Objects the camera is inside or next to, and objects
  // published only down to the box level, still get the proxy box. Off by default: on
  // llvmpipe it measured slower than the proxy box (docs/render.md, "Rays that start at the
  // surface"); bench render draws both.
  bool surface_boxes = false;
  // Adds each pixel's traversal steps into the target's step image (RenderTarget::step_stats),
  // for benchmarks and tests. Off in play: an image atomic per fragment was about a fifth of
  // the courtyard's frame on llvmpipe (docs/render.md, "The fixed part of a ray").
  bool count_steps = false;
};

// One object: its volume, its octree (needed for Traversal::Octree) and its placement.
struct RenderObject {
  const GpuVolume* volume = nullptr;
  const GpuOctree* octree = nullptr;
  glm::mat4 model{1.0f};  // voxel coordinates -> world
  // Octree: the deepest level published for this object (a progressive build's ready level);
  // the frame's RenderSettings::draw_level still caps it.
  int draw_level = 1 << 20;
};

// Voxel coordinates -> world for an object centred on `position`: scaled by spacing, then
// rotated by Euler angles in degrees (x, then y, then z).
glm::mat4 object_model(glm::ivec3 dims, glm::vec3 spacing, glm::vec3 rotation_degrees = glm::vec3(0.0f),
                       glm::vec3 position = glm::vec3(0.0f));

// `camera` with its far plane moved out, where needed, past the farthest corner of every
// object's box: the casters rasterise the boxes' back faces, and a face beyond the far plane
// is clipped, so the rays of the pixels it covered were never cast (a 12.8 m building under a
// camera whose planes fit a 3 m scene radius lost a triangle of itself to the sky). The near
// plane stays: it only has to be small enough for a camera inside a box.
Camera camera_reaching(const Camera& camera, std::span<const RenderObject> objects);

class RayCaster {
 public:
  static Result<RayCaster> create();
  ~RayCaster();
  RayCaster(RayCaster&& other) noexcept;
  RayCaster& operator=(RayCaster&& other) noexcept;
  RayCaster(const RayCaster&) = delete;
  RayCaster& operator=(const RayCaster&) = delete;

  // Clears `target` and draws the objects. Errors: a shader that does not build, a mode the
  // volume's kind cannot show (solid needs palette indices, volume/iso need scalars), an
  // octree traversal without an octree.
  Result<void> render(RenderTarget& target, const Camera& camera, std::span<const RenderObject> objects,
                      const RenderSettings& settings);
  // Builds the variant now (so that a benchmark does not time the compile).
  Result<void> prepare(RenderMode mode, Traversal traversal);
  // The variants built so far, as "solid/octree", "iso/bruteforce+steps", ...: only what was drawn
  // or prepared is ever compiled.
  std::vector<std::string> program_names() const;

 private:
  RayCaster() = default;
  // One shader variant: the defines it is built with.
  struct ProgramKey {
    RenderMode mode;
    Traversal traversal;
    bool surface_boxes;
    bool diagonal_slabs;  // GpuOctree::diagonal_slabs_pay: the proxy-box casters clip rays to them
    bool count_steps;
    bool brick_grid;      // drawn to the voxels: lookups from the brick mask grid (BRICK_GRID)
    auto operator<=>(const ProgramKey&) const = default;
  };
  Result<ShaderProgram*> program(const ProgramKey& key);
  std::uint32_t vao_ = 0;
  std::uint32_t box_buffer_ = 0;         // this frame's surface boxes, object after object
  std::size_t box_buffer_bytes_ = 0;
  std::map<ProgramKey, ShaderProgram> programs_;
};

}  // namespace rubble::render
