# rubble::render: GL context (window or offscreen), shader programs, per-object GPU data, the
# GPU ray casters (brute-force marcher and octree traversal), the CPU ray caster, timing and
# screenshots.
find_package(SDL2 REQUIRED)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)

rubble_add_module(render
  SOURCES gl_context.cpp shader_program.cpp shader_source.cpp image.cpp camera.cpp
          gpu_volume.cpp gpu_octree.cpp render_target.cpp gpu_timer.cpp ray_caster.cpp
          octree_lookup.cpp cpu_ray_caster.cpp render_octree.cpp debug_lines.cpp stb_impl.cpp
          gpu_octree_builder.cpp gl_handle.cpp level_grid.cpp
  DEPENDS rubble::voxel rubble::octree glm::glm
  PRIVATE_DEPENDS PkgConfig::EPOXY SDL2::SDL2)

# GL, SDL and stb headers are third-party: never compiled with our warnings.
target_include_directories(rubble_render SYSTEM PRIVATE ${SDL2_INCLUDE_DIRS} ${RUBBLE_STB_INCLUDE_DIR})
set_source_files_properties(stb_impl.cpp PROPERTIES COMPILE_OPTIONS "-w")

# Shaders are read at run time from the source tree (RUBBLE_SHADER_DIR overrides).
target_compile_definitions(rubble_render PRIVATE
  RUBBLE_DEFAULT_SHADER_DIR="${PROJECT_SOURCE_DIR}/shaders"
  $<$<CONFIG:Debug>:RUBBLE_GL_DEBUG=1>)

