find_package(TBB REQUIRED)
rubble_add_module(octree
  SOURCES alpha_lut.cpp alpha_reader.cpp build.cpp build_scheduler.cpp edit.cpp emit.cpp inspect.cpp octree.cpp
          error_metrics.cpp octree_builder.cpp octree_file.cpp progressive_build.cpp rotation.cpp seed_octree.cpp
  DEPENDS rubble::voxel
  PRIVATE_DEPENDS TBB::tbb)
target_link_libraries(rubble_octree PUBLIC TBB::tbb)
