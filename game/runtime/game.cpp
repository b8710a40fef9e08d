#include "runtime/game.hpp"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>

#include "rubble/core/stats.hpp"
#include "runtime/renderer.hpp"
#include "rubble/core/clock.hpp"
#include "rubble/core/hash.hpp"
#include "rubble/render/gpu_timer.hpp"

namespace rubble::runtime {
namespace {

physics::SimulationSettings simulation_settings(const scenes::Scene& scene, const GameSettings& settings) {
  physics::SimulationSettings s;
  s.loop.policy = settings.overrun;
  s.projectile_damage_radius = scene.damage_radius;
  s.projectile_penetration = scene.penetration;
  s.world.substeps = scene.settings.physics_substeps;
  s.world.solver_iterations = scene.settings.solver_iterations;
  return s;
}

glm::dquat yaw(double degrees) { return glm::angleAxis(glm::radians(degrees), glm::dvec3(0.0, 1.0, 0.0)); }

constexpr double kProjectileLifetime = 1.5;  // s: a shot that hit nothing by then is gone

}  // namespace

Game::Game(scenes::Scene scene, const GameSettings& settings)
    : scene_(std::move(scene)),
      settings_(settings),
      profiler_(240, 512),
      simulation_(simulation_settings(scene_, settings)),
      octrees_(ObjectOctreesSettings{
          scene_.settings.octree_dedicated_thread ? octree::BuildScheduler::Backend::DedicatedThread
                                                  : settings.octree_backend,
          settings.octree_threads > 0 ? settings.octree_threads : scene_.settings.octree_workers,
          {scene_.settings.octree_max_depth, scene_.settings.octree_threshold},
          settings.strategy,
          settings.octree_units_per_tick}) {
  const scenes::SceneCamera& c = scene_.camera;
  camera = render::Camera::orbit(c.target, c.radius, c.azimuth_degrees, c.elevation_degrees, c.distance * c.radius);
}

Game::~Game() {
  // Builds still in flight read only their snapshots; stop them before the world goes.
  octrees_.wait_idle();
}

Result<std::unique_ptr<Game>> Game::create(scenes::Scene scene, const GameSettings& settings) {
  return create(std::move(scene), settings, nullptr);
}

Result<std::unique_ptr<Game>> Game::create(scenes::Scene scene, const GameSettings& settings,
                                           std::unique_ptr<Renderer> renderer) {
  std::unique_ptr<Game> g(new Game(std::move(scene), settings));
  if (settings.render && renderer) {
    renderer->objects().clear();
    g->renderer_ = std::move(renderer);
  } else if (settings.render) {
    render::GlContextSettings gs;
    gs.width = settings.width;
    gs.height = settings.height;
    gs.headless = !settings.window;
    gs.resizable = settings.resizable_window;
    gs.title = "Rubble: " + g->scene_.name;
    RUBBLE_TRY(g->renderer_, Renderer::create(gs));
  }
  g->set_caster(settings.caster);
  if (auto ok = g->load(); !ok) return ok.error();
  return g;
}

Result<void> Game::load() {
  physics::PhysicsWorld* w = nullptr;
  if (scene_.needs_physics()) {
    w = &simulation_.world();
    if (scene_.ground) w->add_ground_plane(0.0);
    bodies_ = std::make_unique<PhysicsVolumes>(*w);
  }
  for (scenes::SceneObject& o : scene_.objects) {
    // Without physics nothing can move or break: every object is static, and no world is made.
    if (w == nullptr || o.kind == scenes::ObjectKind::Static) {
      if (w != nullptr)
        if (auto ok = w->add_scenery(o.volume.indices, o.voxel_size, o.position, yaw(o.yaw_degrees)); !ok)
          return make_error("scene '", scene_.name, "': ", o.volume.name, ": ", ok.error().message);
      statics_.add(std::move(o));
      continue;
    }
    physics::VoxelBodyDesc d;
    d.volume = std::move(o.volume);
    d.voxel_size = o.voxel_size;
    d.density = o.density;
    d.orientation = yaw(o.yaw_degrees);
    d.position = o.position;
    d.linear_velocity = o.kind == scenes::ObjectKind::Prop ? o.velocity : glm::vec3(0.0f);
    d.is_static = o.kind == scenes::ObjectKind::Wall;
    d.anchor = o.anchor;
    auto h = w->add_voxel_body(std::move(d));
    if (!h) return make_error("scene '", scene_.name, "': ", h.error().message);
    ++loaded_bodies_;
  }
  scene_.objects.clear();
  if (w != nullptr) w->set_focus(glm::dvec3(scene_.camera.target));
  return success();
}

std::optional<ObjectId> Game::object_of(physics::BodyHandle body) const {
  if (!bodies_) return std::nullopt;
  return objects_.find(*bodies_, PhysicsVolumes::key_of(body));
}

double Game::scene_time() const {
  return static_cast<double>(simulation_.loop().total_steps()) * simulation_.loop().settings().step_seconds;
}

std::unique_ptr<Renderer> Game::release_renderer() {
  if (renderer_) renderer_->objects().clear();
  return std::move(renderer_);
}

render::GlContext* Game::gl_context() { return renderer_ ? &renderer_->context() : nullptr; }
const render::GlContext* Game::gl_context() const { return renderer_ ? &renderer_->context() : nullptr; }

void Game::blast(glm::dvec3 point, float radius, float impulse) {
  if (simulation_.has_world()) apply_blast({scene_time(), point, radius, impulse});
}

void Game::carve(glm::dvec3 point, float radius) {
  if (simulation_.has_world()) apply_carve({scene_time(), point, radius});
}
void Game::set_shot_radius(float radius) { simulation_.set_projectile_damage_radius(radius); }
void Game::fire(glm::dvec3 from, glm::vec3 velocity) {
  physics::ProjectileDesc p;
  p.radius = scene_.projectile_radius;
  p.mass = scene_.projectile_mass;
  p.position = from;
  p.linear_velocity = velocity;
  projectiles_.push_back({simulation_.world().add_projectile(p), scene_time()});
  ++counters_.shots;
  played_.shots.push_back({scene_time(), from, velocity});
}

void Game::run_script() {
  if (!settings_.scripted_events) return;
  const double t = scene_time();
  if (simulation_.has_world()) {
    while (next_shot_ < scene_.shots.size() && scene_.shots[next_shot_].time_s <= t) {
      const scenes::ScriptedShot& s = scene_.shots[next_shot_++];
      fire(s.from, s.velocity);
      played_.shots.back().to = s.to;  // as the replay named it
      played_.shots.back().speed = s.speed;
    }
    while (next_blast_ < scene_.blasts.size() && scene_.blasts[next_blast_].time_s <= t)
      apply_blast(scene_.blasts[next_blast_++]);
    while (next_carve_ < scene_.carves.size() && scene_.carves[next_carve_].time_s <= t)
      apply_carve(scene_.carves[next_carve_++]);
  }
  while (next_clip_ < scene_.clips.size() && scene_.clips[next_clip_].time_s <= t) apply_clip(scene_.clips[next_clip_++]);
  while (next_camera_ < scene_.camera_moves.size() && scene_.camera_moves[next_camera_].time_s <= t) {
    const scenes::SceneCamera& c = scene_.camera_moves[next_camera_++].camera;
    camera = render::Camera::orbit(c.target, c.radius, c.azimuth_degrees, c.elevation_degrees, c.distance * c.radius);
    played_.camera_moves.push_back({t, c});
  }
}

void Game::apply_carve(const scenes::ScriptedCarve& carve) {
  physics::PhysicsWorld& w = simulation_.world();
  ++counters_.carves;
  played_.carves.push_back({scene_time(), carve.point, carve.radius});
  w.living_bodies(scratch_bodies_);
  for (const physics::BodyHandle h : scratch_bodies_) {
    const voxel::MaterialVolume* v = w.volume(h);
    if (v == nullptr) continue;
    // The sphere against the body's bounding sphere: the carve itself removes only what it reaches.
    const double reach = 0.5 * glm::length(glm::dvec3(v->indices.dims())) * w.voxel_size(h);
    const glm::dvec3 centre = w.volume_corner(h) + w.volume_orientation(h) * (glm::dvec3(v->indices.dims()) * (0.5 * w.voxel_size(h)));
    if (glm::length(centre - carve.point) > reach + carve.radius) continue;
    simulation_.queue_damage({h, carve.point, carve.radius, glm::vec3(0.0f)});
  }
}

void Game::apply_clip(const scenes::ScriptedClip& clip) {
  const auto i = statics_.find(clip.object);
  if (!i) return;  // the replay parser checked the name against the scene
  ++counters_.clips;
  played_.clips.push_back({scene_time(), clip.object, clip.axis, clip.percent});
  statics_.clip(*i, clip.axis, clip.percent);
}

void Game::apply_blast(const scenes::ScriptedBlast& blast) {
  physics::PhysicsWorld& w = simulation_.world();
  ++counters_.blasts;
  played_.blasts.push_back({scene_time(), blast.point, blast.radius, blast.impulse});
  w.living_bodies(scratch_bodies_);
  for (const physics::BodyHandle h : scratch_bodies_) {
    const physics::BodyState s = w.state(h);
    double reach = 0.0;  // how far the body extends from its centre
    if (const voxel::MaterialVolume* v = w.volume(h))
      reach = 0.5 * glm::length(glm::dvec3(v->indices.dims())) * w.voxel_size(h);
    const glm::dvec3 to_body = s.position - blast.point;
    const double d = glm::length(to_body);
    if (d > blast.radius + reach + 2.0) continue;
    const double falloff = 1.0 / (1.0 + d * d);
    const glm::vec3 push = d > 1e-6 ? glm::vec3(to_body / d * (blast.impulse * falloff)) : glm::vec3(0.0f, blast.impulse, 0.0f);
    if (s.kind == physics::BodyKind::VoxelProp || s.kind == physics::BodyKind::VoxelWall) {
      // The carve only removes voxels the sphere reaches; every nearby prop is pushed.
      simulation_.queue_damage({h, blast.point, blast.radius, s.kind == physics::BodyKind::VoxelWall ? glm::vec3(0.0f) : push});
    } else if (s.kind == physics::BodyKind::Box) {
      w.apply_impulse(h, push, s.position);
    }
  }
}

void Game::expire_projectiles() {
  physics::PhysicsWorld& w = simulation_.world();
  const double t = scene_time();
  std::erase_if(projectiles_, [&](const LiveProjectile& p) {
    if (!w.alive(p.body)) return true;  // it hit something and became damage
    if (t - p.fired_at < kProjectileLifetime) return false;
    w.remove_body(p.body);
    return true;
  });
}

float Game::screen_size(ObjectId id) const {
  const voxel::MaterialVolume* v = objects_.volume(id);
  const auto model = objects_.model(id);
  if (v == nullptr || !model) return 0.0f;
  const glm::vec3 half = glm::vec3(v->indices.dims()) * 0.5f;
  const glm::vec3 centre = glm::vec3(*model * glm::vec4(half, 1.0f));
  const float radius = glm::length(glm::vec3(*model * glm::vec4(half, 0.0f)));
  const float d = std::max(glm::length(centre - camera.eye), 1e-3f);
  // Ranked at a fixed image height, not the run's: a replay's octree jobs then share their
  // work-unit budget the same way at every --size and without a renderer.
  constexpr float kRankingHeight = 1000.0f;
  const float pixels = radius / (d * std::tan(glm::radians(camera.fov_y_degrees) * 0.5f)) * 0.5f * kRankingHeight;
  return pixels * pixels;  // about the area it covers
}

void Game::sync_octrees() {
  object_events_.clear();
  objects_.collect(statics_, object_events_);
  if (bodies_) objects_.collect(*bodies_, object_events_);
  const ObjectOctrees::VolumeLookup lookup = [this](ObjectId id) { return objects_.volume(id); };
  const ObjectOctrees::ScreenSize size = [this](ObjectId id) { return screen_size(id); };
  octrees_.schedule(object_events_, lookup, counters_.frames, size);
  if (settings_.octrees_in_frame) octrees_.finish(lookup, counters_.frames);
  const auto published = octrees_.collect(counters_.frames);
  note_refinements(published);
  if (renderer_) renderer_->objects().apply(published, octrees_.removed());
}

void Game::note_refinements(std::span<const OctreePublication> published) {
  if (!settings_.refinement.active()) return;
  // A new version of an object already shown refines from this frame on; a first publication
  // (the scene as loaded) is drawn as it is.
  for (const OctreePublication& p : published)
    if (!p.first) refined_since_[p.object.key()] = counters_.frames;
  for (const ObjectId id : octrees_.removed()) refined_since_.erase(id.key());
  refining_ = false;
  octrees_.for_each_shown([&](ObjectId id, const octree::Octree* t) {
    if (t != nullptr && !drawn_levels(id, t->depth).full()) refining_ = true;
  });
}

DrawnLevels Game::drawn_levels(ObjectId id, int depth) const {
  const auto it = refined_since_.find(id.key());
  if (it == refined_since_.end()) return {depth, depth, 0.0f};
  return settings_.refinement.at(static_cast<int>(counters_.frames - it->second), depth);
}

Result<void> Game::render_frame() {
  std::vector<render::RenderObject>& objects = render_objects_;
  objects.clear();
  blend_objects_.clear();
  float blend_weight = 0.0f;
  cpu_objects_.clear();
  cpu_blend_objects_.clear();
  const bool cpu = renderer_->caster() == Caster::Cpu;
  renderer_->objects().for_each([&](ObjectId id, const GpuObject& o) {
    const auto model = objects_.model(id);
    if (!model) return;
    const voxel::MaterialVolume* volume = cpu ? objects_.volume(id) : nullptr;
    if (cpu && (volume == nullptr || !o.uploaded || o.uploaded->dims != volume->indices.dims())) return;
    const int depth = o.uploaded ? o.uploaded->depth : o.draw_level;
    const DrawnLevels d = drawn_levels(id, depth);
    objects.push_back({&o.volume, &o.octree, *model, std::min(o.draw_level, d.level)});
    blend_objects_.push_back({&o.volume, &o.octree, *model, std::min(o.draw_level, d.next)});
    if (cpu) {
      cpu_objects_.push_back({volume, o.uploaded.get(), *model, std::min(o.draw_level, d.level)});
      cpu_blend_objects_.push_back({volume, o.uploaded.get(), *model, std::min(o.draw_level, d.next)});
    }
    // Objects edited in the same frame fade together; the stimuli edit one.
    blend_weight = std::max(blend_weight, d.weight_next);
  });
  drawn_objects_ = objects.size();
  render::DebugLines& lines = renderer_->lines();
  lines.clear();
  if (settings_.debug_lines) {
    const glm::vec4 grid(0.35f, 0.4f, 0.35f, 1.0f);
    for (int i = -8; i <= 8; ++i) {
      lines.add_line({float(i), 0.0f, -8.0f}, {float(i), 0.0f, 8.0f}, grid);
      lines.add_line({-8.0f, 0.0f, float(i)}, {8.0f, 0.0f, float(i)}, grid);
    }
    if (simulation_.has_world()) {
      physics::PhysicsWorld& w = simulation_.world();
      for (const LiveProjectile& p : projectiles_) {
        if (!w.alive(p.body)) continue;
        const physics::BodyState s = w.state(p.body);
        const glm::vec3 head(s.position);
        lines.add_line(head - s.linear_velocity * 0.01f, head, {1.0f, 0.85f, 0.2f, 1.0f});
      }
    }
  }
  debris_.draw(lines);
  for (const MarkerBox& m : debug_view.markers) lines.add_box(m.model, -m.half_extents, m.half_extents, m.colour);
  if (debug_view.collision_shapes && simulation_.has_world()) {
    physics::PhysicsWorld& w = simulation_.world();
    w.living_bodies(scratch_bodies_);
    scratch_boxes_.clear();
    for (const physics::BodyHandle h : scratch_bodies_) w.collision_boxes(h, scratch_boxes_);
    for (const physics::ShapeBox& b : scratch_boxes_) {
      const glm::mat4 m = glm::translate(glm::mat4(1.0f), glm::vec3(b.centre)) * glm::mat4_cast(glm::quat(b.orientation));
      lines.add_box(m, -b.half_extents, b.half_extents, {0.1f, 1.0f, 0.4f, 1.0f});
    }
  }
  if (debug_view.octree_level >= 0) {
    renderer_->objects().for_each([&](ObjectId id, const GpuObject& o) {
      const auto model = objects_.model(id);
      if (model && o.uploaded) render::add_octree_level(lines, *o.uploaded, debug_view.octree_level, *model);
    });
  }
  if (blend_weight > 0.0f)
    return renderer_->draw_blended(camera, objects, blend_objects_, blend_weight, cpu_objects_, cpu_blend_objects_);
  return renderer_->draw(camera, objects, cpu_objects_);
}

Result<void> Game::redraw() {
  if (!renderer_) return make_error("this run does not render (it was started without a renderer)");
  return render_frame();
}

void Game::set_caster(Caster caster) {
  if (renderer_) renderer_->set_caster(caster);
}

Result<void> Game::frame(double frame_seconds, const FrameHooks* hooks) {
  profiler_.make_current();
  profiler_.begin_frame();
  Result<void> status = success();
  {
    RUBBLE_PROFILE_SCOPE("input");
    if (hooks && hooks->input) hooks->input();
    if (simulation_.has_world()) expire_projectiles();
    run_script();
  }
  {
    RUBBLE_PROFILE_SCOPE("simulation");
    const physics::SimulationFrame f = simulation_.frame(frame_seconds);
    counters_.damage_events += f.damage_events;
    counters_.new_bodies += f.new_bodies;
    // Looks only, in scene time: paused, nothing moves; slow motion, slowly.
    const double now = scene_time();
    debris_.spawn(f.debris, now);
    debris_.step(now - debris_time_s_, now);
    debris_time_s_ = now;
  }
  sync_octrees();
  if (renderer_) {
    RUBBLE_PROFILE_SCOPE("render");
    status = render_frame();
  }
  if (hooks && hooks->ui) {
    RUBBLE_PROFILE_SCOPE("ui");
    hooks->ui();
  }
  if (hooks && hooks->present) {
    RUBBLE_PROFILE_SCOPE("present");
    hooks->present();
  }
  profiler_.end_frame();
  costs_.add_frame(profiler_.frame(0));
  ++counters_.frames;
  if (simulation_.has_world()) {
    physics::PhysicsWorld& w = simulation_.world();
    counters_.max_bodies = std::max(counters_.max_bodies, w.body_count());
  }
  counters_.max_voxel_objects = std::max(counters_.max_voxel_objects, octrees_.tracked());
  return status;
}

void Game::finish_octrees() {
  octrees_.finish([this](ObjectId id) { return objects_.volume(id); }, counters_.frames);
  const auto published = octrees_.collect(counters_.frames);
  if (renderer_) renderer_->objects().apply(published, octrees_.removed());
}

const GpuObjects* Game::gpu_objects() const { return renderer_ ? &renderer_->objects() : nullptr; }

void Game::show_image() {
  if (renderer_) renderer_->blit_to_window();
}

Result<render::Image> Game::screenshot() const {
  if (!renderer_) return make_error("this run does not render (it was started without a renderer)");
  return renderer_->read_image();
}

StateHashes Game::hashes() const {
  StateHashes h;
  if (const physics::PhysicsWorld* w = simulation_.existing_world()) {
    StateHasher p;
    w->hash_state(p);
    h.physics = p.digest();
  }
  StateHasher v;
  objects_.for_each([&](ObjectId id, const voxel::MaterialVolume* m) {
    v.add(id.key());
    if (m == nullptr) return;
    v.add(m->indices.dims());
    v.add(m->indices.version());
    v.add_span(std::span<const std::uint8_t>(m->indices.data()));
  });
  h.volumes = v.digest();
  StateHasher o;
  octrees_.for_each_shown([&](ObjectId id, const octree::Octree* t) {
    o.add(id.key());
    if (t == nullptr) return;
    o.add(t->volume_version);
    o.add(t->ready_level);
    o.add(t->complete);
    // The tree, not its layout: an edited tree is hashed breadth-first (as a full build lays it
    // out), so replays recorded before in-place edits still verify.
    octree::Octree scratch;
    const octree::Octree& c = octree::breadth_first_view(*t, scratch);
    o.add_span(std::span<const octree::Node>(c.nodes));
    o.add_span(std::span<const std::uint64_t>(c.bricks));
  });
  h.octrees = o.digest();
  StateHasher all;
  all.add(simulation_.loop().total_steps());
  all.add(h.physics);
  all.add(h.volumes);
  all.add(h.octrees);
  h.state = all.digest();
  return h;
}

CreatedSubsystems Game::created() const {
  CreatedSubsystems c;
  c.physics_world = simulation_.has_world();
  c.octree_worker_threads = octrees_.threads();
  c.renderer = renderer_ != nullptr;
  if (renderer_) c.gl_programs = renderer_->program_names();
  c.static_objects = statics_.size();
  c.physics_objects = loaded_bodies_;
  const std::uint64_t objects = renderer_ ? renderer_->objects().stats().objects_created : 0;
  c.volume_textures = c.palette_textures = objects;
  return c;
}

nlohmann::json CreatedSubsystems::to_json() const {
  return {{"physics_world", physics_world},
          {"octree_worker_threads", octree_worker_threads},
          {"renderer", renderer},
          {"gl_programs", gl_programs},
          {"objects", {{"static", static_objects}, {"physics", physics_objects}}},
          {"textures", {{"volume_3d", volume_textures}, {"palette_1d", palette_textures},
                        {"transfer_function_1d", transfer_function_textures}}}};
}

std::string CreatedSubsystems::line() const {
  std::string programs;
  for (const std::string& p : gl_programs) programs += (programs.empty() ? "" : ", ") + p;
  std::string out = "created: physics " + std::string(physics_world ? "world" : "none (nothing moves or breaks)");
  out += "; octree workers: " + std::to_string(octree_worker_threads);
  out += "; objects: " + std::to_string(static_objects) + " static, " + std::to_string(physics_objects) + " in physics";
  out += "; GL programs: " + (renderer ? (programs.empty() ? std::string("none") : programs) : std::string("none (no renderer)"));
  out += "; textures: " + std::string(renderer ? "a 3D volume and a 1D palette per object drawn, no transfer functions"
                                               : "none");
  return out;
}

nlohmann::json Game::report_json() const {
  using nlohmann::json;
  json j;
  j["scene"] = scene_.name;
  j["created"] = created().to_json();
  j["scene_time_s"] = scene_time();
  j["frames"] = counters_.frames;
  j["fixed_steps"] = simulation_.loop().total_steps();
  j["dropped_seconds"] = simulation_.loop().total_dropped_seconds();
  j["physics"] = simulation_.has_world();
  j["renderer"] = renderer_ ? json(renderer_->context().renderer()) : json(nullptr);
  j["caster"] = renderer_ ? json(caster_name(renderer_->caster())) : json(nullptr);
  j["gpu_timing_method"] = renderer_ ? json(render::timing_method_name(renderer_->timing_method())) : json(nullptr);
  if (renderer_) j["image"] = {renderer_->width(), renderer_->height()};
  j["octree_threads"] = octrees_.threads();
  j["costs"] = costs_.to_json();
  const OctreeSyncStats& o = octrees_.stats();
  auto frames_summary = [](const std::vector<int>& v) {
    std::vector<double> d(v.begin(), v.end());
    return json{{"count", d.size()}, {"median", median(d)}, {"p99", percentile(d, 99.0)},
                {"max", d.empty() ? 0.0 : *std::max_element(d.begin(), d.end())}};
  };
  j["octrees"] = {{"builds_submitted", o.builds_submitted},
                  {"incremental_builds", o.incremental_builds},
                  {"builds_superseded", o.builds_superseded},
                  {"publications", o.publications},
                  {"complete_publications", o.complete_publications},
                  {"snapshot_bytes", o.snapshot_bytes},
                  {"edit_to_complete_frames", frames_summary(o.edit_to_complete_frames)},
                  {"edit_to_complete_ms", {{"median", median(o.edit_to_complete_ms)},
                                           {"p99", percentile(o.edit_to_complete_ms, 99.0)}}},
                  {"create_to_first_level_frames", frames_summary(o.create_to_first_level_frames)}};
  if (renderer_) {
    const GpuUploadStats& u = renderer_->objects().stats();
    j["gpu_upload"] = {{"texture_bytes", u.texture_bytes}, {"octree_bytes", u.octree_bytes},
                       {"octree_range_updates", u.octree_range_updates},
                       {"octree_full_uploads", u.octree_full_uploads}, {"objects_created", u.objects_created}};
  }
  j["game"] = {{"shots", counters_.shots}, {"blasts", counters_.blasts}, {"carves", counters_.carves},
               {"clips", counters_.clips}, {"damage_events", counters_.damage_events},
               {"new_bodies", counters_.new_bodies}, {"max_bodies", counters_.max_bodies},
               {"max_voxel_objects", counters_.max_voxel_objects},
               {"debris_particles", {{"spawned", debris_.stats().spawned}, {"capped", debris_.stats().capped},
                                     {"max_live", debris_.stats().max_live}, {"cap", DebrisParticles::kCap}}}};
  if (simulation_.has_world()) {
    const physics::StabilityCounters& c = simulation_.existing_world()->counters();
    j["stability"] = {{"max_penetration_m", c.max_penetration_ever_m}, {"tunnelling_events", c.tunnelling_events},
                      {"frozen_non_finite", c.frozen_non_finite}, {"frozen_out_of_bounds", c.frozen_out_of_bounds},
                      {"debris_islands", c.debris_islands}, {"debris_voxels", c.debris_voxels},
                      {"bodies_asleep", c.bodies_asleep}, {"bodies_active", c.bodies_active}};
  }
  return j;
}

}  // namespace rubble::runtime
