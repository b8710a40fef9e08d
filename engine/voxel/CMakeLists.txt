rubble_add_module(voxel
  SOURCES animation.cpp dense_volume.cpp edits.cpp material_volume.cpp palette.cpp raw_io.cpp
          procedural.cpp transfer_function.cpp vox_io.cpp vox_scene.cpp
  DEPENDS rubble::core glm::glm
  PRIVATE_DEPENDS ZLIB::ZLIB nlohmann_json::nlohmann_json)
