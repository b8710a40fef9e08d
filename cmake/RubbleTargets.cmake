# Helpers that give every Rubble target the same warnings and layout.
# Warnings are errors on our own targets only, never globally (third-party headers are SYSTEM).

function(rubble_set_warnings target)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Werror
                                             -Wshadow -Wconversion -Wno-sign-conversion)
  endif()
endfunction()

# rubble_add_module(NAME SOURCES ... DEPENDS ... PRIVATE_DEPENDS ...)
# One static library per engine module, alias rubble::NAME, public headers in include/.
function(rubble_add_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS;PRIVATE_DEPENDS" ${ARGN})
  add_library(rubble_${name} STATIC ${ARG_SOURCES})
  add_library(rubble::${name} ALIAS rubble_${name})
  target_include_directories(rubble_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                            PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(rubble_${name} PUBLIC ${ARG_DEPENDS} PRIVATE ${ARG_PRIVATE_DEPENDS})
  target_compile_features(rubble_${name} PUBLIC cxx_std_20)
  rubble_set_warnings(rubble_${name})
endfunction()
