rubble_add_test(rubble_cli_tests integration
  SOURCES cli_test.cpp replay_test.cpp hostile_input_test.cpp replay_console_test.cpp iso_range_test.cpp
          vox_info_test.cpp  # info --json on .vox scenes, hostile scene graphs
  DEPENDS rubble::core nlohmann_json::nlohmann_json)
target_compile_definitions(rubble_cli_tests PRIVATE RUBBLE_BINARY="$<TARGET_FILE:rubble>")
add_dependencies(rubble_cli_tests rubble)

# `rubble perceive`: simulated sessions fitted by tools/fit_psychometric.py, a session killed
# and resumed, a scripted session in a window under Xvfb.
rubble_add_test(rubble_perceive_tests integration
  SOURCES perceive_test.cpp
  DEPENDS rubble::core nlohmann_json::nlohmann_json)
target_compile_definitions(rubble_perceive_tests PRIVATE RUBBLE_BINARY="$<TARGET_FILE:rubble>")
add_dependencies(rubble_perceive_tests rubble)


# The main job exactly as `tools/play` runs it without a display: `rubble` with no mode plays the
# whole demo headless and writes out/play/{screenshot.png,cost.json,cost.txt}. Slow (the full
# replay, ray cast in software every frame).
add_test(NAME cli_default_action_plays_the_demo COMMAND rubble WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(cli_default_action_plays_the_demo PROPERTIES LABELS "integration;slow"
  ENVIRONMENT "SDL_VIDEODRIVER=offscreen;ASAN_OPTIONS=detect_leaks=0"
  PASS_REGULAR_EXPRESSION "wrote out/play/cost.json")

# `rubble play --window` under Xvfb with a scripted input sequence (tests/modes/scripts).
rubble_add_test(rubble_play_window_tests integration
  SOURCES play_window_test.cpp
  DEPENDS rubble::core rubble::render nlohmann_json::nlohmann_json)
target_compile_definitions(rubble_play_window_tests PRIVATE RUBBLE_BINARY="$<TARGET_FILE:rubble>")
add_dependencies(rubble_play_window_tests rubble)

# `rubble render`'s defaults and `rubble view` (a scripted session under Xvfb): screenshots are
# read back to check that they show something.
rubble_add_test(rubble_view_tests integration
  SOURCES render_defaults_test.cpp view_test.cpp
  DEPENDS rubble::render nlohmann_json::nlohmann_json)
target_compile_definitions(rubble_view_tests PRIVATE RUBBLE_BINARY="$<TARGET_FILE:rubble>")
add_dependencies(rubble_view_tests rubble)

# tools/fit_psychometric.py reaches the maximum likelihood within its bounds: 20 simulated
# sessions, each fit checked against a dense grid (Python; about a minute here, so `slow`).
add_test(NAME FitPsychometric.ReachesTheDenseGridsMaximum
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/fit_psychometric_test.py $<TARGET_FILE:rubble> ${PROJECT_SOURCE_DIR})
set_tests_properties(FitPsychometric.ReachesTheDenseGridsMaximum PROPERTIES LABELS "integration;slow")

# Hostile output folders and session folders (issue 30): overlapping outputs, folders in use,
# report sets cleared and marked last, interrupted runs, sessions that cannot be trusted.
rubble_add_test(rubble_hostile_output_tests integration
  SOURCES hostile_outputs_test.cpp session_guard_cli_test.cpp
  DEPENDS rubble::core nlohmann_json::nlohmann_json)
target_compile_definitions(rubble_hostile_output_tests PRIVATE RUBBLE_BINARY="$<TARGET_FILE:rubble>")
add_dependencies(rubble_hostile_output_tests rubble)

# Input that used to be silently ignored or misreported (issue 30): options of the other file
# type, sidecars wrong about the compression, gzip without its trailer, scene and experiment
# names, recorded scene paths.
rubble_add_test(rubble_hostile_ignored_tests integration
  SOURCES hostile_ignored_test.cpp
  DEPENDS rubble::core rubble::voxel)
target_compile_definitions(rubble_hostile_ignored_tests PRIVATE RUBBLE_BINARY="$<TARGET_FILE:rubble>")
add_dependencies(rubble_hostile_ignored_tests rubble)

# Issue 30's limits: nesting depth in every JSON file, counts checked before the work they imply,
# replays that hold what they do not play (the real binary; every refusal exit 1).
rubble_add_test(rubble_hostile_limits_tests integration
  SOURCES hostile_limits_test.cpp
  DEPENDS rubble::core)
target_compile_definitions(rubble_hostile_limits_tests PRIVATE RUBBLE_BINARY="$<TARGET_FILE:rubble>")
add_dependencies(rubble_hostile_limits_tests rubble)
