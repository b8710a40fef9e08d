#pragma once
// RefinementSchedule: draws each new octree version of an object from a coarse level up to full
// detail over a set number of frames, whatever the builds did, so that a perception stimulus
// shows exactly the delay it asks for on any machine (the builds themselves finish inside the
// frame that queued them; see GameSettings::octrees_in_frame).
//
// With `levels` = n and `delay_frames` = D > 0, frame k after a version is first shown draws
// level depth - (n - 1) + floor((n - 1) k / D) for k < D (pop: each level replaces the last),
// or, blended, the mix of that level and the next by the fraction (n - 1) k / D has passed
// (a cross-fade); from frame D on, full detail. D = 0 draws full detail at once.

#include <algorithm>

namespace rubble::runtime {

struct DrawnLevels {
  int level = 0;          // the level drawn (the whole image when weight_next is 0)
  int next = 0;           // the level it fades into
  float weight_next = 0;  // 0..1: the share of `next` in the image
  bool coarse = false;    // below full detail
  bool full() const { return !coarse; }
};

struct RefinementSchedule {
  int delay_frames = 0;
  int levels = 3;
  bool blend = false;

  bool active() const { return delay_frames > 0; }
  // What to draw `frames_since` frames after a version was first shown, for an octree `depth`
  // levels deep.
  DrawnLevels at(int frames_since, int depth) const {
    if (delay_frames <= 0 || frames_since >= delay_frames || depth <= 0) return {depth, depth, 0.0f};
    const int coarse_steps = std::min(levels - 1, depth);
    const int first = depth - coarse_steps;
    const double progress = static_cast<double>(coarse_steps) * std::max(frames_since, 0) / delay_frames;
    const int step = static_cast<int>(progress);  // < coarse_steps
    DrawnLevels d;
    d.coarse = true;
    d.level = first + step;
    d.next = d.level;
    if (blend) {
      d.next = d.level + 1;
      d.weight_next = static_cast<float>(progress - step);
      if (d.weight_next <= 0.0f) d.next = d.level;
    }
    return d;
  }
};

}  // namespace rubble::runtime
