rubble_add_test(rubble_cli_tests integration
  SOURCES cli_test.cpp
  DEPENDS rubble::core nlohmann_json::nlohmann_json)
target_compile_definitions(rubble_cli_tests PRIVATE RUBBLE_BINARY="$<TARGET_FILE:rubble>")
add_dependencies(rubble_cli_tests rubble)
