# NanoVDB and OpenVDB are peers in the octree benchmark; their heavy headers live in one file.
find_library(OPENVDB_LIBRARY openvdb REQUIRED)
find_package(TBB REQUIRED)
pkg_check_modules(IMATH REQUIRED IMPORTED_TARGET Imath)
add_library(rubble_vdb_peers STATIC vdb_peers.cpp)
target_link_libraries(rubble_vdb_peers PUBLIC glm::glm PRIVATE rubble::core ${OPENVDB_LIBRARY} PkgConfig::IMATH TBB::tbb)
rubble_set_warnings(rubble_vdb_peers)

add_executable(rubble main.cpp info_command.cpp bench_octree.cpp bench_physics.cpp render_command.cpp bench_render.cpp)
target_link_libraries(rubble PRIVATE rubble::voxel rubble::octree rubble_vdb_peers rubble::physics rubble::render nlohmann_json::nlohmann_json CLI11::CLI11)
rubble_set_warnings(rubble)
