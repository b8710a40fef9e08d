# game/replay: the replay report's statistics and files, from hand-built runs (no scene, no GPU).
rubble_add_test(rubble_replay_report_tests unit
  SOURCES replay_report_test.cpp
  DEPENDS rubble_replay)

# A replay report as a set: cleared before, marked last, interrupted said (issue 30).
rubble_add_test(rubble_report_set_tests unit
  SOURCES report_set_test.cpp
  DEPENDS rubble_replay)
