# engine/core: asserts, results, hashing, files and the atomic writer, profiling, the thread pool,
# handles, the log.
rubble_add_test(rubble_core_tests unit
  SOURCES core_test.cpp parallel_test.cpp profile_test.cpp file_writer_test.cpp handle_test.cpp log_test.cpp
  DEPENDS rubble::core)
