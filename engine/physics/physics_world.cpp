// PhysicsWorld: construction, bodies and queries. Stepping lives in world_step.cpp, fracture in
// world_damage.cpp.

#include <algorithm>
#include <cmath>

#include "world_impl.hpp"

namespace rubble::physics {

PhysicsWorld::Impl::Impl(const WorldSettings& s) : settings(s) {
  RUBBLE_ASSERT(s.substeps >= 1 && s.solver_iterations >= 1 && s.step_seconds > 0.0,
                "WorldSettings: substeps, solver_iterations and step_seconds must be positive");
  world.setGravity(bt(s.gravity));
  world.getSolverInfo().m_numIterations = s.solver_iterations;
  if (s.randomize_solver_order) world.getSolverInfo().m_solverMode |= SOLVER_RANDMIZE_ORDER;
  world.getSolverInfo().m_splitImpulse = s.split_impulse ? 1 : 0;
  // Bullet's CCD clamp is a time-of-impact stop; allow it only the margin-sized overlap.
  world.getDispatchInfo().m_allowedCcdPenetration = 0.001f;
}

PhysicsWorld::Impl::~Impl() {
  // Bodies out of the world before the world goes (members die in reverse order).
  for (auto& body : bodies) {
    if (body.rigid && body.rigid->isInWorld()) world.removeRigidBody(body.rigid.get());
    if (body.voxels)
      for (auto& chunk : body.voxels->chunks)
        if (chunk.object && chunk.object->isInWorld()) world.removeRigidBody(chunk.object.get());
  }
  for (auto& g : ground_objects) world.removeRigidBody(g.get());
}

BodyHandle PhysicsWorld::Impl::allocate(BodyKind kind) {
  std::uint32_t slot;
  if (!free_slots.empty()) {
    slot = free_slots.back();
    free_slots.pop_back();
  } else {
    slot = static_cast<std::uint32_t>(bodies.size());
    bodies.emplace_back();
  }
  Body& b = bodies[slot];
  b.alive = true;
  b.frozen = false;
  b.kind = kind;
  ++living;
  return {slot, b.generation};
}


Body* PhysicsWorld::Impl::get(BodyHandle h) {
  if (h.index >= bodies.size()) return nullptr;
  Body& b = bodies[h.index];
  return b.alive && b.generation == h.generation ? &b : nullptr;
}
const Body* PhysicsWorld::Impl::get(BodyHandle h) const {
  return const_cast<Impl*>(this)->get(h);
}

void PhysicsWorld::Impl::release(std::uint32_t slot) {
  Body& b = bodies[slot];
  if (b.rigid && b.rigid->isInWorld()) world.removeRigidBody(b.rigid.get());
  if (b.voxels) {
    for (auto& chunk : b.voxels->chunks)
      if (chunk.object && chunk.object->isInWorld()) world.removeRigidBody(chunk.object.get());
    volume_events.push_back({VolumeEvent::Kind::Destroyed, handle_of(slot), {}, 0});
  }
  b.rigid.reset();
  b.shape.reset();
  b.voxels.reset();
  b.alive = false;
  b.frozen = false;
  ++b.generation;  // every old handle to this slot is now dead
  free_slots.push_back(slot);
  --living;
}

void PhysicsWorld::Impl::add_rigid(Body& body, std::uint32_t slot, int group, int mask) {
  btRigidBody& r = *body.rigid;
  r.setUserIndex(static_cast<int>(slot));
  r.setSleepingThresholds(settings.linear_sleep_threshold, settings.angular_sleep_threshold);
  r.setDamping(settings.linear_damping, settings.angular_damping);
  if (!settings.sleeping && body.mass > 0.0) r.setActivationState(DISABLE_DEACTIVATION);
  world.addRigidBody(&r, group, mask);
  body.last_good = r.getWorldTransform();
  body.substep_start = r.getWorldTransform().getOrigin();
}

Result<void> PhysicsWorld::Impl::check_mass(double mass) const {
  if (!(mass > 0.0) || !std::isfinite(mass))
    return make_error("a dynamic body needs a positive finite mass (got ", mass, " kg)");
  if (max_dynamic_mass <= 0.0) return success();
  const double lo = std::min(min_dynamic_mass, mass), hi = std::max(max_dynamic_mass, mass);
  if (hi / lo > settings.max_mass_ratio)
    return make_error("mass ratio ", hi / lo, ":1 between dynamic bodies (", lo, " kg and ", hi,
                      " kg) is above the supported ", settings.max_mass_ratio,
                      ":1; split the heavy object or make the light one denser");
  return success();
}

void PhysicsWorld::Impl::note_mass(double mass) {
  if (max_dynamic_mass <= 0.0) {
    min_dynamic_mass = max_dynamic_mass = mass;
  } else {
    min_dynamic_mass = std::min(min_dynamic_mass, mass);
    max_dynamic_mass = std::max(max_dynamic_mass, mass);
  }
}

btVector3 PhysicsWorld::Impl::to_bullet(glm::dvec3 p) const {
  const glm::dvec3 local = p - origin;
  return {static_cast<btScalar>(local.x), static_cast<btScalar>(local.y),
          static_cast<btScalar>(local.z)};
}
glm::dvec3 PhysicsWorld::Impl::to_world(const btVector3& v) const {
  return origin + glm::dvec3(v.x(), v.y(), v.z());
}

btTransform PhysicsWorld::Impl::volume_to_world(const Body& body) const {
  const VoxelData& d = *body.voxels;
  if (body.kind == BodyKind::VoxelWall) return d.wall_transform;
  const btTransform& t = body.frozen ? body.last_good : body.rigid->getWorldTransform();
  return t * d.volume_from_body.inverse();
}

// ---------------------------------------------------------------------------------------------

PhysicsWorld::PhysicsWorld(const WorldSettings& settings) : impl_(std::make_unique<Impl>(settings)) {}
PhysicsWorld::~PhysicsWorld() = default;

const WorldSettings& PhysicsWorld::settings() const { return impl_->settings; }

void PhysicsWorld::add_ground_plane(double height) {
  Impl& w = *impl_;
  auto shape = std::make_unique<btStaticPlaneShape>(btVector3(0, 1, 0), btScalar(0));
  btTransform t;
  t.setIdentity();
  // Only y is offset: a plane is the same at every x and z, and keeping its frame at x = z = 0
  // keeps the contact maths near the local origin (see rebase()).
  t.setOrigin(btVector3(0, static_cast<btScalar>(height - w.origin.y), 0));
  w.add_ground_object(shape.get(), t);
  w.ground_shapes.push_back(std::move(shape));
}

void PhysicsWorld::Impl::add_ground_object(btCollisionShape* shape, const btTransform& t) {
  btRigidBody::btRigidBodyConstructionInfo info(0, nullptr, shape);
  info.m_startWorldTransform = t;
  info.m_friction = settings.default_friction;
  auto object = std::make_unique<btRigidBody>(info);
  object->setUserIndex(-1);  // not a body: hits on it are the ground's
  world.addRigidBody(object.get(), kGroupStatic, kMaskAll ^ kGroupStatic);
  ground_objects.push_back(std::move(object));
}

Result<void> PhysicsWorld::add_scenery(const voxel::Volume8& volume, float voxel_size, glm::dvec3 corner,
                                       glm::dquat orientation) {
  Impl& w = *impl_;
  if (!(voxel_size > 0.0f)) return make_error("scenery: voxel size must be positive (got ", voxel_size, " m)");
  w.boxes_scratch.clear();
  merge_voxel_boxes(volume, {glm::ivec3(0), volume.dims()}, w.boxes_scratch, w.merge_scratch);
  if (w.boxes_scratch.empty()) return make_error("scenery: the volume holds no solid voxels");
  btTransform identity;
  identity.setIdentity();
  VoxelCompound compound = build_voxel_compound(w.boxes_scratch, voxel_size, identity, w.settings.box_margin);
  w.add_ground_object(compound.shape.get(), btTransform(bt(orientation), w.to_bullet(corner)));
  w.scenery_shapes.push_back(std::move(compound));
  return success();
}

BodyHandle PhysicsWorld::add_box(const BoxDesc& desc) {
  Impl& w = *impl_;
  RUBBLE_ASSERT(desc.half_extents.x > 0 && desc.half_extents.y > 0 && desc.half_extents.z > 0,
                "add_box needs positive half extents");
  if (desc.mass > 0.0f) {
    auto ok = w.check_mass(desc.mass);
    RUBBLE_ASSERT(ok.ok(), "add_box: mass outside the supported ratio (check before adding)");
    w.note_mass(desc.mass);
  }
  const BodyHandle h = w.allocate(BodyKind::Box);
  Body& b = w.bodies[h.index];
  auto shape = std::make_unique<btBoxShape>(bt(desc.half_extents));
  const float min_half = std::min({desc.half_extents.x, desc.half_extents.y, desc.half_extents.z});
  shape->setMargin(std::min(0.04f, 0.2f * min_half));
  btVector3 inertia(0, 0, 0);
  if (desc.mass > 0.0f) shape->calculateLocalInertia(desc.mass, inertia);
  btRigidBody::btRigidBodyConstructionInfo info(desc.mass, nullptr, shape.get(), inertia);
  info.m_startWorldTransform = btTransform(bt(desc.orientation), w.to_bullet(desc.position));
  info.m_friction = desc.friction >= 0.0f ? desc.friction : w.settings.default_friction;
  b.rigid = std::make_unique<btRigidBody>(info);
  b.rigid->setLinearVelocity(bt(desc.linear_velocity));
  b.shape = std::move(shape);
  b.mass = desc.mass;
  b.proxy_radius = min_half;
  if (desc.mass > 0.0f)
    w.add_rigid(b, h.index, kGroupDefault, kMaskAll);
  else
    w.add_rigid(b, h.index, kGroupStatic, kMaskAll ^ kGroupStatic);
  return h;
}

BodyHandle PhysicsWorld::add_projectile(const ProjectileDesc& desc) {
  Impl& w = *impl_;
  RUBBLE_ASSERT(desc.radius > 0.0f && desc.mass > 0.0f, "add_projectile needs radius and mass");
  const BodyHandle h = w.allocate(BodyKind::Projectile);
  Body& b = w.bodies[h.index];
  auto shape = std::make_unique<btSphereShape>(desc.radius);
  btVector3 inertia;
  shape->calculateLocalInertia(desc.mass, inertia);
  btRigidBody::btRigidBodyConstructionInfo info(desc.mass, nullptr, shape.get(), inertia);
  info.m_startWorldTransform = btTransform(btQuaternion::getIdentity(), w.to_bullet(desc.position));
  info.m_friction = w.settings.default_friction;
  b.rigid = std::make_unique<btRigidBody>(info);
  b.rigid->setLinearVelocity(bt(desc.linear_velocity));
  // Bullet's CCD: a swept sphere (radius > 0) whenever the body moves more than its radius.
  b.rigid->setCcdMotionThreshold(desc.radius * 0.5f);
  b.rigid->setCcdSweptSphereRadius(desc.radius * 0.9f);
  b.shape = std::move(shape);
  b.mass = desc.mass;
  b.proxy_radius = desc.radius;
  w.add_rigid(b, h.index, kGroupProjectile, kMaskAll ^ kGroupProjectile);
  return h;
}

void PhysicsWorld::remove_body(BodyHandle body) {
  if (impl_->get(body)) impl_->release(body.index);
}

bool PhysicsWorld::alive(BodyHandle body) const { return impl_->get(body) != nullptr; }
std::size_t PhysicsWorld::body_count() const { return impl_->living; }

void PhysicsWorld::living_bodies(std::vector<BodyHandle>& out) const {
  out.clear();
  for (std::uint32_t i = 0; i < impl_->bodies.size(); ++i)
    if (impl_->bodies[i].alive) out.push_back(impl_->handle_of(i));
}

BodyState PhysicsWorld::state(BodyHandle h) const {
  const Impl& w = *impl_;
  const Body* b = w.get(h);
  RUBBLE_ASSERT(b != nullptr, "PhysicsWorld::state on a dead handle");
  BodyState s;
  s.kind = b->kind;
  s.frozen = b->frozen;
  s.mass = b->mass;
  if (b->kind == BodyKind::VoxelWall) {
    const VoxelData& d = *b->voxels;
    const glm::vec3 half = glm::vec3(d.volume.indices.dims()) * (0.5f * d.voxel_size);
    s.position = w.to_world(d.wall_transform(bt(half)));
    s.orientation = gl(d.wall_transform.getRotation());
    return s;
  }
  const btRigidBody& r = *b->rigid;
  const btTransform& t = b->frozen ? b->last_good : r.getWorldTransform();
  s.position = w.to_world(t.getOrigin());
  s.orientation = gl(t.getRotation());
  if (!b->frozen) {
    s.linear_velocity = gl(r.getLinearVelocity());
    s.angular_velocity = gl(r.getAngularVelocity());
  }
  s.asleep = r.getActivationState() == ISLAND_SLEEPING;
  return s;
}

void PhysicsWorld::set_velocity(BodyHandle h, glm::vec3 linear, glm::vec3 angular) {
  Body* b = impl_->get(h);
  if (!b || !b->rigid || b->frozen) return;
  b->rigid->setLinearVelocity(bt(linear));
  b->rigid->setAngularVelocity(bt(angular));
  b->rigid->activate(true);
}

void PhysicsWorld::apply_impulse(BodyHandle h, glm::vec3 impulse, glm::dvec3 world_point) {
  Body* b = impl_->get(h);
  if (!b || !b->rigid || b->frozen || b->mass <= 0.0) return;
  const btVector3 rel = impl_->to_bullet(world_point) - b->rigid->getWorldTransform().getOrigin();
  b->rigid->applyImpulse(bt(impulse), rel);
  b->rigid->activate(true);
}

const voxel::MaterialVolume* PhysicsWorld::volume(BodyHandle h) const {
  const Body* b = impl_->get(h);
  return b && b->voxels ? &b->voxels->volume : nullptr;
}
float PhysicsWorld::voxel_size(BodyHandle h) const {
  const Body* b = impl_->get(h);
  return b && b->voxels ? b->voxels->voxel_size : 0.0f;
}
glm::dvec3 PhysicsWorld::volume_corner(BodyHandle h) const {
  const Body* b = impl_->get(h);
  RUBBLE_ASSERT(b && b->voxels, "volume_corner needs a voxel body");
  return impl_->to_world(impl_->volume_to_world(*b).getOrigin());
}
glm::dquat PhysicsWorld::volume_orientation(BodyHandle h) const {
  const Body* b = impl_->get(h);
  RUBBLE_ASSERT(b && b->voxels, "volume_orientation needs a voxel body");
  return gl(impl_->volume_to_world(*b).getRotation());
}
std::optional<RayHit> PhysicsWorld::ray_cast(glm::dvec3 from, glm::dvec3 to) const {
  const btVector3 a = impl_->to_bullet(from), b = impl_->to_bullet(to);
  btCollisionWorld::ClosestRayResultCallback hit(a, b);
  impl_->world.rayTest(a, b, hit);
  if (!hit.hasHit()) return std::nullopt;
  RayHit out;
  out.point = impl_->to_world(hit.m_hitPointWorld);
  const int slot = hit.m_collisionObject->getUserIndex();
  if (slot >= 0 && static_cast<std::size_t>(slot) < impl_->bodies.size() && impl_->bodies[slot].alive)
    out.body = impl_->handle_of(static_cast<std::uint32_t>(slot));
  return out;
}

void PhysicsWorld::collision_boxes(BodyHandle h, std::vector<ShapeBox>& out) const {
  const Body* b = impl_->get(h);
  if (!b || !b->voxels) return;
  auto add = [&](const btCompoundShape* compound, const btTransform& body_to_bullet) {
    if (compound == nullptr) return;
    for (int i = 0; i < compound->getNumChildShapes(); ++i) {
      const auto* box = static_cast<const btBoxShape*>(compound->getChildShape(i));
      const btTransform t = body_to_bullet * compound->getChildTransform(i);
      out.push_back({impl_->to_world(t.getOrigin()), gl(t.getRotation()), gl(box->getHalfExtentsWithMargin())});
    }
  };
  if (b->kind == BodyKind::VoxelProp) {
    add(b->voxels->compound.shape.get(), b->frozen ? b->last_good : b->rigid->getWorldTransform());
  } else {
    for (const StaticChunk& c : b->voxels->chunks)
      if (c.object) add(c.compound.shape.get(), c.object->getWorldTransform());
  }
}

std::size_t PhysicsWorld::shape_box_count(BodyHandle h) const {
  const Body* b = impl_->get(h);
  if (!b || !b->voxels) return 0;
  if (b->kind == BodyKind::VoxelProp) return b->voxels->compound.boxes.size();
  std::size_t n = 0;
  for (const auto& c : b->voxels->chunks) n += c.compound.boxes.size();
  return n;
}

std::span<const VolumeEvent> PhysicsWorld::volume_events() const { return impl_->volume_events; }
void PhysicsWorld::clear_volume_events() { impl_->volume_events.clear(); }
std::span<const ProjectileHit> PhysicsWorld::projectile_hits() const { return impl_->hits; }
const StabilityCounters& PhysicsWorld::counters() const { return impl_->counters; }
std::span<const StabilityIncident> PhysicsWorld::incidents() const { return impl_->incidents; }
void PhysicsWorld::reset_max_penetration() {
  impl_->counters.max_penetration_m = 0.0f;
  impl_->counters.max_penetration_ever_m = 0.0f;
}

glm::dvec3 PhysicsWorld::origin() const { return impl_->origin; }
void PhysicsWorld::set_focus(glm::dvec3 focus) {
  const double limit = impl_->settings.rebase_distance;
  if (limit <= 0.0) return;
  const glm::dvec3 d = glm::abs(focus - impl_->origin);
  if (std::max({d.x, d.y, d.z}) > limit) impl_->rebase(focus);
}

double PhysicsWorld::total_energy() const {
  const Impl& w = *impl_;
  double e = 0.0;
  for (const Body& b : w.bodies) {
    if (!b.alive || b.frozen || !b.rigid || b.mass <= 0.0) continue;
    const btRigidBody& r = *b.rigid;
    const btVector3 v = r.getLinearVelocity(), om = r.getAngularVelocity();
    const btVector3 iw = r.getInvInertiaTensorWorld().inverse() * om;
    const glm::dvec3 p = w.to_world(r.getWorldTransform().getOrigin());
    e += 0.5 * b.mass * static_cast<double>(v.length2()) + 0.5 * static_cast<double>(om.dot(iw)) -
         b.mass * static_cast<double>(w.settings.gravity.y) * p.y;
  }
  return e;
}

void PhysicsWorld::hash_state(StateHasher& hasher) const {
  const Impl& w = *impl_;
  for (std::uint32_t i = 0; i < w.bodies.size(); ++i) {
    const Body& b = w.bodies[i];
    if (!b.alive) continue;
    hasher.add(i);
    hasher.add(b.generation);
    if (!b.rigid) {
      hasher.add(b.voxels->volume.indices.version());
      continue;
    }
    const btTransform& t = b.frozen ? b.last_good : b.rigid->getWorldTransform();
    const btQuaternion q = t.getRotation();
    const float values[13] = {t.getOrigin().x(), t.getOrigin().y(), t.getOrigin().z(), q.x(), q.y(),
                              q.z(), q.w(), b.rigid->getLinearVelocity().x(),
                              b.rigid->getLinearVelocity().y(), b.rigid->getLinearVelocity().z(),
                              b.rigid->getAngularVelocity().x(), b.rigid->getAngularVelocity().y(),
                              b.rigid->getAngularVelocity().z()};
    hasher.add(values);
  }
}

}  // namespace rubble::physics
