rubble_add_test(rubble_octree_tests unit
  SOURCES equivalence_test.cpp
  DEPENDS rubble::octree)
