#pragma once
// The viewer's octrees. The panel's octree is built with the builder, depth and threshold the
// user picked (the 2011 study's seed builders or Rubble's), for its readout and wire-frames;
// the render octree, which the ray caster traverses, is Rubble's exact tree of what the mode
// shows, rebuilt progressively so that coarse levels are drawn while the next is built.

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>

#include <glm/mat4x4.hpp>

#include "rubble/octree/alpha_lut.hpp"
#include "rubble/octree/octree.hpp"
#include "rubble/octree/octree_file.hpp"
#include "rubble/octree/progressive_build.hpp"
#include "rubble/octree/seed_octree.hpp"
#include "rubble/render/debug_lines.hpp"
#include "rubble/render/ray_caster.hpp"
#include "scenes/volume_files.hpp"

namespace rubble::modes {

// The builders the panel offers, by the names `rubble bench octree` prints.
std::span<const char* const> view_builder_names();

struct PanelOctree {
  std::string builder;
  double build_ms = 0.0;
  int frames = 0;          // frame-time builds: the frames it took, and the wall time across them
  double wall_ms = 0.0;
  std::size_t nodes = 0;   // nodes (and bricks, for Rubble's trees)
  std::size_t bytes = 0;
  int depth = 0;
  std::optional<octree::Octree> tree;      // Rubble's builders
  std::optional<octree::SeedOctree> seed;  // the study's
};

// The alpha each voxel has for the octree: the transfer function's for scalars, solid where a
// palette index is set for .vox models.
octree::AlphaLut view_alpha_lut(const scenes::LoadedVolume& volume, const voxel::TransferFunction& tf);

// Builds with builder `index` of view_builder_names() (the seed builders under the study's
// rule, Rubble's under the exact rule, as bench octree does), timed.
PanelOctree build_panel_octree(const scenes::LoadedVolume& volume, const octree::AlphaLut& lut, int index, int depth,
                               float threshold);

// What identifies the data a saved octree (.rbo) was built from: the volume as shown and the
// alpha table, so that loading a file made for other data is refused.
octree::OctreeSource octree_source(const scenes::LoadedVolume& volume, const octree::AlphaLut& lut);

// A saved octree as the panel's, checked against `volume` and `lut`; its load time as build_ms.
Result<PanelOctree> load_panel_octree(const std::string& path, const scenes::LoadedVolume& volume,
                                      const octree::AlphaLut& lut);

// A saved octree shown without the volume it was made from (`rubble view --octree F.rbo`): the
// voxels its leaves draw, as a one-colour solid volume, and the tree itself as the panel's.
struct OctreeOnly {
  scenes::LoadedVolume volume;
  PanelOctree panel;
};
// At most kMaxOctreeOnlyVoxels voxels (dims x * y * z): the volume drawn from it is dense.
inline constexpr std::uint64_t kMaxOctreeOnlyVoxels = std::uint64_t{1} << 28;
Result<OctreeOnly> load_octree_only(const std::string& path);

// Wire-frames of the nodes of `level`, placed by `model`; returns the boxes added.
std::size_t add_panel_level(render::DebugLines& lines, const PanelOctree& built, int level, const glm::mat4& model);

// The mask the render octree is built from in `mode`: palette occupancy (solid) or the voxels
// the transfer function makes visible / that reach the iso value, dilated by one voxel.
std::shared_ptr<const voxel::Volume8> render_mask(const scenes::LoadedVolume& volume, render::RenderMode mode,
                                                  const voxel::TransferFunction& tf, float iso_normalised);

// A progressive build of the render octree over `mask` (kept alive by the build).
std::unique_ptr<octree::ProgressiveBuild> start_render_build(std::shared_ptr<const voxel::Volume8> mask);

// The volume with the voxels whose x is below `percent` of its width cleared (the study's clip
// deformation along x); 0 gives a copy.
scenes::LoadedVolume clipped_along_x(const scenes::LoadedVolume& volume, float percent);

}  // namespace rubble::modes
