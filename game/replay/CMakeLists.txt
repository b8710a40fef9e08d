# Replays: playing one headless and deterministically (replay_run), the checks a recording
# writes and a replay verifies (replay_checks), the error a progressive octree shows against
# its full build over time (error_tracker), and the report of a set of runs with its plots
# (replay_report, line_plot). `rubble replay` and `rubble record` (modes/) and the benchmarks
# (bench/) use it; it uses the runtime.
add_library(rubble_replay STATIC replay_run.cpp replay_checks.cpp replay_report.cpp error_tracker.cpp line_plot.cpp)
target_include_directories(rubble_replay PUBLIC ${RUBBLE_GAME_DIR})
# stb_easy_font (the plots' text) is third-party: a system include, never compiled with our warnings.
target_include_directories(rubble_replay SYSTEM PRIVATE ${RUBBLE_STB_INCLUDE_DIR})
target_link_libraries(rubble_replay PUBLIC rubble_runtime rubble_scenes rubble::render nlohmann_json::nlohmann_json)
rubble_set_warnings(rubble_replay)
