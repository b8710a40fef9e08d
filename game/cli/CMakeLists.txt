# The command line every mode shares: the option validators (one set, for every mode and
# benchmark), the interrupt flag (Ctrl-C ends a long run with its partial results written) and
# input scripts. It knows the scenes and the octree's options, nothing of the runtime.
add_library(rubble_cli STATIC options.cpp interrupt.cpp input_script.cpp)
target_include_directories(rubble_cli PUBLIC ${RUBBLE_GAME_DIR})
target_link_libraries(rubble_cli PUBLIC rubble_scenes rubble::octree CLI11::CLI11)
rubble_set_warnings(rubble_cli)
