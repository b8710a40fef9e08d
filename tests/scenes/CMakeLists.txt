# game/scenes: scene files, replays, generators and .vox files played as scenes (their objects
# loaded through the runtime, as play loads them).
rubble_add_test(rubble_scenes_tests integration
  SOURCES scenes_test.cpp
          vox_scene_import_test.cpp  # .vox files played as scenes (issue 30)
  DEPENDS rubble_runtime)
