# Engine modules, dependencies pointing one way: core <- voxel <- octree <- {physics, render} <- ui.
add_subdirectory(core)
add_subdirectory(voxel)
add_subdirectory(octree)
add_subdirectory(physics)
add_subdirectory(render)
add_subdirectory(ui)
