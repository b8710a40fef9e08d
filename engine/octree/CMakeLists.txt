find_package(TBB REQUIRED)
rubble_add_module(octree
  SOURCES alpha_lut.cpp alpha_reader.cpp build.cpp emit.cpp inspect.cpp octree.cpp
          octree_builder.cpp seed_octree.cpp
  DEPENDS rubble::voxel
  PRIVATE_DEPENDS TBB::tbb)
