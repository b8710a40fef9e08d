#pragma once
// The 2011 study's rendering and deformation controls as one ImGui panel: the mode (solid,
// volume, iso), the iso value in the data's units, the clip percentage along x, and the
// volume's rotation. Edits in place and says what changed; the caller redraws or rebuilds.

#include "rubble/ui/widget_rects.hpp"

namespace rubble::ui {

struct RenderPanelState {
  int mode = 0;                        // 0 solid, 1 volume, 2 iso
  bool mode_available[3] = {true, true, true};  // solid needs a palette, volume/iso scalars
  float iso = 0.5f;                    // in the data's units
  float iso_lo = 0.0f, iso_hi = 255.0f;  // the iso slider's range (the data's values)
  float clip_percent = 0.0f;           // 0..100: voxels with x below this share of the width are cut
  float rotation_x = 0.0f, rotation_y = 0.0f;  // degrees
  bool cpu = false;                    // the study's CPU ray caster instead of the GPU's
  // Readout, filled by the caller.
  int ready_level = -1;                // the deepest level drawn so far (a progressive rebuild)
  int levels = 0;
  double frame_ms = 0.0;
  // The study's rotation adaptation measured at the current rotation about y (the caller fills
  // it when asked): leaf centres rotated instead of a rebuild, and the error that leaves.
  bool rotation_measured = false;
  float measured_angle = 0.0f;
  double gap_fraction = 0.0, overlap_fraction = 0.0, rotate_ms = 0.0, rebuild_ms = 0.0;
};

struct RenderPanelChanges {
  bool mode = false, iso = false, clip = false, rotation = false;
  bool measure_rotation = false;  // "adapt rotation" pressed
};

RenderPanelChanges render_panel(RenderPanelState& state, WidgetRects* rects = nullptr);

}  // namespace rubble::ui
