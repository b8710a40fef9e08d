#pragma once
// A content hash of what a scene loads (every object's voxels, palette and placement), so a
// replay can say when its scene changed since it was recorded.

#include <string>

#include "scenes/scene.hpp"

namespace rubble::scenes {

std::string scene_content_hash(const Scene& scene);

}  // namespace rubble::scenes
