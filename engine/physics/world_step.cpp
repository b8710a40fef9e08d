// Stepping and the stability monitors: finite state, world bounds, CCD for fast compounds
// through a sphere proxy, tunnelling detection, penetration and sleep counters, origin rebasing.

#include <algorithm>
#include <cmath>

#include "rubble/core/profile.hpp"
#include "world_impl.hpp"

namespace rubble::physics {
namespace {

bool finite(const btVector3& v) {
  return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z());
}

bool finite_state(const btRigidBody& r) {
  const btTransform& t = r.getWorldTransform();
  const btQuaternion q = t.getRotation();
  return finite(t.getOrigin()) && finite(t.getBasis()[0]) && finite(t.getBasis()[1]) &&
         finite(t.getBasis()[2]) && std::isfinite(q.w()) && finite(r.getLinearVelocity()) &&
         finite(r.getAngularVelocity());
}

}  // namespace

void PhysicsWorld::Impl::freeze(std::uint32_t slot, IncidentKind why) {
  Body& b = bodies[slot];
  if (b.frozen) return;
  b.frozen = true;
  // Out of the world at once, so its state cannot reach the bodies it touches.
  if (b.rigid && b.rigid->isInWorld()) world.removeRigidBody(b.rigid.get());
  if (b.rigid) {
    b.rigid->setLinearVelocity(btVector3(0, 0, 0));
    b.rigid->setAngularVelocity(btVector3(0, 0, 0));
  }
  incidents.push_back({handle_of(slot), why, counters.steps});
  if (why == IncidentKind::NonFinite) ++counters.frozen_non_finite;
  if (why == IncidentKind::OutOfBounds) ++counters.frozen_out_of_bounds;
}

void PhysicsWorld::Impl::pre_substep(btScalar dt) {
  for (std::uint32_t slot : dynamic_slots) {
    Body& b = bodies[slot];
    if (b.frozen) continue;
    // A bad state set from outside (or left by the previous substep) is caught before the
    // solver can spread it to the bodies this one touches.
    if (!finite_state(*b.rigid)) {
      freeze(slot, IncidentKind::NonFinite);
      continue;
    }
    btRigidBody& r = *b.rigid;
    const btVector3 from = r.getWorldTransform().getOrigin();
    b.substep_start = from;
    sweep_ahead(b, r, from, dt);
  }
}

void PhysicsWorld::Impl::sweep_ahead(Body& b, btRigidBody& r, const btVector3& from, btScalar dt) {
  // Bullet's own sphere CCD skips objects the body already has contact points with, which let
  // 1000 m/s projectiles through a wall they had grazed. So before each internal step a fast
  // projectile sweeps its sphere along this step's motion against static geometry; on a hit it
  // is moved to the time of impact and loses the velocity into the surface, so the solver meets
  // a resting contact. (Compounds get no CCD from Bullet at all: see post_substep.)
  // Only projectiles: for larger bodies, an inscribed sphere stopped ahead of the solver left
  // tilted debris deeper in the floor than the after-step sweep does (stability case 7).
  const float radius = b.proxy_radius;
  if (b.kind != BodyKind::Projectile || radius <= 0.0f || !r.isActive()) return;
  const btVector3 motion = (r.getLinearVelocity() + r.getGravity() * dt) * dt;
  if (motion.length() < settings.proxy_ccd_fraction * radius) return;
  (void)sweep_path(b, r, from, from + motion, false);
}

