# Test suites, registered with ctest and labelled: unit, stability, render, integration, fuzz.
# Benchmarks live under bench/ and are never timed by tests.

if(RUBBLE_BUILD_TESTS)
  find_package(GTest REQUIRED)
  set(RUBBLE_TESTS_DIR ${CMAKE_CURRENT_SOURCE_DIR})

  # rubble_add_test(NAME LABEL SOURCES ... DEPENDS ...): one gtest binary, its tests discovered
  # one by one so ctest reports each.
  function(rubble_test_binary name)
    cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS" ${ARGN})
    add_executable(${name} ${ARG_SOURCES} ${RUBBLE_TESTS_DIR}/test_main.cpp)
    target_link_libraries(${name} PRIVATE ${ARG_DEPENDS} GTest::gtest)
    target_include_directories(${name} PRIVATE ${RUBBLE_TESTS_DIR})
    target_compile_definitions(${name} PRIVATE
      RUBBLE_TESTDATA_DIR="${RUBBLE_TESTDATA_DIR}"
      RUBBLE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    rubble_set_warnings(${name})
  endfunction()

  function(rubble_add_test name label)
    rubble_test_binary(${name} ${ARGN})
    gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
  endfunction()

  # rubble_add_slow_test(TEST_NAME BINARY LABEL SOURCES ... DEPENDS ...): one ctest test for the
  # whole binary, labelled LABEL and `slow` (gtest_discover_tests cannot pass a two-label list),
  # so the sanitizer presets can leave it out.
  function(rubble_add_slow_test test_name name label)
    rubble_test_binary(${name} ${ARGN})
    add_test(NAME ${test_name} COMMAND ${name})
    set_tests_properties(${test_name} PROPERTIES LABELS "${label};slow")
  endfunction()

  include(GoogleTest)
  add_subdirectory(unit)
  add_subdirectory(integration)
  add_subdirectory(game)
  add_subdirectory(stability)
  add_subdirectory(octree)
  add_subdirectory(render)
endif()

if(RUBBLE_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
