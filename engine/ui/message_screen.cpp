#include "rubble/ui/message_screen.hpp"

#include <imgui.h>

#include <algorithm>

namespace rubble::ui {

void message_screen(const std::string& title, const std::string& text, bool cross) {
  const ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos(ImVec2(0, 0));
  ImGui::SetNextWindowSize(io.DisplaySize);
  ImGui::PushStyleColor(ImGuiCol_WindowBg, ImVec4(0.5f, 0.5f, 0.5f, 1.0f));  // mid grey, as between stimuli
  ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(0.0f, 0.0f, 0.0f, 1.0f));
  ImGui::Begin("##perceive", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
                   ImGuiWindowFlags_NoBringToFrontOnFocus | ImGuiWindowFlags_NoInputs);
  const float wrap = io.DisplaySize.x * 0.7f;
  if (!title.empty() || !text.empty()) {
    const ImVec2 size = ImGui::CalcTextSize((title + "\n\n" + text).c_str(), nullptr, false, wrap);
    ImGui::SetCursorPos(ImVec2((io.DisplaySize.x - std::min(size.x, wrap)) * 0.5f, (io.DisplaySize.y - size.y) * 0.5f));
    ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + wrap);
    ImGui::TextUnformatted(title.c_str());
    ImGui::Spacing();
    ImGui::Spacing();
    ImGui::TextUnformatted(text.c_str());
    ImGui::PopTextWrapPos();
  }
  if (cross) {
    const ImVec2 c(io.DisplaySize.x * 0.5f, io.DisplaySize.y * 0.5f);
    const float r = std::max(6.0f, io.DisplaySize.y * 0.02f);
    ImDrawList* d = ImGui::GetWindowDrawList();
    d->AddLine(ImVec2(c.x - r, c.y), ImVec2(c.x + r, c.y), IM_COL32(0, 0, 0, 255), 2.0f);
    d->AddLine(ImVec2(c.x, c.y - r), ImVec2(c.x, c.y + r), IM_COL32(0, 0, 0, 255), 2.0f);
  }
  ImGui::End();
  ImGui::PopStyleColor(2);
}

}  // namespace rubble::ui
