# game/ by room: scenes (scene files, replays, generators, .vox scenes) and the runtime (the
# frame loop, object octrees, cost report), driven through the libraries the program runs.
rubble_add_test(rubble_game_tests integration
  SOURCES runtime_test.cpp scenes_test.cpp
  DEPENDS rubble_runtime)

# The replay report's statistics and files, from hand-built runs (no scene, no GPU).
rubble_add_test(rubble_replay_report_tests unit
  SOURCES replay_report_test.cpp
  DEPENDS rubble_bench rubble_runtime)

# The stability suite's scenarios as shipped scenes, judged by its criteria (label `stability`);
# the pyramid (7 s in release, far longer under the sanitizers) is its own binary labelled `slow` too.
rubble_add_test(rubble_stability_scene_tests stability
  SOURCES stability_scenes_test.cpp
  DEPENDS rubble_runtime)
add_executable(rubble_stability_scene_slow_tests stability_scenes_slow_test.cpp ${RUBBLE_TESTS_DIR}/test_main.cpp)
target_link_libraries(rubble_stability_scene_slow_tests PRIVATE rubble_runtime GTest::gtest)
target_include_directories(rubble_stability_scene_slow_tests PRIVATE ${RUBBLE_TESTS_DIR})
target_compile_definitions(rubble_stability_scene_slow_tests PRIVATE
  RUBBLE_TESTDATA_DIR="${RUBBLE_TESTDATA_DIR}" RUBBLE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
rubble_set_warnings(rubble_stability_scene_slow_tests)
add_test(NAME StabilityScenes.BoxPyramid COMMAND rubble_stability_scene_slow_tests)
set_tests_properties(StabilityScenes.BoxPyramid PROPERTIES LABELS "stability;slow")
