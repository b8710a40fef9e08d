# The scenes library: scene files (assets/scenes/*.json) and replays read into Scenes, the
# generators they name, volume files (.vox, .raw), and where the shipped assets and the shared
# test data are. It knows
# voxels and nothing of the runtime, so play, the benchmarks, the tests and the fuzzers share it.
add_library(rubble_scenes STATIC scene.cpp scene_file.cpp replay_file.cpp scene_generators.cpp volume_files.cpp
                          scene_content_hash.cpp)
target_include_directories(rubble_scenes PUBLIC ${RUBBLE_GAME_DIR})
target_link_libraries(rubble_scenes PUBLIC rubble::voxel PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(rubble_scenes PRIVATE RUBBLE_DEFAULT_DATA_DIR="${RUBBLE_TESTDATA_DIR}"
                                                 RUBBLE_DEFAULT_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
rubble_set_warnings(rubble_scenes)
