# game/ is the `rubble` program: one room, one folder, one target and one namespace per role.
# The arrows point one way (docs/architecture.md draws it; tests/layering_test.py checks it):
#
#   modes -> bench -> replay -> {runtime, perception, cli} -> scenes -> engine
#
# scenes:     scene files, replay files, generators, volume files, scene hashes (rubble_scenes)
# runtime:    the frame loop, object octrees, GPU objects, renderer, cost report (rubble_runtime)
# perception: experiments, staircases, the simulated observer, the trial log (rubble_perception)
# cli:        the option validators every command shares, interrupts, input scripts (rubble_cli)
# replay:     plays, records, checks and reports replays (rubble_replay)
# bench:      the benchmarks and their NanoVDB/OpenVDB peers (rubble_bench)
# modes:      main and the command of every mode (the `rubble` executable)
#
# Includes name their room (#include "replay/replay_run.hpp"), so every room's target puts
# game/ on the include path.
find_package(TBB REQUIRED)
find_package(SDL2 REQUIRED)

set(RUBBLE_GAME_DIR ${CMAKE_CURRENT_SOURCE_DIR})

add_subdirectory(scenes)
add_subdirectory(runtime)
add_subdirectory(perception)
add_subdirectory(cli)
add_subdirectory(replay)
add_subdirectory(bench)
add_subdirectory(modes)
