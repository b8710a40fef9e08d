# libFuzzer targets for every parser (built by the `fuzz` preset with clang). Each is also a
# ctest test (label fuzz) that runs for RUBBLE_FUZZ_SECONDS from the corpus kept in corpus/;
# new inputs it finds go to the build tree, never into the source corpus.

set(RUBBLE_FUZZ_SECONDS 20 CACHE STRING "Seconds each fuzzer runs under ctest")

function(rubble_add_fuzzer name)
  cmake_parse_arguments(ARG "" "CORPUS" "SOURCES;DEPENDS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPENDS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  rubble_set_warnings(${name})
  set(work ${CMAKE_CURRENT_BINARY_DIR}/${name}_corpus)
  file(MAKE_DIRECTORY ${work})
  add_test(NAME ${name}
           COMMAND ${name} -max_total_time=${RUBBLE_FUZZ_SECONDS} -rss_limit_mb=2048
                   -timeout=10 -print_final_stats=1 ${work} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${ARG_CORPUS})
  set_tests_properties(${name} PROPERTIES LABELS fuzz TIMEOUT 300)
endfunction()

rubble_add_fuzzer(fuzz_vox SOURCES fuzz_vox.cpp DEPENDS rubble::voxel CORPUS vox)
rubble_add_fuzzer(fuzz_raw_sidecar SOURCES fuzz_raw_sidecar.cpp DEPENDS rubble::voxel CORPUS raw_sidecar)
rubble_add_fuzzer(fuzz_transfer_function SOURCES fuzz_transfer_function.cpp DEPENDS rubble::voxel
                  CORPUS transfer_function)
rubble_add_fuzzer(fuzz_octree_file SOURCES fuzz_octree_file.cpp DEPENDS rubble::octree CORPUS octree_file)
rubble_add_fuzzer(fuzz_scene_file SOURCES fuzz_scene_file.cpp DEPENDS rubble_scenes CORPUS scene_file)
target_compile_definitions(fuzz_scene_file PRIVATE FUZZ_SCENE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/corpus/scene_file")
rubble_add_fuzzer(fuzz_raw_load SOURCES fuzz_raw_load.cpp DEPENDS rubble::voxel CORPUS raw_load)
rubble_add_fuzzer(fuzz_cli_values SOURCES fuzz_cli_values.cpp DEPENDS rubble_cli CORPUS cli_values)
rubble_add_fuzzer(fuzz_json_text SOURCES fuzz_json_text.cpp DEPENDS nlohmann_json::nlohmann_json CORPUS json_text)
target_include_directories(fuzz_json_text PRIVATE ${PROJECT_SOURCE_DIR}/game)
rubble_add_fuzzer(fuzz_perception SOURCES fuzz_perception.cpp DEPENDS rubble_perception CORPUS perception)
rubble_add_fuzzer(fuzz_input_script SOURCES fuzz_input_script.cpp DEPENDS rubble_cli CORPUS input_script)
