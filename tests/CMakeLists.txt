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
  # One folder per engine module and per game room, as the source is laid out; labels (unit,
  # stability, render, integration, slow) select the kinds.
  foreach(room core voxel octree physics render scenes runtime perception replay modes)
    add_subdirectory(${room})
  endforeach()

  # No include in engine/ or game/ goes up the stack (docs/architecture.md).
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  add_test(NAME Layering.NoIncludeGoesUpTheStack
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/layering_test.py ${PROJECT_SOURCE_DIR})
  set_tests_properties(Layering.NoIncludeGoesUpTheStack PROPERTIES LABELS unit)
endif()

if(RUBBLE_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
