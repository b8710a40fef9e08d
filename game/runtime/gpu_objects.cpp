#include "runtime/gpu_objects.hpp"

#include <algorithm>
#include <cstring>

#include "rubble/core/profile.hpp"

namespace rubble::runtime {
namespace {

// Index of the first element where the two differ (the shorter size if one is a prefix).
template <class T>
std::size_t first_difference(const std::vector<T>& a, const std::vector<T>& b) {
  const std::size_t n = std::min(a.size(), b.size());
  std::size_t i = 0;
  while (i < n && std::memcmp(&a[i], &b[i], sizeof(T)) == 0) ++i;
  return i;
}

}  // namespace

void GpuObjects::apply(std::span<const OctreePublication> publications, std::span<const ObjectId> removed) {
  RUBBLE_PROFILE_SCOPE("gpu.upload");
  for (const ObjectId h : removed) objects_.erase(h.key());
  for (const OctreePublication& p : publications) {
    auto it = objects_.find(p.object.key());
    if (it == objects_.end()) {
      GpuObject o;
      voxel::MaterialVolume material;
      material.indices = *p.snapshot;
      if (p.palette != nullptr) material.palette = *p.palette;
      o.volume = render::GpuVolume::from_material(material);
      stats_.texture_bytes += p.snapshot->data().size();
      ++stats_.objects_created;
      it = objects_.emplace(p.object.key(), std::move(o)).first;
    } else {
      stats_.texture_bytes += it->second.volume.update_region(*p.snapshot, p.dirty);
    }
    GpuObject& o = it->second;
    const std::uint64_t before = o.octree.uploaded_bytes();
    if (o.uploaded && o.uploaded->complete && p.octree->last_edit.base_serial != 0 &&
        p.octree->last_edit.base_serial == o.uploaded->layout_serial && o.octree.fits(*p.octree)) {
      // An in-place edit of what the GPU holds (complete: a progressive build's partial
      // snapshots share its serial): only the ranges it wrote.
      o.octree.update_ranges(*p.octree, p.octree->last_edit.node_ranges, p.octree->last_edit.brick_ranges);
      ++stats_.octree_range_updates;
    } else if (o.uploaded && o.uploaded->complete && p.octree->complete && o.octree.fits(*p.octree)) {
      // An edit: nodes before the first one that differs are where they were (the layout is
      // breadth-first, so a change moves only what comes after it); send the rest.
      const std::size_t nodes = first_difference(o.uploaded->nodes, p.octree->nodes);
      const std::size_t bricks = first_difference(o.uploaded->bricks, p.octree->bricks);
      o.octree.update_range(*p.octree, nodes, p.octree->nodes.size() - nodes, bricks, p.octree->bricks.size() - bricks);
      ++stats_.octree_range_updates;
    } else {
      o.octree.upload(*p.octree);
      ++stats_.octree_full_uploads;
    }
    o.uploaded = p.octree;
    stats_.octree_bytes += o.octree.uploaded_bytes() - before;
    o.draw_level = p.octree->complete ? (1 << 20) : p.octree->ready_level;
  }
}

const GpuObject* GpuObjects::find(ObjectId object) const {
  auto it = objects_.find(object.key());
  return it == objects_.end() ? nullptr : &it->second;
}

}  // namespace rubble::runtime
