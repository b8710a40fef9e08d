# engine/voxel: volumes, edits, .raw/.vox readers and MagicaVoxel scenes, transfer functions,
# animation, the JSON reader.
rubble_add_test(rubble_voxel_tests unit
  SOURCES volume_test.cpp edits_test.cpp raw_io_test.cpp vox_io_test.cpp
          transfer_function_test.cpp animation_test.cpp json_parse_test.cpp
          vox_scene_test.cpp  # public scene files (tests/data/vox) against ogt_vox's formula and vengi's golden volumes
  DEPENDS rubble::voxel nlohmann_json::nlohmann_json ZLIB::ZLIB)
