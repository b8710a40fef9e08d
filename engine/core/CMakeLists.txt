find_package(TBB REQUIRED)
rubble_add_module(core
  SOURCES assert.cpp file.cpp fixed_step.cpp hash.cpp log.cpp parallel.cpp profile.cpp
  PRIVATE_DEPENDS PkgConfig::XXHASH TBB::tbb)
