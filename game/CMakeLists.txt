# game/ is the `rubble` program, one room and one target per role; the arrows point one way:
#   scenes <- runtime <- {bench, modes},  options (modes/) <- {bench, modes}
# scenes:  scene files, replays, generators, volume files (rubble_scenes; voxel only)
# runtime: the frame loop, object octrees, GPU objects, renderer, cost report (rubble_runtime)
# perception: experiments, staircases, the simulated observer, the trial log (rubble_perception)
# bench:   the benchmarks and their NanoVDB/OpenVDB peers (rubble_bench)
# modes:   main and the modes of the program, and the options they share (rubble)
find_package(TBB REQUIRED)
find_package(SDL2 REQUIRED)

add_subdirectory(scenes)
add_subdirectory(runtime)
add_subdirectory(perception)

# The options every command shares; the benchmarks take them too.
add_library(rubble_options STATIC modes/options.cpp modes/interrupt.cpp modes/input_script.cpp)
target_include_directories(rubble_options PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/modes)
target_link_libraries(rubble_options PUBLIC rubble_scenes rubble::octree CLI11::CLI11)
rubble_set_warnings(rubble_options)

add_subdirectory(bench)

add_executable(rubble modes/main.cpp modes/info_command.cpp modes/render_command.cpp modes/play_command.cpp
                      modes/play_window.cpp modes/perceive_command.cpp modes/perceive_stimulus.cpp
                      modes/perceive_screens.cpp modes/input_script_player.cpp modes/play_hud.cpp
                      modes/view_command.cpp modes/view_window.cpp modes/view_state.cpp modes/view_octree.cpp
                      modes/octree_command.cpp modes/view_panel_build.cpp modes/view_animation.cpp)
target_link_libraries(rubble PRIVATE rubble_runtime rubble_bench rubble_options rubble_perception rubble::ui SDL2::SDL2
                                     nlohmann_json::nlohmann_json CLI11::CLI11)
target_include_directories(rubble PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/bench)
# The HUD (play_hud.cpp) draws with Dear ImGui itself; rubble::ui links the library.
target_include_directories(rubble SYSTEM PRIVATE ${SDL2_INCLUDE_DIRS} /usr/include/imgui)
rubble_set_warnings(rubble)