bool PhysicsWorld::Impl::sweep_path(Body& b, btRigidBody& r, const btVector3& from, const btVector3& to,
                                    bool from_contact) {
  btSphereShape proxy(b.proxy_radius);
  const btTransform a(btQuaternion::getIdentity(), from), c(btQuaternion::getIdentity(), to);
  btCollisionWorld::ClosestConvexResultCallback sweep(from, to);
  sweep.m_collisionFilterGroup = kGroupDefault;
  sweep.m_collisionFilterMask = kGroupStatic;
  world.convexSweepTest(&proxy, a, c, sweep);
  // A hit at fraction 0 starts in contact. Ahead of the step that is left to the solver; after
  // it, the body went on into the surface it touched, so it is stopped there too.
  if (!sweep.hasHit()) return false;
  if (sweep.m_closestHitFraction >= 1.0f || (!from_contact && sweep.m_closestHitFraction <= 0.0f))
    return true;
  // A projectile stopped by the sweep never quite touches (the sweep halts a hair short of
  // contact), so its hit on a voxel object is recorded here rather than from the manifolds.
  if (b.kind == BodyKind::Projectile && sweep.m_hitCollisionObject) {
    const int target = sweep.m_hitCollisionObject->getUserIndex();
    if (target >= 0 && bodies[static_cast<std::size_t>(target)].voxels)
      note_hit(static_cast<std::uint32_t>(r.getUserIndex()), static_cast<std::uint32_t>(target),
               sweep.m_hitPointWorld, r.getLinearVelocity());
  }
  btTransform t = r.getWorldTransform();
  t.setOrigin(from.lerp(to, sweep.m_closestHitFraction));
  r.setWorldTransform(t);
  r.setInterpolationWorldTransform(t);
  const btVector3 n = sweep.m_hitNormalWorld.normalized();
  const btVector3 v = r.getLinearVelocity();
  const btScalar into = v.dot(n);
  if (into < 0) r.setLinearVelocity(v - into * n);
  r.setInterpolationLinearVelocity(r.getLinearVelocity());
  world.updateSingleAabb(&r);
  ++counters.proxy_ccd_clamps;
  return true;
}

void PhysicsWorld::Impl::post_substep() {
  for (std::uint32_t slot : dynamic_slots) {
    Body& b = bodies[slot];
    if (b.frozen) continue;
    btRigidBody& r = *b.rigid;
    if (!finite_state(r)) {
      freeze(slot, IncidentKind::NonFinite);
      continue;
    }
    if (!r.isActive()) continue;
    const btVector3 from = b.substep_start;
    // Every fast body's actual motion is swept as its inscribed sphere (the convex proxy that
    // gives compounds CCD), also catching velocity the solver changed after the sweep ahead.
    bool near_static = true;
    if (b.proxy_radius > 0.0f &&
        (r.getWorldTransform().getOrigin() - from).length() >= settings.proxy_ccd_fraction * b.proxy_radius)
      near_static = sweep_path(b, r, from, r.getWorldTransform().getOrigin(), true);
    const btVector3 to = r.getWorldTransform().getOrigin();
    const btScalar moved = (to - from).length();
    // Only motion longer than the body's own size can skip over geometry.
    // A sphere swept along the path that met nothing means the centre's ray meets nothing.
    if (b.proxy_radius <= 0.0f || moved < b.proxy_radius || !near_static) continue;

    // Tunnelling: the centre's path went through static geometry, in at one side and out at the
    // other (a centre that only ends up inside is penetration, which the solver resolves).
    btCollisionWorld::ClosestRayResultCallback ray(from, to), back(to, from);
    ray.m_collisionFilterGroup = back.m_collisionFilterGroup = kGroupDefault;
    ray.m_collisionFilterMask = back.m_collisionFilterMask = kGroupStatic;
    world.rayTest(from, to, ray);
    if (ray.hasHit()) world.rayTest(to, from, back);
    // Entered before it left, and the end is outside (a ray starting inside may report 0).
    if (ray.hasHit() && back.hasHit() && back.m_closestHitFraction > 1e-4f &&
        ray.m_closestHitFraction + back.m_closestHitFraction < 1.0f) {
      ++counters.tunnelling_events;
      incidents.push_back({handle_of(slot), IncidentKind::Tunnelled, counters.steps});
    }
  }
}

void PhysicsWorld::Impl::note_hit(std::uint32_t projectile, std::uint32_t target,
                                  const btVector3& point, const btVector3& velocity) {
  const BodyHandle ph = handle_of(projectile);
  for (const ProjectileHit& h : hits)
    if (h.projectile == ph) return;  // one hit per projectile per step
  hits.push_back({ph, handle_of(target), to_world(point), gl(velocity)});
}

