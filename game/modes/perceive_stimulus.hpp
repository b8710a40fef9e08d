#pragma once
// One interval of a perception trial: the experiment's scene played from its first frame, the
// deformation at `lead_frames`, and the deformed object drawn coarse to fine over `delay`
// frames (GameSettings::refinement; the builds finish inside their frame, so the delay is exact
// on any machine). Every interval of an experiment lasts the same number of frames.

#include <functional>
#include <memory>

#include "perception/experiment.hpp"
#include "runtime/game.hpp"
#include "runtime/renderer.hpp"

namespace rubble::modes {

struct IntervalResult {
  int frames = 0;
  int refining_frames = 0;     // frames drawn below full detail: the delay shown
  double max_frame_ms = 0.0;   // the longest frame (window: present to present; headless: CPU)
};

class StimulusPlayer {
 public:
  // Checks that the scene loads and has the event's object. `data_dir` as scenes take it.
  static Result<StimulusPlayer> create(const perception::Experiment& experiment, const std::filesystem::path& data_dir,
                                       int octree_threads);

  // Loads one interval (the scene as it starts) with the renderer, when there is one: taken
  // here and handed back by play().
  Result<std::unique_ptr<runtime::Game>> prepare(const perception::Condition& condition, int delay_frames,
                                        std::unique_ptr<runtime::Renderer> renderer) const;
  // Plays it. With a renderer each frame is drawn and `present` shows it (window: swap and wait
  // for the next 60 Hz tick) and returns the frame's duration in ms; without one, frames run as
  // fast as they go and are timed on the CPU. `on_frame` sees each frame once drawn.
  using Present = std::function<double()>;
  Result<IntervalResult> play(runtime::Game& game, const perception::Condition& condition, std::unique_ptr<runtime::Renderer>& renderer,
                              const Present& present, const std::function<void(runtime::Game&, int frame)>& on_frame = {}) const;
  const scenes::Scene& scene() const { return scene_; }

 private:
  StimulusPlayer() = default;
  const perception::Experiment* experiment_ = nullptr;
  scenes::Scene scene_;  // with the event in its script
  int octree_threads_ = 0;
};

}  // namespace rubble::modes
