#pragma once
// What `rubble view` shows, as the JSON a scripted run leaves (out/view_state.json), so a UI
// test checks that each control it drove changed what it should.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "rubble/ui/animation_panel.hpp"
#include "rubble/ui/octree_panel.hpp"
#include "rubble/ui/render_panel.hpp"
#include "rubble/ui/transfer_function_panel.hpp"
#include "rubble/ui/widget_rects.hpp"

namespace rubble::modes {

struct ViewStateReport {
  std::string file;
  int dims[3] = {0, 0, 0};
  int bits = 8;
  std::uint32_t value_min = 0, value_max = 0;
  const char* builder = "";
  const char* mode = "";
  std::uint64_t frames = 0;
  std::uint64_t panel_builds = 0;   // octree panel builds run
  std::uint64_t render_builds = 0;  // progressive render-octree builds started
  std::vector<std::string> screenshots;
  const ui::AnimationPanelState* animation = nullptr;  // null: one frame, no animation
  std::uint64_t frames_shown = 0;   // animation frame changes
  std::uint64_t octrees_built = 0;  // frame octrees built on the pool
};

nlohmann::json view_state_json(const ViewStateReport& report, const ui::OctreePanelState& octree,
                               const ui::RenderPanelState& render, const ui::TransferFunctionPanelState& tf,
                               const ui::WidgetRects& widgets);

}  // namespace rubble::modes
