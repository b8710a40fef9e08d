# The `rubble` executable: main and one command file per mode (play, info, render, replay and
# record, perceive, view, octree); `bench` registers the benchmarks' own subcommands.
add_executable(rubble main.cpp info_command.cpp render_command.cpp play_command.cpp play_window.cpp
                      perceive_command.cpp perceive_stimulus.cpp perceive_screens.cpp input_script_player.cpp
                      play_hud.cpp replay_command.cpp view_command.cpp view_window.cpp view_state.cpp
                      view_octree.cpp octree_command.cpp view_panel_build.cpp view_animation.cpp)
target_include_directories(rubble PRIVATE ${RUBBLE_GAME_DIR})
# The program stays at build/<preset>/game/rubble, where tools/play, tools/record_replays and the
# README run it.
set_target_properties(rubble PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/game)
target_link_libraries(rubble PRIVATE rubble_bench rubble_replay rubble_runtime rubble_cli rubble_perception rubble::ui
                                     SDL2::SDL2 nlohmann_json::nlohmann_json CLI11::CLI11)
# The HUD (play_hud.cpp) draws with Dear ImGui itself; rubble::ui links the library.
target_include_directories(rubble SYSTEM PRIVATE ${SDL2_INCLUDE_DIRS} ${RUBBLE_IMGUI_INCLUDE_DIR})
rubble_set_warnings(rubble)
