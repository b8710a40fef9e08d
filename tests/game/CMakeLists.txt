# game/ by room: scenes (scene files, replays, generators, .vox scenes) and the runtime (the
# frame loop, object octrees, cost report), driven through the libraries the program runs.
rubble_add_test(rubble_game_tests integration
  SOURCES runtime_test.cpp scenes_test.cpp
          vox_scene_import_test.cpp  # .vox files played as scenes (issue 30)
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
rubble_add_slow_test(StabilityScenes.BoxPyramid rubble_stability_scene_slow_tests stability
  SOURCES stability_scenes_slow_test.cpp
  DEPENDS rubble_runtime)

# The perception library's rules (staircases, session plan, observer, trial log, experiment
# files) and the refinement schedule the stimuli are drawn on.
rubble_add_test(rubble_perception_tests unit
  SOURCES perception_test.cpp
  DEPENDS rubble_perception rubble_runtime)

# What `rubble play` puts in a person's hands: the input script a UI test plays, the
# first-person camera, the debris particles and the tools (on the demo scene, no renderer).
rubble_add_test(rubble_play_tests unit
  SOURCES play_test.cpp
  DEPENDS rubble_runtime rubble_options)

# The trial log against files it did not write and values past their column's range (issue 30).
rubble_add_test(rubble_session_guard_tests unit
  SOURCES session_guard_test.cpp
  DEPENDS rubble_perception)

# A replay report as a set: cleared before, marked last, interrupted said (issue 30).
rubble_add_test(rubble_report_set_tests unit
  SOURCES report_set_test.cpp
  DEPENDS rubble_bench rubble_runtime)
