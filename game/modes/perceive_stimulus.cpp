#include "modes/perceive_stimulus.hpp"

#include "rubble/core/clock.hpp"

namespace rubble::modes {

namespace {
constexpr double kTickHz = 60.0;
}

Result<StimulusPlayer> StimulusPlayer::create(const perception::Experiment& e, const std::filesystem::path& data_dir,
                                              int octree_threads) {
  // A scene named by the experiment is looked for beside it first.
  std::filesystem::path named(e.scene);
  const std::filesystem::path beside = e.source.parent_path() / named;
  if (!named.is_absolute() && !e.source.empty() && std::filesystem::is_regular_file(beside)) named = beside;
  RUBBLE_TRY(scenes::Scene scene, scenes::make_scene(named.string(), data_dir));
  scene.shots.clear();
  scene.blasts.clear();
  scene.carves.clear();
  scene.camera_moves.clear();
  // The game applies a clip to static objects only: one of a prop would never be shown, and
  // every trial would be excluded (its delay never appears) until the session stopped.
  if (const std::string problem = scene.clip_problem(e.event.object, scene.needs_physics()); !problem.empty())
    return make_error(e.source.string(), ": event.clip.object: ", problem);
  scene.clips = {scenes::ScriptedClip{e.lead_frames * (1.0 / kTickHz), e.event.object, e.event.axis, e.event.percent}};
  scene.duration_s = e.interval_frames() * (1.0 / kTickHz);
  StimulusPlayer p;
  p.experiment_ = &e;
  p.scene_ = std::move(scene);
  p.octree_threads_ = octree_threads;
  return p;
}

Result<std::unique_ptr<runtime::Game>> StimulusPlayer::prepare(const perception::Condition& c, int delay_frames,
                                                      std::unique_ptr<runtime::Renderer> renderer) const {
  runtime::GameSettings s;
  s.render = renderer != nullptr;
  s.window = false;  // a window, when there is one, comes with the renderer
  s.octree_threads = octree_threads_;
  s.debug_lines = false;
  s.octrees_in_frame = true;
  s.refinement.delay_frames = delay_frames;
  s.refinement.levels = c.levels;
  s.refinement.blend = c.presentation == perception::Presentation::Blend;
  return runtime::Game::create(scene_, s, std::move(renderer));
}

Result<IntervalResult> StimulusPlayer::play(runtime::Game& game, const perception::Condition& c,
                                            std::unique_ptr<runtime::Renderer>& renderer, const Present& present,
                                            const std::function<void(runtime::Game&, int)>& on_frame) const {
  const scenes::SceneCamera& cam = scene_.camera;
  IntervalResult r;
  const int frames = experiment_->interval_frames();
  for (int f = 0; f < frames; ++f) {
    const float azimuth = cam.azimuth_degrees + c.orbit_deg_per_s * static_cast<float>(f / kTickHz);
    game.camera = render::Camera::orbit(cam.target, cam.radius, azimuth, cam.elevation_degrees,
                                        cam.distance * cam.radius * c.camera_distance);
    const std::int64_t t0 = now_ns();
    // The fixed step: each frame advances the scene by exactly one tick.
    if (auto ok = game.frame(1.0 / kTickHz); !ok) {
      renderer = game.release_renderer();
      return ok.error();
    }
    if (on_frame) on_frame(game, f);
    const double ms = present && game.has_renderer() ? present() : ns_to_ms(now_ns() - t0);
    r.max_frame_ms = std::max(r.max_frame_ms, ms);
    if (game.refining()) ++r.refining_frames;
    ++r.frames;
  }
  renderer = game.release_renderer();
  return r;
}

}  // namespace rubble::modes
