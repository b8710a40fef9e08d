# game/perception: the library's rules (staircases, session plan, observer, trial log, experiment
# files) and the refinement schedule the stimuli are drawn on.
rubble_add_test(rubble_perception_tests unit
  SOURCES perception_test.cpp
  DEPENDS rubble_perception rubble_runtime)

# The trial log against files it did not write and values past their column's range (issue 30).
rubble_add_test(rubble_session_guard_tests unit
  SOURCES session_guard_test.cpp
  DEPENDS rubble_perception)
