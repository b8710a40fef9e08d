// Property test of the local connectivity pass (find_detached_islands): over many random carves
// on random walls and props it reports exactly the islands the whole-object pass (find_islands)
// says break off: same voxels, counts, bounds and order.

#include <gtest/gtest.h>

#include <cstdint>
#include <optional>
#include <vector>

#include "rubble/core/rng.hpp"
#include "rubble/physics/islands.hpp"
#include "rubble/physics/mass_properties.hpp"
#include "rubble/physics/physics_world.hpp"
#include "rubble/physics/scenarios.hpp"
#include "rubble/voxel/edits.hpp"

namespace rubble::test {
namespace {

using namespace rubble::physics;

// The reference: which islands of `v` break off. Walls: the unanchored ones; props: all but the
// largest (the first of equals).
std::vector<Island> reference_detached(const voxel::Volume8& v, const std::optional<voxel::DirtyBox>& anchor,
                                       IslandMap& map) {
  find_islands(v, anchor ? *anchor : voxel::DirtyBox{}, map);
  std::vector<Island> out;
  std::size_t keep = map.islands.size();
  if (!anchor)
    for (std::size_t i = 0; i < map.islands.size(); ++i)
      if (keep == map.islands.size() || map.islands[i].voxels > map.islands[keep].voxels) keep = i;
  for (std::size_t i = 0; i < map.islands.size(); ++i)
    if (anchor ? !map.islands[i].anchored : i != keep) out.push_back(map.islands[i]);
  return out;
}

// Makes the precondition true: what would break off is removed, as apply_damage does.
void settle(voxel::Volume8& v, const std::optional<voxel::DirtyBox>& anchor) {
  IslandMap map;
  const std::vector<Island> gone = reference_detached(v, anchor, map);
  for (const Island& island : gone) (void)erase_island(v, map, island);
}

struct Coverage {
  int carves = 0, with_detached = 0, islands = 0;
};

// One carve (a sphere or a thin slab) on `v`; checks local against reference, then erases what
// broke off.
void carve_and_compare(voxel::Volume8& v, const std::optional<voxel::DirtyBox>& anchor, Rng& rng,
                       IslandMap& local, Coverage& cov, int per_turn) {
  const glm::ivec3 d = v.dims();
  voxel::DirtyBox dirty;
  if (rng.uniform(0.0f, 1.0f) < 0.6f) {
    const glm::vec3 c(rng.uniform(-1.0f, static_cast<float>(d.x) + 1.0f),
                      rng.uniform(-1.0f, static_cast<float>(d.y) + 1.0f),
                      rng.uniform(-1.0f, static_cast<float>(d.z) + 1.0f));
    dirty = voxel::carve_sphere(v, c, rng.uniform(0.5f, 0.35f * static_cast<float>(std::max({d.x, d.y, d.z}))));
  } else {  // a slab one or two voxels thick across part of the object: cuts pieces off
    const int axis = static_cast<int>(rng.uniform_int(0, 2));
    voxel::DirtyBox box{glm::ivec3(0), d};
    const int at = static_cast<int>(rng.uniform_int(0, d[axis] - 1));
    box.min[axis] = at;
    box.max[axis] = at + static_cast<int>(rng.uniform_int(1, 2));
    for (int a = 0; a < 3; ++a) {
      if (a == axis) continue;
      if (rng.uniform(0.0f, 1.0f) < 0.5f) box.min[a] = static_cast<int>(rng.uniform_int(0, d[a] / 2));
      else box.max[a] = static_cast<int>(rng.uniform_int(d[a] / 2, d[a]));
    }
    dirty = voxel::set_box(v, box, std::uint8_t{0});
  }
  ++cov.carves;

  IslandMap ref_map;
  const std::vector<Island> ref = reference_detached(v, anchor, ref_map);
  const DetachStats stats = find_detached_islands(v, dirty, anchor, local, per_turn);
  EXPECT_LE(stats.visited, static_cast<std::uint64_t>(d.x) * d.y * d.z);
  ASSERT_EQ(local.islands.size(), ref.size()) << "dims " << d.x << "x" << d.y << "x" << d.z
                                              << (anchor ? " wall" : " prop");
  for (std::size_t k = 0; k < ref.size(); ++k) {
    const Island& a = local.islands[k];
    const Island& b = ref[k];
    EXPECT_EQ(a.voxels, b.voxels);
    EXPECT_EQ(a.bounds, b.bounds);
    EXPECT_FALSE(a.anchored);
    std::uint64_t same = 0;
    for (int z = 0; z < d.z; ++z)
      for (int y = 0; y < d.y; ++y)
        for (int x = 0; x < d.x; ++x) {
          const std::size_t i = v.index(x, y, z);
          const bool in_ref = ref_map.labels[i] == b.label;
          const bool in_local = b.bounds.contains({x, y, z}) && local.labels[i] == a.label;
          ASSERT_EQ(in_ref, in_local) << "voxel " << x << "," << y << "," << z;
          same += in_ref;
        }
    EXPECT_EQ(same, b.voxels);
  }
  if (!ref.empty()) ++cov.with_detached;
  cov.islands += static_cast<int>(ref.size());
  for (const Island& island : local.islands) (void)erase_island(v, local, island);
}

glm::ivec3 random_dims(Rng& rng, glm::ivec3 lo, glm::ivec3 hi) {
  return {static_cast<int>(rng.uniform_int(lo.x, hi.x)), static_cast<int>(rng.uniform_int(lo.y, hi.y)),
          static_cast<int>(rng.uniform_int(lo.z, hi.z))};
}

void pit(voxel::Volume8& v, Rng& rng, int craters) {
  const glm::ivec3 d = v.dims();
  for (int i = 0; i < craters; ++i)
    (void)voxel::carve_sphere(v,
                              glm::vec3(rng.uniform(0.0f, static_cast<float>(d.x)),
                                        rng.uniform(0.0f, static_cast<float>(d.y)),
                                        rng.uniform(0.0f, static_cast<float>(d.z))),
                              rng.uniform(0.5f, 2.5f));
}

TEST(LocalIslands, MatchWholeObjectPassOnRandomWallsAndProps) {
  Rng rng(20240611);
  IslandMap local;  // one map for every object and size: labels carry over between passes
  Coverage walls, props;
  const int per_turn_choices[] = {1, 3, 16, 64, 100000};
  struct Object {
    voxel::MaterialVolume m;
    std::optional<voxel::DirtyBox> anchor;
    int per_turn = 64;
  };
  // Objects live in pairs, a wall and a prop hit in turn, with newcomers' whole-object passes
  // (add_voxel_body) on the shared map in between, as in a game.
  for (int pair = 0; pair < 150; ++pair) {
    Object objects[2];
    for (int k = 0; k < 2; ++k) {
      const bool wall = k == 0;
      Object& o = objects[k];
      o.m = wall ? solid_volume(random_dims(rng, {6, 6, 1}, {40, 30, 6}))
                 : solid_volume(random_dims(rng, {3, 3, 3}, {20, 20, 20}));
      voxel::Volume8& v = o.m.indices;
      const glm::ivec3 d = v.dims();
      pit(v, rng, static_cast<int>(rng.uniform_int(0, 10)));
      if (wall) {
        o.anchor = voxel::DirtyBox{glm::ivec3(0), glm::ivec3(d.x, 1, d.z)};  // the ground
        if (pair % 3 == 1) o.anchor = voxel::DirtyBox{glm::ivec3(0), glm::ivec3(2, d.y, d.z)};  // a side
        if (pair % 3 == 2)  // a beam at the top
          o.anchor = voxel::DirtyBox{glm::ivec3(d.x / 3, d.y - 2, 0), glm::ivec3(d.x / 2 + 1, d.y, d.z)};
      }
      settle(v, o.anchor);
      find_islands(v, o.anchor ? *o.anchor : voxel::DirtyBox{}, local);  // its creation
      o.per_turn = per_turn_choices[rng.uniform_int(0, 4)];
    }
    for (int c = 0; c < 12; ++c) {
      for (int k = 0; k < 2; ++k) {
        Object& o = objects[k];
        carve_and_compare(o.m.indices, o.anchor, rng, local, k == 0 ? walls : props, o.per_turn);
        if (::testing::Test::HasFatalFailure()) return;
        if (rng.uniform(0.0f, 1.0f) < 0.3f) {  // a newcomer, usually smaller
          voxel::MaterialVolume newcomer = solid_volume(random_dims(rng, {1, 1, 1}, {12, 12, 12}));
          pit(newcomer.indices, rng, 3);
          find_islands(newcomer.indices, {}, local);
        }
      }
    }
  }
  std::printf("[ figure   ] walls: %d carves, %d detached something (%d islands); props: %d, %d (%d)\n",
              walls.carves, walls.with_detached, walls.islands, props.carves, props.with_detached,
              props.islands);
  // The random carves must actually break things, or the comparison proves little.
  EXPECT_GT(walls.with_detached, walls.carves / 10);
  EXPECT_GT(props.with_detached, props.carves / 10);
}

TEST(LocalIslands, LabelCounterWrapsByClearingOnce) {
  Rng rng(7);
  IslandMap local;
  Coverage cov;
  voxel::MaterialVolume m = solid_volume({16, 12, 4});
  const std::optional<voxel::DirtyBox> anchor = voxel::DirtyBox{glm::ivec3(0), glm::ivec3(16, 1, 4)};
  local.labels.assign(16 * 12 * 4, 0xFFFFFE00u - 1);  // stale labels just under the counter
  local.next_label = 0xFFFFFE00u;
  for (int c = 0; c < 20; ++c) {
    carve_and_compare(m.indices, anchor, rng, local, cov, 8);
    if (::testing::Test::HasFatalFailure()) return;
  }
  EXPECT_LT(local.next_label, 0xFFFFFE00u);  // it wrapped
}

TEST(LocalIslands, EqualHalvesOfAPropKeepTheFirstLikeTheReference) {
  voxel::MaterialVolume m = solid_volume({11, 4, 4});
  const voxel::DirtyBox cut = voxel::set_box(m.indices, {{5, 0, 0}, {6, 4, 4}}, std::uint8_t{0});
  IslandMap local;
  const DetachStats stats = find_detached_islands(m.indices, cut, std::nullopt, local);
  ASSERT_EQ(local.islands.size(), 1u);
  EXPECT_EQ(local.islands[0].bounds, (voxel::DirtyBox{{6, 0, 0}, {11, 4, 4}}));  // the x < 5 half stays
  EXPECT_EQ(stats.groups, 2u);
}

TEST(LocalIslands, SmallCraterInALargeWallVisitsLittle) {
  voxel::MaterialVolume m = solid_volume({128, 64, 8});
  const std::optional<voxel::DirtyBox> anchor = voxel::DirtyBox{glm::ivec3(0), glm::ivec3(128, 1, 8)};
  IslandMap local;
  const voxel::DirtyBox dirty = voxel::carve_sphere(m.indices, glm::vec3(100.0f, 60.0f, 4.0f), 3.0f);
  const DetachStats stats = find_detached_islands(m.indices, dirty, anchor, local);
  EXPECT_TRUE(local.islands.empty());
  EXPECT_LT(stats.visited, 128u * 64u * 8u / 20u);  // well under the whole wall
  std::printf("[ figure   ] crater in 128x64x8 wall: %llu seeds, %llu groups, %llu voxels visited\n",
              static_cast<unsigned long long>(stats.seeds), static_cast<unsigned long long>(stats.groups),
              static_cast<unsigned long long>(stats.visited));
}

// The same damage sequence in a world with the local pass and incremental shapes and in one
// with the whole-object reference: the same pieces, voxel for voxel, and the same shapes; every
// prop's mass and centre of mass equal to its voxel sums.
TEST(LocalFracture, SameResultAsWholeObjectPassAndShapesMatchVoxelSums) {
  int pieces_of[2] = {0, 0};  // props, walls
  for (const std::uint64_t seed : {11u, 12u, 13u, 14u})
  for (const bool wall : {true, false}) {
    Rng rng(seed * 2 + (wall ? 1 : 0));
    WorldSettings local_settings, ref_settings;
    ref_settings.local_fracture = false;
    PhysicsWorld local(local_settings), ref(ref_settings);
    const glm::ivec3 dims = wall ? glm::ivec3(48, 40, 6) : glm::ivec3(40, 36, 20);
    voxel::MaterialVolume m = solid_volume(dims);
    pit(m.indices, rng, 8);
    settle(m.indices, wall ? std::optional(voxel::DirtyBox{glm::ivec3(0), glm::ivec3(dims.x, 1, dims.z)})
                           : std::nullopt);
    VoxelBodyDesc d;
    d.volume = m;
    d.voxel_size = 0.05f;
    d.density = 1500.0f;
    d.is_static = wall;
    auto a = local.add_voxel_body(d);
    auto b = ref.add_voxel_body(std::move(d));
    ASSERT_TRUE(a.ok() && b.ok());
    int pieces = 0;
    for (int hit = 0; hit < 30 && local.alive(a.value()); ++hit) {
      const glm::dvec3 at = glm::dvec3(rng.uniform(0.0f, static_cast<float>(dims.x)),
                                       rng.uniform(0.0f, static_cast<float>(dims.y)),
                                       rng.uniform(0.0f, static_cast<float>(dims.z))) * 0.05;
      const float radius = rng.uniform(0.1f, 0.8f);
      const FractureReport ra = local.apply_damage({a.value(), local.volume_corner(a.value()) + at, radius, glm::vec3(0.0f)});
      const FractureReport rb = ref.apply_damage({b.value(), ref.volume_corner(b.value()) + at, radius, glm::vec3(0.0f)});
      ASSERT_EQ(ra.voxels_removed, rb.voxels_removed);
      ASSERT_EQ(ra.new_bodies.size(), rb.new_bodies.size()) << "hit " << hit;
      ASSERT_EQ(ra.debris_voxels, rb.debris_voxels);
      ASSERT_EQ(ra.target_destroyed, rb.target_destroyed);
      pieces += static_cast<int>(ra.new_bodies.size());
      std::vector<std::pair<BodyHandle, BodyHandle>> pairs;
      for (std::size_t k = 0; k < ra.new_bodies.size(); ++k) pairs.emplace_back(ra.new_bodies[k], rb.new_bodies[k]);
      if (!ra.target_destroyed) pairs.emplace_back(a.value(), b.value());
      for (const auto& [pa, pb] : pairs) {
        const voxel::MaterialVolume* va = local.volume(pa);
        const voxel::MaterialVolume* vb = ref.volume(pb);
        ASSERT_TRUE(va && vb);
        ASSERT_EQ(va->indices.dims(), vb->indices.dims());
        ASSERT_TRUE(std::equal(va->indices.data().begin(), va->indices.data().end(), vb->indices.data().begin()));
        EXPECT_EQ(local.shape_box_count(pa), ref.shape_box_count(pb));
        if (pa == a.value() && wall) continue;
        const MassProperties sums = mass_from_voxels(va->indices, 0.05, 1500.0);
        const BodyState s = local.state(pa);
        EXPECT_NEAR(s.mass, sums.mass, 1e-6 * sums.mass);
        // No step has run: every volume is still axis-aligned (the body frame is the principal one).
        const glm::dvec3 com = local.volume_corner(pa) + sums.centre;
        EXPECT_LT(glm::length(com - s.position), 1e-4 * 0.05 * glm::length(glm::dvec3(va->indices.dims())))
            << "hit " << hit << (pa == a.value() ? " target" : " piece") << " voxels " << sums.voxels;
        const BodyState sr = ref.state(pb);
        const glm::dvec3 com_r = ref.volume_corner(pb) + sums.centre;
        EXPECT_LT(glm::length(com_r - sr.position), 1e-4 * 0.05 * glm::length(glm::dvec3(va->indices.dims()))) << "ref";
      }
    }
    pieces_of[wall ? 1 : 0] += pieces;
  }
  std::printf("[ figure   ] %d wall pieces and %d prop pieces broke off, the same in both worlds\n",
              pieces_of[1], pieces_of[0]);
  EXPECT_GT(pieces_of[1], 3);
  EXPECT_GT(pieces_of[0], 3);
}

}  // namespace
}  // namespace rubble::test
