#pragma once
// The octree each mode traverses, so that empty-space skipping never skips what the marcher
// would draw. Solid mode: occupancy of the palette indices (the object's own octree). Volume and
// iso modes: the voxels whose alpha is above 0 (volume) or whose value reaches the iso value
// (iso), dilated by one voxel, because a trilinear sample reads its 2^3 neighbours; an empty node
// of that octree is skipped whole.

#include "rubble/octree/octree.hpp"
#include "rubble/render/ray_caster.hpp"
#include "rubble/voxel/dense_volume.hpp"
#include "rubble/voxel/transfer_function.hpp"

namespace rubble::render {

// Solid mode: occupancy of a material volume's palette indices.
// `rule`: the exact rule by default; the study's only for comparing with it (its trees draw
// symmetric objects as blocks).
octree::Octree build_solid_octree(const voxel::Volume8& indices,
                                  octree::SubdivisionRule rule = octree::SubdivisionRule::Exact);
// The mask build_scalar_octree builds from: 1 where a voxel or one of its 26 neighbours is
// visible in `mode`, else 0 (for callers that build it their own way, e.g. progressively).
voxel::Volume8 scalar_render_mask(const voxel::ScalarVolume& volume, RenderMode mode,
                                  const voxel::TransferFunction& tf, float iso_value);
// Volume or iso mode over scalar data; `iso_value` is normalised (raw / 255 or raw / 65535).
octree::Octree build_scalar_octree(const voxel::ScalarVolume& volume, RenderMode mode,
                                   const voxel::TransferFunction& tf, float iso_value,
                                   octree::SubdivisionRule rule = octree::SubdivisionRule::Exact);

}  // namespace rubble::render
