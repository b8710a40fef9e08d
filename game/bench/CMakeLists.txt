# The benchmarks (`rubble bench octree|physics|render`), each registering a subcommand, and the
# peers they measure against. NanoVDB's and OpenVDB's heavy headers live in one file.
find_library(OPENVDB_LIBRARY openvdb REQUIRED)
pkg_check_modules(IMATH REQUIRED IMPORTED_TARGET Imath)
add_library(rubble_vdb_peers STATIC vdb_peers.cpp)
target_link_libraries(rubble_vdb_peers PUBLIC glm::glm PRIVATE rubble::core ${OPENVDB_LIBRARY} PkgConfig::IMATH TBB::tbb)
target_include_directories(rubble_vdb_peers PRIVATE ${RUBBLE_GAME_DIR})
rubble_set_warnings(rubble_vdb_peers)

add_library(rubble_bench STATIC bench_octree.cpp bench_octree_gpu.cpp bench_physics.cpp bench_render.cpp bench_suite.cpp)
target_include_directories(rubble_bench PUBLIC ${RUBBLE_GAME_DIR})
target_link_libraries(rubble_bench PUBLIC CLI11::CLI11 rubble::render nlohmann_json::nlohmann_json
                                   PRIVATE rubble_replay rubble_runtime rubble_cli rubble_vdb_peers TBB::tbb)
rubble_set_warnings(rubble_bench)
