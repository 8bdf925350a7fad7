#pragma once
// Small ImGui pieces the panels share: inline problems, wrapped coloured text, goal lists.
#include <imgui.h>

#include <string>

#include "problem/grid_map.hpp"
#include "support/goal_set.hpp"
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

inline std::string thousands(long n) {
  std::string s = std::to_string(n);
  for (int i = static_cast<int>(s.size()) - 3; i > (n < 0 ? 1 : 0); i -= 3) s.insert(static_cast<std::size_t>(i), ",");
  return s;
}

}  // namespace ta::app
