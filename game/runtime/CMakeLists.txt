# The runtime: the frame loop (Game), object octrees, GPU objects, the renderer and the cost
# report, as a library so the tests drive the same code the program runs. It includes neither
# the modes nor the benchmarks.
add_library(rubble_runtime STATIC work_unit_runner.cpp object_registry.cpp static_objects.cpp physics_volumes.cpp object_octrees.cpp
                                  gpu_objects.cpp caster.cpp renderer.cpp game.cpp cost_report.cpp json_file.cpp
                                  debris_particles.cpp player_tools.cpp first_person.cpp
                                  object_inspection.cpp)
target_include_directories(rubble_runtime PUBLIC ${RUBBLE_GAME_DIR})
target_link_libraries(rubble_runtime PUBLIC rubble_scenes rubble::physics rubble::render rubble::octree
                                            nlohmann_json::nlohmann_json)
rubble_set_warnings(rubble_runtime)
# stb's PNG writer header (its implementation is compiled once, in rubble::render) for the
# output files (json_file.cpp encodes PNGs in memory and writes them through the checked writer).
target_include_directories(rubble_runtime SYSTEM PRIVATE ${RUBBLE_STB_INCLUDE_DIR})
