rubble_add_module(core
  SOURCES assert.cpp file.cpp fixed_step.cpp hash.cpp log.cpp profile.cpp
  PRIVATE_DEPENDS PkgConfig::XXHASH)