void PhysicsWorld::Impl::monitor_after_step() {
  int active = 0, asleep = 0;
  for (std::uint32_t slot : dynamic_slots) {
    Body& b = bodies[slot];
    if (b.frozen) continue;
    const btVector3 p = b.rigid->getWorldTransform().getOrigin();
    const double limit = settings.bounds_half_extent;
    if (std::abs(p.x()) > limit || std::abs(p.y()) > limit || std::abs(p.z()) > limit) {
      freeze(slot, IncidentKind::OutOfBounds);
      continue;
    }
    b.last_good = b.rigid->getWorldTransform();
    if (b.rigid->getActivationState() == ISLAND_SLEEPING)
      ++asleep;
    else
      ++active;
  }
  counters.bodies_active = active;
  counters.bodies_asleep = asleep;

  float deepest = 0.0f;
  const int manifolds = dispatcher.getNumManifolds();
  for (int i = 0; i < manifolds; ++i) {
    const btPersistentManifold* m = dispatcher.getManifoldByIndexInternal(i);
    const int contacts = m->getNumContacts();
    if (contacts == 0) continue;
    for (int j = 0; j < contacts; ++j) deepest = std::max(deepest, -m->getContactPoint(j).getDistance());
    // Projectile hits on voxel objects, for the damage pass.
    const int a = m->getBody0()->getUserIndex(), c = m->getBody1()->getUserIndex();
    if (a < 0 || c < 0) continue;
    const Body& ba = bodies[static_cast<std::size_t>(a)];
    const Body& bc = bodies[static_cast<std::size_t>(c)];
    const bool a_proj = ba.kind == BodyKind::Projectile, c_proj = bc.kind == BodyKind::Projectile;
    if (a_proj == c_proj) continue;
    const std::uint32_t proj = static_cast<std::uint32_t>(a_proj ? a : c);
    const std::uint32_t target = static_cast<std::uint32_t>(a_proj ? c : a);
    if (!bodies[target].voxels || bodies[proj].frozen) continue;
    const btManifoldPoint& cp = m->getContactPoint(0);
    note_hit(proj, target, a_proj ? cp.getPositionWorldOnB() : cp.getPositionWorldOnA(),
             bodies[proj].rigid->getLinearVelocity());
  }
  counters.max_penetration_m = deepest;
  counters.max_penetration_ever_m = std::max(counters.max_penetration_ever_m, deepest);
  ++counters.steps;
}

void PhysicsWorld::Impl::rebase(glm::dvec3 new_origin) {
  const glm::dvec3 shift = origin - new_origin;  // new_local = old_local + shift
  auto moved = [&](const btVector3& v) {
    const glm::dvec3 p = glm::dvec3(v.x(), v.y(), v.z()) + shift;
    return btVector3(static_cast<btScalar>(p.x), static_cast<btScalar>(p.y), static_cast<btScalar>(p.z));
  };
  btCollisionObjectArray& objects = world.getCollisionObjectArray();
  for (int i = 0; i < objects.size(); ++i) {
    btCollisionObject* o = objects[i];
    btTransform t = o->getWorldTransform();
    if (o->getCollisionShape()->getShapeType() == STATIC_PLANE_PROXYTYPE) {
      // Planes keep x = z = 0 (see add_ground_plane).
      t.getOrigin().setY(t.getOrigin().y() + static_cast<btScalar>(shift.y));
    } else {
      t.setOrigin(moved(t.getOrigin()));
    }
    o->setWorldTransform(t);
    if (btRigidBody* r = btRigidBody::upcast(o)) r->setInterpolationWorldTransform(t);
  }
  for (Body& b : bodies) {
    if (!b.alive) continue;
    b.last_good.setOrigin(moved(b.last_good.getOrigin()));
    b.substep_start = moved(b.substep_start);
    if (b.voxels && b.kind == BodyKind::VoxelWall)
      b.voxels->wall_transform.setOrigin(moved(b.voxels->wall_transform.getOrigin()));
    if (b.frozen && b.rigid) b.rigid->setWorldTransform(b.last_good);
  }
  world.updateAabbs();
  origin = new_origin;
  ++counters.rebases;
}

void PhysicsWorld::step() {
  RUBBLE_PROFILE_SCOPE("physics.step");
  Impl& w = *impl_;
  w.hits.clear();
  w.dynamic_slots.clear();
  for (std::uint32_t i = 0; i < w.bodies.size(); ++i) {
    const Body& b = w.bodies[i];
    if (b.alive && !b.frozen && b.rigid && b.mass > 0.0) w.dynamic_slots.push_back(i);
  }
  const btScalar dt = static_cast<btScalar>(w.settings.step_seconds / w.settings.substeps);
  for (int s = 0; s < w.settings.substeps; ++s) {
    w.pre_substep(dt);
    // maxSubSteps = 0: exactly one internal step of dt, no accumulator of Bullet's own.
    w.world.stepSimulation(dt, 0, dt);
    w.post_substep();
  }
  w.monitor_after_step();
}

}  // namespace rubble::physics
