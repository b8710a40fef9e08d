#include "modes/view_state.hpp"

namespace rubble::modes {

nlohmann::json view_state_json(const ViewStateReport& r, const ui::OctreePanelState& o, const ui::RenderPanelState& v,
                               const ui::TransferFunctionPanelState& tf, const ui::WidgetRects& widgets) {
  nlohmann::json j;
  j["file"] = r.file;
  j["dims"] = {r.dims[0], r.dims[1], r.dims[2]};
  j["bits"] = r.bits;
  j["values"] = {r.value_min, r.value_max};
  j["frames"] = r.frames;
  j["screenshots"] = r.screenshots;
  j["octree"] = {{"depth", o.depth},
                 {"max_depth", o.max_depth},
                 {"threshold", o.threshold},
                 {"builder", r.builder},
                 {"rebuild_on_change", o.rebuild_on_change},
                 {"builds", r.panel_builds},
                 {"built_with", o.built_with},
                 {"built_depth", o.built_depth},
                 {"build_ms", o.build_ms},
                 {"nodes", o.nodes},
                 {"bytes", o.bytes},
                 {"show_level", o.show_level},
                 {"level", o.level},
                 {"wire_boxes", o.wire_boxes},
                 {"note", o.note},
                 {"build_mode", o.build_mode == 0 ? "at-once" : o.build_mode == 1 ? "one-thread" : "frame-time"},
                 {"building", o.building},
                 {"build_frames", o.build_frames}};
  j["render"] = {{"mode", r.mode},
                 {"iso", v.iso},
                 {"clip_percent", v.clip_percent},
                 {"cpu", v.cpu},
                 {"rotation", {v.rotation_x, v.rotation_y}},
                 {"builds", r.render_builds},
                 {"ready_level", v.ready_level},
                 {"levels", v.levels},
                 {"rotation_adaptation",
                  {{"measured", v.rotation_measured},
                   {"angle", v.measured_angle},
                   {"gap_fraction", v.gap_fraction},
                   {"overlap_fraction", v.overlap_fraction},
                   {"rotate_ms", v.rotate_ms},
                   {"rebuild_ms", v.rebuild_ms}}}};
  if (r.animation) {
    const ui::AnimationPanelState& a = *r.animation;
    j["animation"] = {{"frames", a.frames},         {"current", a.current},
                      {"playing", a.playing},       {"fps", a.fps},
                      {"frames_shown", r.frames_shown}, {"octrees_ready", a.octrees_ready},
                      {"octrees_built", r.octrees_built}, {"octrees_from", a.octrees_from},
                      {"note", a.note}};
  }
  nlohmann::json points = nlohmann::json::array();
  for (const voxel::ControlPoint& p : tf.points) points.push_back({{"x", p.x}, {"rgba", {p.rgba.r, p.rgba.g, p.rgba.b, p.rgba.a}}});
  j["transfer_function"] = {{"points", points}, {"selected", tf.selected}, {"channel", tf.channel}, {"name", tf.name}, {"note", tf.note}};
  nlohmann::json w = nlohmann::json::object();
  for (const auto& [name, rect] : widgets) w[name] = {rect.x, rect.y, rect.w, rect.h};
  j["widgets"] = w;
  return j;
}

}  // namespace rubble::modes
