cmake_minimum_required(VERSION 3.25)
project(Rubble VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(RUBBLE_BUILD_TESTS "Build the GoogleTest suites" ON)
option(RUBBLE_BUILD_FUZZERS "Build the libFuzzer targets (needs clang)" OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(RubbleTargets)

# Every library comes from Debian 12 packages (tools/setup installs them).
find_package(PkgConfig REQUIRED)
find_package(ZLIB REQUIRED)
find_package(glm REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(CLI11 REQUIRED)
pkg_check_modules(XXHASH REQUIRED IMPORTED_TARGET libxxhash)
# Header-only third-party code Debian installs in folders of their own (stb/, imgui/): found, not assumed.
find_path(RUBBLE_STB_INCLUDE_DIR stb_image_write.h PATH_SUFFIXES stb REQUIRED)
find_path(RUBBLE_IMGUI_INCLUDE_DIR imgui.h PATH_SUFFIXES imgui REQUIRED)

# Real test data that nobody here made lives beside the checkout (../shared/testdata).
set(RUBBLE_TESTDATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared/testdata" CACHE PATH
    "Directory holding the shared test data (vox/, raw/)")

add_subdirectory(engine)
add_subdirectory(game)

if(RUBBLE_BUILD_TESTS OR RUBBLE_BUILD_FUZZERS)
  enable_testing()
  add_subdirectory(tests)
endif()
