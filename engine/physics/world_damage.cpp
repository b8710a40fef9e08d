// Voxel bodies: creation from a volume, shape rebuilds, and damage that carves the volume and
// breaks off islands into new bodies.

#include <algorithm>
#include <optional>

#include "rubble/core/clock.hpp"
#include "rubble/core/profile.hpp"
#include "rubble/voxel/edits.hpp"
#include "world_impl.hpp"

namespace rubble::physics {
namespace {

btTransform translation(const btVector3& v) {
  btTransform t;
  t.setIdentity();
  t.setOrigin(v);
  return t;
}

std::uint64_t count_solid(const voxel::Volume8& v, const voxel::DirtyBox& box_in) {
  const voxel::DirtyBox b = box_in.clamped(v.dims());
  std::uint64_t n = 0;
  const auto data = v.data();
  for (int z = b.min.z; z < b.max.z; ++z)
    for (int y = b.min.y; y < b.max.y; ++y)
      for (int x = b.min.x; x < b.max.x; ++x) n += data[v.index(x, y, z)] != 0;
  return n;
}

// Cuts a volume of `dims` into chunks of c^3 voxels (the last ones cut to the volume): the
// regions of a wall's static compounds and of a prop's cached boxes.
template <class Chunk>
void init_chunks(std::vector<Chunk>& chunks, glm::ivec3 dims, int c_in) {
  const int c = std::max(1, c_in);
  chunks.clear();
  for (int z = 0; z < dims.z; z += c)
    for (int y = 0; y < dims.y; y += c)
      for (int x = 0; x < dims.x; x += c) {
        Chunk chunk;
        chunk.region = voxel::DirtyBox{glm::ivec3(x, y, z), glm::ivec3(x, y, z) + c}.clamped(dims);
        chunks.push_back(std::move(chunk));
      }
}

bool overlaps(const voxel::DirtyBox& a, const voxel::DirtyBox& b) {
  return !voxel::DirtyBox{glm::max(a.min, b.min), glm::min(a.max, b.max)}.empty();
}

// Whether the object meets what the local connectivity pass assumes (VoxelData::connected):
// every island anchored (walls), one island (props). Once, when the object is created.
bool check_connected(const voxel::Volume8& v, const voxel::DirtyBox* anchor, IslandMap& map) {
  find_islands(v, anchor ? *anchor : voxel::DirtyBox{}, map);
  if (!anchor) return map.islands.size() <= 1;
  return std::all_of(map.islands.begin(), map.islands.end(), [](const Island& i) { return i.anchored; });
}

// Half the smallest extent of the volume: the sphere that stands in for a fast compound.
float proxy_radius_of(const voxel::Volume8& v, float voxel_size) {
  const glm::ivec3 d = v.dims();
  return 0.5f * voxel_size * static_cast<float>(std::min({d.x, d.y, d.z}));
}

}  // namespace

// Fills `body` (slot already allocated) as a dynamic voxel prop placed so that its volume maps
// to Bullet coordinates through `volume_to_world`.
static void make_dynamic_voxel(PhysicsWorld::Impl& w, std::uint32_t slot,
                               std::unique_ptr<VoxelData> data, const MassProperties& mass,
                               const btTransform& volume_to_world, const btVector3& lin,
                               const btVector3& ang) {
  Body& body = w.bodies[slot];
  const PrincipalFrame frame = principal_frame(mass);
  data->volume_from_body = frame.volume_from_body;
  data->compound = w.compound_from_chunks(*data, frame.volume_from_body);
  body.proxy_radius = proxy_radius_of(data->volume.indices, data->voxel_size);
  const btScalar m = static_cast<btScalar>(mass.mass);
  btRigidBody::btRigidBodyConstructionInfo info(m, nullptr, data->compound.shape.get(),
                                                frame.principal_inertia);
  info.m_startWorldTransform = volume_to_world * frame.volume_from_body;
  info.m_friction = w.settings.default_friction;
  body.rigid = std::make_unique<btRigidBody>(info);
  body.rigid->setLinearVelocity(lin);
  body.rigid->setAngularVelocity(ang);
  body.mass = mass.mass;
  body.voxels = std::move(data);
  w.add_rigid(body, slot, kGroupDefault, kMaskAll);
  const auto& vol = body.voxels->volume.indices;
  w.volume_events.push_back({VolumeEvent::Kind::Created, w.handle_of(slot),
                             {glm::ivec3(0), vol.dims()}, vol.version()});
}

Result<BodyHandle> PhysicsWorld::add_voxel_body(VoxelBodyDesc desc) {
  Impl& w = *impl_;
  const std::string name = desc.volume.name.empty() ? "voxel object" : desc.volume.name;
  if (!(desc.voxel_size > 0.0f) || !(desc.density > 0.0f))
    return make_error(name, ": voxel size and density must be positive (got ", desc.voxel_size,
                      " m, ", desc.density, " kg/m^3)");
  const voxel::DirtyBox whole{glm::ivec3(0), desc.volume.indices.dims()};
  const std::uint64_t solid = count_solid(desc.volume.indices, whole);
  if (solid == 0) return make_error(name, ": the volume holds no solid voxels");

  auto data = std::make_unique<VoxelData>();
  data->volume = std::move(desc.volume);
  data->voxel_size = desc.voxel_size;
  data->density = desc.density;
  data->solid_voxels = solid;
  const btTransform volume_to_world(bt(desc.orientation), w.to_bullet(desc.position));

  if (!desc.is_static) {
    init_chunks(data->prop_chunks, data->volume.indices.dims(), w.settings.prop_chunk_voxels);
    const MassProperties mass = w.remerge_prop_chunks(*data, whole).finish();
    if (auto ok = w.check_mass(mass.mass); !ok) return make_error(name, ": ", ok.error().message);
    data->connected = check_connected(data->volume.indices, nullptr, w.islands);
    w.note_mass(mass.mass);
    const BodyHandle h = w.allocate(BodyKind::VoxelProp);
    make_dynamic_voxel(w, h.index, std::move(data), mass, volume_to_world,
                       bt(desc.linear_velocity), bt(desc.angular_velocity));
    return h;
  }

  const BodyHandle h = w.allocate(BodyKind::VoxelWall);
  Body& body = w.bodies[h.index];
  const glm::ivec3 dims = data->volume.indices.dims();
  data->anchor = desc.anchor.empty() ? voxel::DirtyBox{glm::ivec3(0), glm::ivec3(dims.x, 1, dims.z)}
                                     : desc.anchor;
  data->connected = check_connected(data->volume.indices, &data->anchor, w.islands);
  data->volume_from_body.setIdentity();
  data->wall_transform = volume_to_world;
  init_chunks(data->chunks, dims, w.settings.static_chunk_voxels);
  body.voxels = std::move(data);
  body.mass = 0.0;
  w.rebuild_wall_chunks(*body.voxels, h.index, {glm::ivec3(0), dims});
  w.volume_events.push_back({VolumeEvent::Kind::Created, h, {glm::ivec3(0), dims},
                             body.voxels->volume.indices.version()});
  return h;
}

void PhysicsWorld::Impl::rebuild_wall_chunks(VoxelData& data, std::uint32_t slot,
                                             const voxel::DirtyBox& dirty) {
  for (StaticChunk& chunk : data.chunks) {
    if (!overlaps(chunk.region, dirty)) continue;
    if (chunk.object && chunk.object->isInWorld()) world.removeRigidBody(chunk.object.get());
    chunk.object.reset();
    boxes_scratch.clear();
    merge_voxel_boxes(data.volume.indices, chunk.region, boxes_scratch, merge_scratch);
    btTransform identity;
    identity.setIdentity();
    chunk.compound = build_voxel_compound(boxes_scratch, data.voxel_size, identity,
                                          settings.box_margin);
    if (boxes_scratch.empty()) continue;
    btRigidBody::btRigidBodyConstructionInfo info(0, nullptr, chunk.compound.shape.get());
    info.m_startWorldTransform = data.wall_transform;
    info.m_friction = settings.default_friction;
    chunk.object = std::make_unique<btRigidBody>(info);
    chunk.object->setUserIndex(static_cast<int>(slot));
    world.addRigidBody(chunk.object.get(), kGroupStatic, kMaskAll ^ kGroupStatic);
  }
}

MassSums PhysicsWorld::Impl::remerge_prop_chunks(VoxelData& data, const voxel::DirtyBox& dirty) {
  MassSums total;
  for (PropChunk& chunk : data.prop_chunks) {
    if (overlaps(chunk.region, dirty)) {
      chunk.boxes.clear();
      merge_voxel_boxes(data.volume.indices, chunk.region, chunk.boxes, merge_scratch);
      chunk.sums = {};
      for (const VoxelBox& b : chunk.boxes) chunk.sums.add_box(b, data.voxel_size, data.density);
      chunk.touched = true;
    }
    total += chunk.sums;
  }
  return total;
}

VoxelCompound PhysicsWorld::Impl::compound_from_chunks(VoxelData& data,
                                                       const btTransform& volume_from_body) const {
  std::size_t n = 0;
  for (const PropChunk& chunk : data.prop_chunks) n += chunk.boxes.size();
  VoxelCompound out;
  // Every child moves with the centre of mass, so the compound and its AABB tree are built
  // anew; only the Bullet boxes of untouched chunks are kept. The dynamic tree pays off only
  // with many children.
  out.shape = std::make_unique<btCompoundShape>(n > 8, static_cast<int>(n));
  out.boxes.reserve(n);
  const btTransform body_from_volume = volume_from_body.inverse();
  for (PropChunk& chunk : data.prop_chunks) {
    const std::size_t first = out.boxes.size();
    for (std::size_t k = 0; k < chunk.boxes.size(); ++k) {
      const VoxelBox& b = chunk.boxes[k];
      std::unique_ptr<btBoxShape> box =
          chunk.touched ? make_box_shape(b, data.voxel_size, settings.box_margin)
                        : std::move(data.compound.boxes[chunk.first_shape + k]);
      out.shape->addChildShape(body_from_volume * box_in_volume(b, data.voxel_size), box.get());
      out.boxes.push_back(std::move(box));
    }
    chunk.first_shape = first;
    chunk.touched = false;
  }
  out.shape->recalculateLocalAabb();
  return out;
}

void PhysicsWorld::Impl::rebuild_dynamic_shape(std::uint32_t slot, const btTransform& vol_to_world,
                                               const voxel::DirtyBox& dirty) {
  Body& body = bodies[slot];
  VoxelData& data = *body.voxels;
  const voxel::DirtyBox region =
      settings.local_fracture ? dirty : voxel::DirtyBox{glm::ivec3(0), data.volume.indices.dims()};
  const MassSums sums = remerge_prop_chunks(data, region);
  if (sums.voxels == 0) {
    release(slot);
    return;
  }
  const MassProperties mass = sums.finish();
  const PrincipalFrame frame = principal_frame(mass);
  VoxelCompound compound = compound_from_chunks(data, frame.volume_from_body);
  btRigidBody& r = *body.rigid;
  const btVector3 old_com = r.getWorldTransform().getOrigin();
  const btVector3 v = r.getLinearVelocity(), om = r.getAngularVelocity();
  const btTransform t = vol_to_world * frame.volume_from_body;
  const bool in_world = r.isInWorld();
  if (in_world) world.removeRigidBody(&r);
  r.setCollisionShape(compound.shape.get());
  r.setMassProps(static_cast<btScalar>(mass.mass), frame.principal_inertia);
  r.setWorldTransform(t);
  r.setInterpolationWorldTransform(t);
  r.updateInertiaTensor();
  // The same rigid motion, seen from the new centre of mass.
  r.setLinearVelocity(v + om.cross(t.getOrigin() - old_com));
  r.setInterpolationLinearVelocity(r.getLinearVelocity());
  data.compound = std::move(compound);
  data.volume_from_body = frame.volume_from_body;
  body.mass = mass.mass;
  body.last_good = t;
  if (in_world) world.addRigidBody(&r, kGroupDefault, kMaskAll);
  r.activate(true);
}

BodyHandle PhysicsWorld::Impl::spawn_piece(voxel::MaterialVolume piece, const VoxelData& parent,
                                           const btTransform& parent_volume_to_world,
                                           const Island& island, const btVector3& lin_vel,
                                           const btVector3& ang_vel, const btVector3& parent_com) {
  auto data = std::make_unique<VoxelData>();
  data->volume = std::move(piece);
  data->voxel_size = parent.voxel_size;
  data->density = parent.density;
  data->solid_voxels = island.voxels;
  data->connected = true;  // one island by construction
  init_chunks(data->prop_chunks, data->volume.indices.dims(), settings.prop_chunk_voxels);
  const MassProperties mass =
      remerge_prop_chunks(*data, {glm::ivec3(0), data->volume.indices.dims()}).finish();
  const glm::vec3 corner = glm::vec3(island.bounds.min) * parent.voxel_size;
  const btTransform vol_to_world = parent_volume_to_world * translation(bt(corner));
  const btVector3 com = vol_to_world(btVector3(static_cast<btScalar>(mass.centre.x),
                                               static_cast<btScalar>(mass.centre.y),
                                               static_cast<btScalar>(mass.centre.z)));
  const BodyHandle h = allocate(BodyKind::VoxelProp);
  make_dynamic_voxel(*this, h.index, std::move(data), mass, vol_to_world,
                     lin_vel + ang_vel.cross(com - parent_com), ang_vel);
  return h;
}

// Where a debris island was and how fast that point of the object moved (before it is erased).
DebrisPiece debris_piece(const PhysicsWorld::Impl& w, const VoxelData& data, const btTransform& vol_to_world,
                         const Island& island, const btVector3& lin, const btVector3& ang, const btVector3& com) {
  const glm::vec3 mid = (glm::vec3(island.bounds.min) + glm::vec3(island.bounds.max)) * (0.5f * data.voxel_size);
  const btVector3 at = vol_to_world(btVector3(mid.x, mid.y, mid.z));
  const btVector3 v = lin + ang.cross(at - com);
  DebrisPiece d;
  d.position = w.to_world(at);
  d.velocity = glm::vec3(v.x(), v.y(), v.z());
  d.voxels = island.voxels;
  // The colour of the first of its voxels in its box (the island's label marks it).
  const voxel::Volume8& v8 = data.volume.indices;
  for (int z = island.bounds.min.z; z < island.bounds.max.z && d.colour == 0; ++z)
    for (int y = island.bounds.min.y; y < island.bounds.max.y && d.colour == 0; ++y)
      for (int x = island.bounds.min.x; x < island.bounds.max.x; ++x) {
        const std::uint8_t i = v8.get(x, y, z);
        if (i == 0 || w.islands.labels[v8.index(x, y, z)] != island.label) continue;
        const voxel::Rgba8 c = data.volume.palette.colours[i];
        d.colour = std::uint32_t(c.r) | std::uint32_t(c.g) << 8 | std::uint32_t(c.b) << 16 | 0xff000000u;
        break;
      }
  return d;
}

FractureReport PhysicsWorld::apply_damage(const DamageEvent& event) {
  RUBBLE_PROFILE_SCOPE("physics.damage");
  Impl& w = *impl_;
  FractureReport report;
  Body* body = w.get(event.target);
  if (!body || body->frozen) return report;
  if (!body->voxels) {
    apply_impulse(event.target, event.impulse, event.point);
    return report;
  }
  const std::uint32_t slot = event.target.index;
  const bool is_static = body->kind == BodyKind::VoxelWall;
  VoxelData& data = *body->voxels;  // owned through a unique_ptr: stable while bodies grows
  const btTransform vol_to_world = w.volume_to_world(*body);
  const float vs = data.voxel_size;

  // Carve.
  std::int64_t t0 = now_ns();
  const btVector3 p = vol_to_world.invXform(w.to_bullet(event.point)) / vs;
  const glm::vec3 centre(p.x(), p.y(), p.z());
  const float r = event.radius / vs;
  const voxel::DirtyBox sphere_box{glm::ivec3(glm::floor(centre - r - 1.0f)),
                                   glm::ivec3(glm::ceil(centre + r + 1.0f))};
  const std::uint64_t before = count_solid(data.volume.indices, sphere_box);
  voxel::DirtyBox dirty = voxel::carve_sphere(data.volume.indices, centre, r);
  report.voxels_removed = before - count_solid(data.volume.indices, sphere_box);
  report.carve_ms = ns_to_ms(now_ns() - t0);
  if (dirty.empty()) {
    apply_impulse(event.target, event.impulse, event.point);
    return report;
  }

  // Connectivity: what breaks off. Local to the carve where the object was whole before it
  // (VoxelData::connected), else over the whole object.
  t0 = now_ns();
  {
    RUBBLE_PROFILE_SCOPE("physics.connectivity");
    if (w.settings.local_fracture && data.connected) {
      (void)find_detached_islands(data.volume.indices, dirty,
                                  is_static ? std::optional(data.anchor) : std::nullopt, w.islands);
    } else {
      find_islands(data.volume.indices, is_static ? data.anchor : voxel::DirtyBox{}, w.islands);
      std::vector<Island>& all = w.islands.islands;
      std::size_t keep = all.size();  // dynamic: the largest island stays the body
      if (!is_static)
        for (std::size_t i = 0; i < all.size(); ++i)
          if (keep == all.size() || all[i].voxels > all[keep].voxels) keep = i;
      std::size_t n = 0;
      for (std::size_t i = 0; i < all.size(); ++i)
        if (!(is_static ? all[i].anchored : i == keep)) all[n++] = all[i];
      all.resize(n);
    }
  }
  report.connectivity_ms = ns_to_ms(now_ns() - t0);

  // Everything in w.islands now breaks off; the rest stays the body.
  t0 = now_ns();
  btVector3 lin(0, 0, 0), ang(0, 0, 0), com = vol_to_world.getOrigin();
  if (!is_static) {
    lin = body->rigid->getLinearVelocity();
    ang = body->rigid->getAngularVelocity();
    com = body->rigid->getWorldTransform().getOrigin();
  }
  data.solid_voxels -= std::min(data.solid_voxels, report.voxels_removed);
  {
    RUBBLE_PROFILE_SCOPE("physics.shape_rebuild");
    for (const Island& island : w.islands.islands) {
      if (island.voxels < static_cast<std::uint64_t>(std::max(0, w.settings.min_island_voxels))) {
        ++report.debris_islands;
        report.debris_voxels += island.voxels;
        report.debris.push_back(debris_piece(w, data, vol_to_world, island, lin, ang, com));
      } else {
        voxel::MaterialVolume piece = crop_island(data.volume, w.islands, island);
        report.new_bodies.push_back(
            w.spawn_piece(std::move(piece), data, vol_to_world, island, lin, ang, com));
      }
      dirty = dirty.merged(erase_island(data.volume.indices, w.islands, island));
      data.solid_voxels -= std::min(data.solid_voxels, island.voxels);
    }
    data.connected = true;  // what stays is whole again
    w.counters.debris_islands += report.debris_islands;
    w.counters.debris_voxels += report.debris_voxels;
    if (data.solid_voxels == 0) {
      w.release(slot);
      report.target_destroyed = true;
    } else if (is_static) {
      w.rebuild_wall_chunks(data, slot, dirty);
    } else {
      w.rebuild_dynamic_shape(slot, vol_to_world, dirty);
    }
  }
  report.shape_rebuild_ms = ns_to_ms(now_ns() - t0);
  if (!report.target_destroyed) {
    w.volume_events.push_back(
        {VolumeEvent::Kind::Edited, event.target, dirty, data.volume.indices.version()});
    apply_impulse(event.target, event.impulse, event.point);
  }
  return report;
}

}  // namespace rubble::physics
