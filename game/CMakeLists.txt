# NanoVDB and OpenVDB are peers in the octree benchmark; their heavy headers live in one file.
find_library(OPENVDB_LIBRARY openvdb REQUIRED)
find_package(TBB REQUIRED)
find_package(SDL2 REQUIRED)
pkg_check_modules(IMATH REQUIRED IMPORTED_TARGET Imath)
add_library(rubble_vdb_peers STATIC vdb_peers.cpp)
target_link_libraries(rubble_vdb_peers PUBLIC glm::glm PRIVATE rubble::core ${OPENVDB_LIBRARY} PkgConfig::IMATH TBB::tbb)
rubble_set_warnings(rubble_vdb_peers)

add_subdirectory(scenes)

# The game itself (the frame loop, octree and GPU sync, cost reports) as a library, so the
# integration tests drive the same code the program runs.
add_library(rubble_game STATIC object_octrees.cpp gpu_objects.cpp renderer.cpp game.cpp cost_report.cpp)
target_include_directories(rubble_game PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rubble_game PUBLIC rubble_scenes rubble::physics rubble::render rubble::octree nlohmann_json::nlohmann_json)
rubble_set_warnings(rubble_game)

add_executable(rubble main.cpp info_command.cpp bench_octree.cpp bench_physics.cpp render_command.cpp bench_render.cpp
                      play_command.cpp play_window.cpp)
target_link_libraries(rubble PRIVATE rubble_game rubble::voxel rubble::octree rubble_vdb_peers rubble::physics rubble::render
                                     rubble::ui SDL2::SDL2 nlohmann_json::nlohmann_json CLI11::CLI11)
target_include_directories(rubble SYSTEM PRIVATE ${SDL2_INCLUDE_DIRS})
rubble_set_warnings(rubble)
