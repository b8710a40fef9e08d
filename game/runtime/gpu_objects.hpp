#pragma once
// GpuObjects: the GPU side of every voxel object: its 3D texture and its octree buffers, kept
// at the version ObjectOctrees last published. Main thread only (GL). A first publication
// creates the resources; later ones upload the dirty box of the texture and the octree.

#include <cstdint>
#include <span>
#include <unordered_map>

#include "runtime/object_octrees.hpp"
#include "rubble/render/gpu_octree.hpp"
#include "rubble/render/gpu_volume.hpp"

namespace rubble::runtime {

struct GpuObject {
  render::GpuVolume volume;
  render::GpuOctree octree;
  int draw_level = 0;  // the published octree's ready level
  std::shared_ptr<const octree::Octree> uploaded;  // what the octree buffers hold
};

struct GpuUploadStats {
  std::uint64_t texture_bytes = 0;
  std::uint64_t octree_bytes = 0;
  std::uint64_t octree_range_updates = 0;  // edits sent as the changed node range only
  std::uint64_t octree_full_uploads = 0;
  std::uint64_t objects_created = 0;
};

class GpuObjects {
 public:
  // Applies what ObjectOctrees published this frame and drops what was removed.
  void apply(std::span<const OctreePublication> publications, std::span<const ObjectId> removed);
  // The object's GPU resources, or null before its first publication.
  const GpuObject* find(ObjectId object) const;
  // Drops every object (a renderer handed to a new Game, whose ids start again).
  void clear() { objects_.clear(); }
  std::size_t size() const { return objects_.size(); }
  const GpuUploadStats& stats() const { return stats_; }
  template <class F>
  void for_each(F&& f) const {
    for (const auto& [k, o] : objects_) f(ObjectId::from_key(k), o);
  }

 private:
  std::unordered_map<std::uint64_t, GpuObject> objects_;
  GpuUploadStats stats_;
};

}  // namespace rubble::runtime
