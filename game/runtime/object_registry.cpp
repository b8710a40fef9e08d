#include "runtime/object_registry.hpp"

#include <algorithm>

#include "rubble/core/assert.hpp"

namespace rubble::runtime {

std::unordered_map<VolumeSource::Key, std::uint32_t>& ObjectRegistry::keys_of(const VolumeSource& source) {
  for (auto& [s, keys] : by_source_)
    if (s == &source) return keys;
  return by_source_.emplace_back(&source, std::unordered_map<VolumeSource::Key, std::uint32_t>{}).second;
}

void ObjectRegistry::collect(VolumeSource& source, std::vector<ObjectEvent>& out) {
  scratch_.clear();
  source.take_events(scratch_);
  auto& keys = keys_of(source);
  for (const VolumeSource::Event& e : scratch_) {
    if (e.kind == ObjectEvent::Kind::Created) {
      RUBBLE_ASSERT(!keys.contains(e.object), "a volume source created an object twice under one key");
      std::uint32_t index;
      if (free_.empty()) {
        index = static_cast<std::uint32_t>(slots_.size());
        slots_.emplace_back();
      } else {
        index = free_.back();
        free_.pop_back();
      }
      Slot& s = slots_[index];
      s.source = &source;
      s.key = e.object;
      keys.emplace(e.object, index);
      ++living_;
      out.push_back({e.kind, {index, s.generation}, e.dirty, e.version});
      continue;
    }
    auto it = keys.find(e.object);
    if (it == keys.end()) continue;  // not a voxel object of ours (never created)
    Slot& s = slots_[it->second];
    out.push_back({e.kind, {it->second, s.generation}, e.dirty, e.version});
    if (e.kind == ObjectEvent::Kind::Destroyed) {
      s.source = nullptr;
      ++s.generation;  // stale ids of this slot no longer resolve
      free_.push_back(it->second);
      keys.erase(it);
      --living_;
    }
  }
}

const ObjectRegistry::Slot* ObjectRegistry::slot(ObjectId id) const {
  if (id.index >= slots_.size()) return nullptr;
  const Slot& s = slots_[id.index];
  return s.source != nullptr && s.generation == id.generation ? &s : nullptr;
}

const voxel::MaterialVolume* ObjectRegistry::volume(ObjectId id) const {
  const Slot* s = slot(id);
  return s ? s->source->volume(s->key) : nullptr;
}

std::optional<glm::mat4> ObjectRegistry::model(ObjectId id) const {
  const Slot* s = slot(id);
  return s ? s->source->model(s->key) : std::nullopt;
}

std::optional<ObjectId> ObjectRegistry::find(const VolumeSource& source, VolumeSource::Key key) const {
  for (const auto& [src, keys] : by_source_) {
    if (src != &source) continue;
    auto it = keys.find(key);
    if (it == keys.end()) return std::nullopt;
    return ObjectId{it->second, slots_[it->second].generation};
  }
  return std::nullopt;
}

}  // namespace rubble::runtime
