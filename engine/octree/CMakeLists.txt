# Threads come from rubble::core's pool (core/parallel.hpp); the module itself names no oneTBB.
rubble_add_module(octree
  SOURCES alpha_lut.cpp alpha_reader.cpp build_scheduler.cpp edit.cpp emit.cpp full_build.cpp inspect.cpp octree.cpp
          error_metrics.cpp octree_file.cpp progressive_build.cpp pyramid_builder.cpp rotation.cpp seed_octree.cpp
  DEPENDS rubble::voxel)
