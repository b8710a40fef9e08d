# The stability suite (ctest label `stability`): numeric pass criteria over several seeds,
# never timings. The slow binary also carries the label `slow` so sanitizer runs can skip it
# (ctest -L stability -LE slow).
rubble_add_test(rubble_stability_tests stability
  SOURCES stack_test.cpp tunnelling_test.cpp extreme_test.cpp fracture_test.cpp
          local_islands_test.cpp
  DEPENDS rubble::physics)

rubble_add_slow_test(StabilityPyramid.Pyramid1240Boxes rubble_stability_slow_tests stability
  SOURCES pyramid_test.cpp
  DEPENDS rubble::physics)

# Unit tests of the physics module and the fixed-step loop (label `unit`).
rubble_add_test(rubble_physics_unit_tests unit
  SOURCES physics_unit_test.cpp
  DEPENDS rubble::physics)
