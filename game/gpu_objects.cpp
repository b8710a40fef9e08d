#include "gpu_objects.hpp"

#include "rubble/core/profile.hpp"

namespace rubble::game {

void GpuObjects::apply(std::span<const OctreePublication> publications, std::span<const physics::BodyHandle> removed) {
  RUBBLE_PROFILE_SCOPE("gpu.upload");
  for (const physics::BodyHandle h : removed) objects_.erase(key(h));
  for (const OctreePublication& p : publications) {
    auto it = objects_.find(key(p.body));
    if (it == objects_.end()) {
      GpuObject o;
      voxel::MaterialVolume material;
      material.indices = *p.snapshot;
      if (p.palette != nullptr) material.palette = *p.palette;
      o.volume = render::GpuVolume::from_material(material);
      stats_.texture_bytes += p.snapshot->data().size();
      ++stats_.objects_created;
      it = objects_.emplace(key(p.body), std::move(o)).first;
    } else {
      stats_.texture_bytes += it->second.volume.update_region(*p.snapshot, p.dirty);
    }
    GpuObject& o = it->second;
    const std::uint64_t before = o.octree.uploaded_bytes();
    o.octree.upload(*p.octree);
    stats_.octree_bytes += o.octree.uploaded_bytes() - before;
    o.draw_level = p.octree->complete ? (1 << 20) : p.octree->ready_level;
  }
}

const GpuObject* GpuObjects::find(physics::BodyHandle body) const {
  auto it = objects_.find(key(body));
  return it == objects_.end() ? nullptr : &it->second;
}

}  // namespace rubble::game
