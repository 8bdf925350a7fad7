#pragma once
// Small ImGui pieces the panels share: inline problems, wrapped coloured text, goal lists.
#include <imgui.h>

#include <cstdio>
#include <string>

#include "problem/grid_map.hpp"
#include "support/goal_set.hpp"
#include "support/numbers_text.hpp"
#include "map_content.hpp"

namespace ta::app {

inline const ImVec4 kErrorColour{0.85f, 0.1f, 0.1f, 1};

// Wrapped text in a colour (ImGui's coloured text does not wrap).
inline void wrapped(ImVec4 colour, const std::string& text) {
  ImGui::PushStyleColor(ImGuiCol_Text, colour);
  ImGui::TextWrapped("%s", text.c_str());
  ImGui::PopStyleColor();
}
inline void wrapped_disabled(const std::string& text) { wrapped(ImGui::GetStyle().Colors[ImGuiCol_TextDisabled], text); }
inline void problem_text(const Problem& p) {
  if (!p.empty()) wrapped(kErrorColour, p.message);
}

// The goals' labels, at most `most` of them, then how many there are.
inline std::string goal_list(const GridMap& m, const GoalSet& s, std::size_t most = 12) {
  std::string out;
  std::size_t shown = 0;
  for (std::size_t g : s.members()) {
    if (++shown > most) {
      out += " … (" + std::to_string(s.count()) + " goals)";
      break;
    }
    out += (out.empty() ? "" : " ") + m.goal_label(g);
  }
  return out.empty() ? "(no goals)" : out;
}

// The next item goes beside the last one when `width` more fits in the panel, else below it.
inline void same_line_if_fits(float width) {
  const float right = ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x;
  if (ImGui::GetItemRectMax().x + ImGui::GetStyle().ItemSpacing.x + width <= right) ImGui::SameLine();
}

// Small buttons in a row that wraps onto as many lines as the panel needs, so none is cut off.
class ButtonFlow {
 public:
  bool button(const char* label) {
    if (!first_) same_line_if_fits(ImGui::CalcTextSize(label).x + 2 * ImGui::GetStyle().FramePadding.x);
    first_ = false;
    return ImGui::SmallButton(label);
  }

 private:
  bool first_ = true;
};

// A progress bar that carries only its percentage (a longer text in it would be cut at both
// ends), with what it stands for wrapped beneath.
inline void progress_bar(double fraction, const std::string& text) {
  const float f = static_cast<float>(fraction < 0 ? 0 : fraction > 1 ? 1 : fraction);
  char percent[16];
  std::snprintf(percent, sizeof percent, "%.0f%%", 100.0f * f);
  ImGui::ProgressBar(f, {-1, 0}, percent);
  if (!text.empty()) ImGui::TextWrapped("%s", text.c_str());
}


}  // namespace ta::app
