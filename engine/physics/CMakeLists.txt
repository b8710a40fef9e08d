# Bullet comes from Debian (single precision, pkg-config bullet). Its headers are SYSTEM so our
# -Werror warnings never fire on them; nothing in our public headers includes Bullet.
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet)

rubble_add_module(physics
  SOURCES voxel_boxes.cpp mass_properties.cpp islands.cpp voxel_shape.cpp physics_world.cpp
          world_step.cpp world_damage.cpp simulation.cpp scenarios.cpp
  DEPENDS rubble::voxel
  PRIVATE_DEPENDS PkgConfig::BULLET)
get_target_property(rubble_bullet_includes PkgConfig::BULLET INTERFACE_INCLUDE_DIRECTORIES)
target_include_directories(rubble_physics SYSTEM PRIVATE ${rubble_bullet_includes})
