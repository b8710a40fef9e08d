# The stability suite (ctest label `stability`): numeric pass criteria over several seeds,
# never timings. The slow binary also carries the label `slow` so sanitizer runs can skip it
# (ctest -L stability -LE slow).
rubble_add_test(rubble_stability_tests stability
  SOURCES stack_test.cpp tunnelling_test.cpp extreme_test.cpp fracture_test.cpp
          local_islands_test.cpp
  DEPENDS rubble::physics)

add_executable(rubble_stability_slow_tests pyramid_test.cpp ${RUBBLE_TESTS_DIR}/test_main.cpp)
target_link_libraries(rubble_stability_slow_tests PRIVATE rubble::physics GTest::gtest)
target_include_directories(rubble_stability_slow_tests PRIVATE ${RUBBLE_TESTS_DIR})
target_compile_definitions(rubble_stability_slow_tests PRIVATE
  RUBBLE_TESTDATA_DIR="${RUBBLE_TESTDATA_DIR}" RUBBLE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
rubble_set_warnings(rubble_stability_slow_tests)
# One ctest test for the whole binary: gtest_discover_tests cannot pass a two-label list.
add_test(NAME StabilityPyramid.Pyramid1240Boxes COMMAND rubble_stability_slow_tests)
set_tests_properties(StabilityPyramid.Pyramid1240Boxes PROPERTIES LABELS "stability;slow")

# Unit tests of the physics module and the fixed-step loop (label `unit`).
rubble_add_test(rubble_physics_unit_tests unit
  SOURCES physics_unit_test.cpp
  DEPENDS rubble::physics)
