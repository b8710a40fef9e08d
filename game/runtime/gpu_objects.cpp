#include "runtime/gpu_objects.hpp"

#include "rubble/core/profile.hpp"
#include "rubble/octree/inspect.hpp"

namespace rubble::runtime {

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
      const octree::UploadRange r = octree::upload_range(*o.uploaded, *p.octree);
      o.octree.update_range(*p.octree, r.first_node, p.octree->nodes.size() - r.first_node, r.first_brick,
                            p.octree->bricks.size() - r.first_brick);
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
