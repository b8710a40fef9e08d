rubble_add_test(rubble_octree_tests unit
  SOURCES brick_summary_test.cpp equivalence_test.cpp exact_test.cpp file_test.cpp incremental_test.cpp metrics_test.cpp progressive_test.cpp pyramid_test.cpp stiff_test.cpp
  DEPENDS rubble::octree)

rubble_add_test(rubble_octree_slow_tests slow
  SOURCES huge_volume_test.cpp
  DEPENDS rubble::octree)
