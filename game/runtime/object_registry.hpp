#pragma once
// ObjectRegistry: hands out the ObjectIds of the game's voxel objects. Every frame it turns
// each source's events into ObjectEvents (a Created event gives the object a new id, a
// Destroyed one frees it) and afterwards resolves ids to the source that holds the object.

#include <cstdint>
#include <optional>
#include <unordered_map>
#include <utility>
#include <vector>

#include "runtime/object_id.hpp"
#include "runtime/volume_source.hpp"

namespace rubble::runtime {

class ObjectRegistry {
 public:
  // Appends `source`'s changes since the last call to `out`.
  void collect(VolumeSource& source, std::vector<ObjectEvent>& out);

  // The object's voxels and placement, or null / nullopt for an id that is gone.
  const voxel::MaterialVolume* volume(ObjectId id) const;
  std::optional<glm::mat4> model(ObjectId id) const;
  // The id of `source`'s object `key`, if it has one.
  std::optional<ObjectId> find(const VolumeSource& source, VolumeSource::Key key) const;
  // Living objects.
  std::size_t size() const { return living_; }
  // Every living object in id order, with its voxels.
  template <class F>
  void for_each(F&& f) const {
    for (std::uint32_t i = 0; i < slots_.size(); ++i) {
      const Slot& s = slots_[i];
      if (s.source != nullptr) f(ObjectId{i, s.generation}, s.source->volume(s.key));
    }
  }

 private:
  struct Slot {
    const VolumeSource* source = nullptr;  // null: free
    VolumeSource::Key key = 0;
    std::uint32_t generation = 1;
  };
  const Slot* slot(ObjectId id) const;
  std::unordered_map<VolumeSource::Key, std::uint32_t>& keys_of(const VolumeSource& source);

  std::vector<Slot> slots_;
  std::vector<std::uint32_t> free_;
  std::vector<std::pair<const VolumeSource*, std::unordered_map<VolumeSource::Key, std::uint32_t>>> by_source_;
  std::vector<VolumeSource::Event> scratch_;
  std::size_t living_ = 0;
};

}  // namespace rubble::runtime
