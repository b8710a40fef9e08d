#include "scenes/scene_content_hash.hpp"

#include <cstdint>
#include <span>

#include "rubble/core/hash.hpp"
#include "scenes/replay_file.hpp"

namespace rubble::scenes {

std::string scene_content_hash(const Scene& s) {
  StateHasher h;
  for (const SceneObject& o : s.objects) {
    h.add_bytes(o.volume.name.data(), o.volume.name.size());
    h.add(o.kind);
    h.add(o.position);
    h.add(o.yaw_degrees);
    h.add(o.voxel_size);
    h.add(o.volume.indices.dims());
    h.add_span(std::span<const std::uint8_t>(o.volume.indices.data()));
    h.add(o.volume.palette.colours);
  }
  return scenes::hash_hex(h.digest());
}

}  // namespace rubble::scenes
