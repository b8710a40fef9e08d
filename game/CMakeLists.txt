add_executable(rubble main.cpp info_command.cpp)
target_link_libraries(rubble PRIVATE rubble::voxel CLI11::CLI11)
rubble_set_warnings(rubble)
