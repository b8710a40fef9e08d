// Case 6: carve a 3600-voxel wall in two; both pieces' mass and centre of mass match the voxel
// sums, they spawn without overlap and without a kick.

#include <glm/gtc/quaternion.hpp>

#include "rubble/physics/mass_properties.hpp"
#include "stability_support.hpp"

namespace rubble::test {
namespace {

using namespace rubble::physics;

TEST(StabilityFracture, WallCarvedInTwoPiecesMatchVoxelSumsNoOverlapNoKick) {
  for (auto seed : seeds()) {
    PhysicsWorld world(no_sleep());
    world.add_ground_plane(0.0);
    Rng rng(seed);
    VoxelBodyDesc d;
    d.volume = solid_volume(glm::ivec3(60, 10, 6));  // 3600 voxels of 5 cm: 3 m x 0.5 m x 0.3 m
    d.volume.name = "wall";
    d.voxel_size = 0.05f;
    d.density = 2000.0f;
    const double yaw = rng.uniform(-0.3f, 0.3f);
    d.orientation = glm::angleAxis(yaw, glm::dvec3(0, 1, 0));
    auto wall = world.add_voxel_body(std::move(d));
    ASSERT_TRUE(wall.ok());
    run_for(world, 1.0);
    world.clear_volume_events();

    // A sphere through the middle, centred at voxel (30 + jitter, 5, 3).
    const glm::dvec3 local_hit(0.05 * (30.0 + rng.uniform(-3.0f, 3.0f)), 0.25, 0.15);
    const BodyState before = world.state(wall.value());
    const glm::dvec3 hit = world.volume_corner(wall.value()) + before.orientation * local_hit;
    const FractureReport r = world.apply_damage({wall.value(), hit, 0.3f, glm::vec3(0.0f)});
    ASSERT_EQ(r.new_bodies.size(), 1u) << "seed " << seed;
    ASSERT_TRUE(world.alive(wall.value()));
    report("case6.voxels_removed", static_cast<double>(r.voxels_removed), "");
    report("case6.connectivity_ms", r.connectivity_ms, "ms");
    report("case6.shape_rebuild_ms", r.shape_rebuild_ms, "ms");
    EXPECT_EQ(world.volume_events().size(), 2u);  // Created (piece), Edited (wall)

    std::uint64_t voxels_left = 0;
    for (BodyHandle piece : {wall.value(), r.new_bodies[0]}) {
      const voxel::MaterialVolume* v = world.volume(piece);
      ASSERT_NE(v, nullptr);
      const MassProperties sums = mass_from_voxels(v->indices, 0.05, 2000.0);
      voxels_left += sums.voxels;
      const BodyState s = world.state(piece);
      EXPECT_NEAR(s.mass, sums.mass, 1e-3 * sums.mass);
      const glm::dvec3 com_world = world.volume_corner(piece) + s.orientation * sums.centre;
      // 0.1 % of the piece's size.
      const double size = 0.05 * glm::length(glm::dvec3(v->indices.dims()));
      EXPECT_LT(glm::length(com_world - s.position), 1e-3 * size) << "seed " << seed;
    }
    EXPECT_EQ(voxels_left + r.voxels_removed + r.debris_voxels, 3600u);

    world.reset_max_penetration();
    double fastest = 0.0;
    float spawn_overlap = 0.0f;
    for (int i = 0; i < 60; ++i) {
      world.step();
      if (i == 0) spawn_overlap = world.counters().max_penetration_m;
      for (BodyHandle piece : {wall.value(), r.new_bodies[0]})
        fastest = std::max(fastest, static_cast<double>(glm::length(world.state(piece).linear_velocity)));
    }
    report("case6.spawn_overlap_m", spawn_overlap, "m");
    report("case6.fastest_piece_mps", fastest, "m/s");
    EXPECT_LE(spawn_overlap, 0.001);
    EXPECT_LT(fastest, 0.5);
  }
}

}  // namespace
}  // namespace rubble::test
