# Headless render tests (label `render`): golden images on Mesa llvmpipe through SDL2's
# offscreen driver (EGL, no X server), edge-case rays, octree vs brute-force vs CPU agreement.
# RUBBLE_UPDATE_GOLDENS=1 rewrites tests/render/golden/*.png from the current renders.
rubble_add_test(rubble_render_tests render
  SOURCES render_support.cpp shader_test.cpp golden_test.cpp edge_case_test.cpp agreement_test.cpp
          upload_test.cpp symmetric_test.cpp gpu_octree_builder_test.cpp level_grid_test.cpp
  DEPENDS rubble::render rubble::octree)
target_compile_definitions(rubble_render_tests PRIVATE
  RUBBLE_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden")
# No display here: SDL's offscreen driver. Leak checking is off for this binary, as for every
# other process that opens GL: with llvmpipe loaded, LeakSanitizer's own exit-time tracer
# crashed (signal 11, "LeakSanitizer has encountered a fatal error") after every test had
# passed, in one clone of the tree and not in another whose binaries differed only in embedded
# paths. ASan and UBSan stay on; the engine's code without GL is leak-checked in its own tests.
# lsan.supp stays for running this binary by hand with leak checks on.
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES
  ${CMAKE_CURRENT_BINARY_DIR}/render_test_env.cmake)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/render_test_env.cmake
  "foreach(t IN LISTS rubble_render_tests_TESTS)\n"
  "  set_tests_properties(\${t} PROPERTIES ENVIRONMENT \"SDL_VIDEODRIVER=offscreen;ASAN_OPTIONS=detect_leaks=0:abort_on_error=1\")\n"
  "endforeach()\n")

# The `rubble render` and `rubble bench render` commands run headless end to end.
add_test(NAME render_cli_solid_vox
  COMMAND rubble render ${RUBBLE_TESTDATA_DIR}/vox/deer.vox --size 160x120 --out ${CMAKE_CURRENT_BINARY_DIR}/cli_deer.png)
add_test(NAME render_cli_iso_raw
  COMMAND rubble render ${RUBBLE_TESTDATA_DIR}/raw/mni152_gm_197x233x189_u8.raw.gz --mode iso --iso 128
          --size 160x120 --out ${CMAKE_CURRENT_BINARY_DIR}/cli_brain_iso.png)
add_test(NAME render_cli_rejects_solid_raw
  COMMAND rubble render ${RUBBLE_TESTDATA_DIR}/raw/mni152_gm_197x233x189_u8.raw.gz --mode solid --out x.png)
set_tests_properties(render_cli_rejects_solid_raw PROPERTIES WILL_FAIL TRUE)
add_test(NAME render_bench_smoke
  COMMAND rubble bench render --width 64 --height 48 --frames 1 --data ${RUBBLE_TESTDATA_DIR}
          --json ${CMAKE_CURRENT_BINARY_DIR}/bench_render_smoke.json)
# In the rubble binary the two exit-time blocks of lsan.supp show as "<unknown module>", which no
# suppression matches, so leak checking is off for these processes (ASan and UBSan stay on).
set_tests_properties(render_cli_solid_vox render_cli_iso_raw render_cli_rejects_solid_raw render_bench_smoke
  PROPERTIES LABELS render ENVIRONMENT
  "SDL_VIDEODRIVER=offscreen;ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
