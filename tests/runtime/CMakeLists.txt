# game/runtime: the frame loop (Game), object octrees, cost report and what `rubble play` puts in
# a person's hands, driven through the library the program runs.
rubble_add_test(rubble_runtime_tests integration
  SOURCES runtime_test.cpp
  DEPENDS rubble_runtime)

# What `rubble play` puts in a person's hands: the input script a UI test plays, the
# first-person camera, the debris particles and the tools (on the demo scene, no renderer).
rubble_add_test(rubble_play_tests unit
  SOURCES play_test.cpp
  DEPENDS rubble_runtime rubble_cli)

# The stability suite's scenarios as shipped scenes, judged by its criteria (label `stability`);
# the pyramid (7 s in release, far longer under the sanitizers) is its own binary labelled `slow` too.
rubble_add_test(rubble_stability_scene_tests stability
  SOURCES stability_scenes_test.cpp
  DEPENDS rubble_runtime)
rubble_add_slow_test(StabilityScenes.BoxPyramid rubble_stability_scene_slow_tests stability
  SOURCES stability_scenes_slow_test.cpp
  DEPENDS rubble_runtime)

# The game's whole frame, headless. Here the two exit-time llvmpipe blocks of lsan.supp show as
# "<unknown module>" (as in the rubble binary), which no suppression can match, so leak checks
# are off for this binary (ASan and UBSan stay on); the game's own code is leak-checked without
# GL in rubble_runtime_tests.
rubble_add_test(rubble_game_render_tests render
  SOURCES game_render_test.cpp
  DEPENDS rubble_runtime)
# Every shipped scene to the end of its session, drawn by each caster: slow (about a minute).
rubble_add_slow_test(render_game_pictures rubble_game_pictures_tests render
  SOURCES game_pictures_test.cpp
  DEPENDS rubble_runtime)
set_tests_properties(render_game_pictures PROPERTIES ENVIRONMENT "SDL_VIDEODRIVER=offscreen")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/game_render_test_env.cmake
  "foreach(t IN LISTS rubble_game_render_tests_TESTS)\n"
  "  set_tests_properties(\${t} PROPERTIES ENVIRONMENT \"SDL_VIDEODRIVER=offscreen;ASAN_OPTIONS=detect_leaks=0:abort_on_error=1\")\n"
  "endforeach()\n")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_BINARY_DIR}/game_render_test_env.cmake)
