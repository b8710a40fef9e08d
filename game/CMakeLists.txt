add_executable(rubble main.cpp info_command.cpp bench_physics.cpp render_command.cpp bench_render.cpp)
target_link_libraries(rubble PRIVATE rubble::voxel rubble::physics rubble::render nlohmann_json::nlohmann_json CLI11::CLI11)
rubble_set_warnings(rubble)
