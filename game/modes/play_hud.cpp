#include "modes/play_hud.hpp"

#include <imgui.h>

namespace rubble::modes {

const std::vector<std::string>& play_controls() {
  static const std::vector<std::string> lines{
      "mouse: look (Tab frees the pointer, Esc too)", "WASD: walk, Space: jump, Ctrl: crouch",
      "left click: use the tool, right: drop", "1 gun, 2 grenade, 3 carve brush, 4 grab",
      "wheel: tool size (orbit camera: zoom)", "C: first person / orbit camera",
      "R: restart, P: pause, T: slow motion", "I: inspect the object you aim at", "B: blast where you aim, Esc: quit"};
  return lines;
}

nlohmann::json inspection_json(const std::optional<runtime::ObjectInspection>& o) {
  if (!o) return nullptr;
  return {{"name", o->name},         {"kind", o->kind},   {"dims", {o->dims.x, o->dims.y, o->dims.z}},
          {"voxels", o->voxels},     {"nodes", o->nodes}, {"bytes", o->bytes},
          {"depth", o->depth},       {"ready_level", o->ready_level},
          {"collision_boxes", o->collision_boxes}, {"last_build_ms", o->last_build_ms},
          {"volume_version", o->volume_version},   {"octree_version", o->octree_version},
          {"complete", o->complete},               {"builds", o->builds}};
}

void inspector_panel(const std::optional<runtime::ObjectInspection>& o, bool centred) {
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  if (centred)
    ImGui::SetNextWindowPos(ImVec2(0.5f * display.x, 8.0f), ImGuiCond_FirstUseEver, ImVec2(0.5f, 0.0f));
  else
    ImGui::SetNextWindowPos(ImVec2(display.x - 8.0f, 8.0f), ImGuiCond_FirstUseEver, ImVec2(1.0f, 0.0f));
  ImGui::SetNextWindowBgAlpha(0.8f);
  ImGui::Begin("Inspector (I)", nullptr, ImGuiWindowFlags_AlwaysAutoResize);
  if (!o) {
    ImGui::TextUnformatted("aim at an object");
  } else {
    ImGui::Text("%s (%s)", o->name.empty() ? "object" : o->name.c_str(), o->kind.empty() ? "static" : o->kind.c_str());
    ImGui::Text("%d x %d x %d voxels of %.3f %s, %llu filled", o->dims.x, o->dims.y, o->dims.z, o->voxel_size_m,
                o->spacing_unit, static_cast<unsigned long long>(o->voxels));
    ImGui::Text("volume version %llu", static_cast<unsigned long long>(o->volume_version));
    if (o->has_octree)
      ImGui::Text("octree of version %llu: depth %d, nodes ready to level %d%s\n%zu nodes, %zu bricks, %.1f KiB",
                  static_cast<unsigned long long>(o->octree_version), o->depth, o->ready_level,
                  o->complete ? " (complete)" : " (refining)", o->nodes, o->bricks, static_cast<double>(o->bytes) / 1024.0);
    else
      ImGui::TextUnformatted("no octree level published yet");
    ImGui::Text("last build %.2f ms (queued to complete), %llu builds, %zu in flight", o->last_build_ms,
                static_cast<unsigned long long>(o->builds), o->builds_in_flight);
    if (o->kind == "volume")
      ImGui::TextUnformatted("no collision boxes (the viewer has no physics)");
    else
      ImGui::Text("collision boxes %zu", o->collision_boxes);
  }
  ImGui::End();
}

std::string play_hud(const runtime::Game& game, const runtime::PlayerTools& tools, const HudState& state,
                     const std::vector<std::string>& scenes) {
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  if (state.first_person) {  // the crosshair: what the tools aim at
    ImDrawList* draw = ImGui::GetForegroundDrawList();
    const ImVec2 c(display.x * 0.5f, display.y * 0.5f);
    const ImU32 colour = IM_COL32(255, 255, 255, 220);
    draw->AddLine(ImVec2(c.x - 9, c.y), ImVec2(c.x - 3, c.y), colour, 2.0f);
    draw->AddLine(ImVec2(c.x + 3, c.y), ImVec2(c.x + 9, c.y), colour, 2.0f);
    draw->AddLine(ImVec2(c.x, c.y - 9), ImVec2(c.x, c.y - 3), colour, 2.0f);
    draw->AddLine(ImVec2(c.x, c.y + 3), ImVec2(c.x, c.y + 9), colour, 2.0f);
  }
  ImGui::SetNextWindowPos(ImVec2(8.0f, display.y - 8.0f), ImGuiCond_Always, ImVec2(0.0f, 1.0f));
  ImGui::SetNextWindowBgAlpha(0.65f);
  ImGui::Begin("##hud", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoFocusOnAppearing |
                   ImGuiWindowFlags_NoNav);
  ImGui::TextUnformatted(tools.hud_line(game).c_str());
  const runtime::DebrisStats& d = game.debris();
  ImGui::Text("%s%s%s camera  |  debris %zu/%zu  grenades %zu  bodies %zu", state.paused ? "PAUSED  " : "",
              state.slow_motion ? "SLOW x0.25  " : "", state.first_person ? "first-person" : "orbit", d.live,
              runtime::DebrisParticles::kCap, tools.grenades_live(), game.counters().max_bodies);
  if (!state.message.empty()) ImGui::TextColored(ImVec4(1.0f, 0.6f, 0.3f, 1.0f), "%s", state.message.c_str());
  if (state.first_person && !state.mouse_captured) ImGui::TextUnformatted("pointer free: Tab to look around again");
  std::string picked;
  if (ImGui::CollapsingHeader("controls and scenes")) {
    for (const std::string& line : play_controls()) ImGui::BulletText("%s", line.c_str());
    ImGui::Separator();
    const std::string current = game.scene().name;
    ImGui::SetNextItemWidth(160.0f);
    if (ImGui::BeginCombo("scene", current.c_str())) {
      for (const std::string& s : scenes)
        if (ImGui::Selectable(s.c_str(), s == current)) picked = s;
      ImGui::EndCombo();
    }
  }
  ImGui::End();
  return picked;
}

}  // namespace rubble::modes
