# game/ by room: scenes (scene files, replays, generators, .vox scenes) and the runtime (the
# frame loop, object octrees, cost report), driven through the libraries the program runs.
rubble_add_test(rubble_game_tests integration
  SOURCES runtime_test.cpp scenes_test.cpp
  DEPENDS rubble_runtime)
