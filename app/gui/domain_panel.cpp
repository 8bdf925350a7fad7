#include "domain_panel.hpp"

#include <algorithm>
#include <filesystem>

#include "problem/map_catalog.hpp"
#include "panel_widgets.hpp"

namespace ta::app {
namespace {

void map_chooser(const MapContent& s, const UiContext& ui, Commands& out) {
  const auto names = shipped_map_names();
  ImGui::SetNextItemWidth(200 * ui.ui_scale);
  // a shipped map by its name, a map file by its file name
  const std::string origin = s.map_origin();
  const bool shipped = std::find(names.begin(), names.end(), origin) != names.end();
  const std::string file = std::filesystem::path(origin).filename().string(), name = s.world()->map().name;
  const std::string shown = (shipped ? origin : name.empty() || name == file ? file : name + " (" + file + ")") + (s.edited() ? " (edited)" : "");
  if (ImGui::BeginCombo("map", shown.c_str())) {
    for (const auto& n : names)
      if (ImGui::Selectable(n.c_str(), n == origin)) out.push(cmd::OpenShipped{n});
    ImGui::EndCombo();
  }
  ui.remember("map-combo");
  ImGui::SameLine();
  if (ImGui::Button("Open file...")) out.push(cmd::OpenDialog{cmd::Dialog::Open});
  const GridDomain& d = s.world()->domain;
  wrapped_disabled(std::to_string(d.map().rows) + " x " + std::to_string(d.map().cols) + ", " + std::to_string(d.state_count()) + " states, " +
                   std::to_string(d.goal_count()) + " goals, diameter " + std::to_string(d.diameter()));
  problem_text(s.map_problem());
}

void edit_tools(const MapEditing& e, Commands& out) {
  ImGui::TextUnformatted("Edit on the Map view:");
  int tool = static_cast<int>(e.tool);
  ImGui::RadioButton("no tool (pick goals)", &tool, static_cast<int>(EditTool::None));
  ImGui::SameLine();
  ImGui::RadioButton("walls", &tool, static_cast<int>(EditTool::Wall));
  ImGui::SameLine();
  ImGui::RadioButton("goals", &tool, static_cast<int>(EditTool::Goal));
  if (tool != static_cast<int>(e.tool)) out.push(cmd::SetTool{static_cast<EditTool>(tool)});
}

// The reward settings of the task class being edited.
void reward_fields(WorldSettings& w, float ui_scale) {
  int cls = w.task_class == TaskClass::Dsp ? 0 : 1;
  ImGui::RadioButton("shortest path (DSP)", &cls, 0);
  ImGui::SameLine();
  ImGui::RadioButton("discounted", &cls, 1);
  w.task_class = cls == 0 ? TaskClass::Dsp : TaskClass::Discounted;
  ImGui::SetNextItemWidth(120 * ui_scale);
  ImGui::InputDouble("r_U (desired goal)", &w.r_full, 0.1, 1.0, "%.3f");
  if (w.task_class == TaskClass::Dsp) {
    ImGui::SetNextItemWidth(120 * ui_scale);
    ImGui::InputDouble("r_∅ (other goal)", &w.r_empty, 0.1, 1.0, "%.3f");
    ImGui::SetNextItemWidth(120 * ui_scale);
    ImGui::InputDouble("step reward", &w.step, 0.01, 0.1, "%.3f");
  } else {
    ImGui::SetNextItemWidth(120 * ui_scale);
    ImGui::InputDouble("γ", &w.gamma, 0.01, 0.05, "%.3f");
  }
  float slip = static_cast<float>(w.slip);
  ImGui::SetNextItemWidth(160 * ui_scale);
  if (ImGui::SliderFloat("slip", &slip, 0.0f, static_cast<float>(kMaxSlip), "%.2f")) w.slip = slip;
  ImGui::Checkbox("dense internal reward (thesis 5.5.1)", &w.dense_internal);
}

}  // namespace

void DomainPanel::draw(const MapContent& s, const MapEditing& e, const UiContext& ui, Commands& out) {
  if (!ImGui::Begin("Domain")) {
    ImGui::End();
    return;
  }
  map_chooser(s, ui, out);
  // the second domain: pictures and networks (thesis 4.4.2)
  if (ImGui::Button("Object game (pixels, networks)")) out.push(cmd::OpenGame{game::Setting::Dsp});
  ui.remember("open-game");
  edit_tools(e, out);
  reward_fields(edit, ui.ui_scale);
  const std::string problem = settings_problem(edit);
  if (!problem.empty()) problem_text({problem});
  const bool changed = !(edit == s.world()->settings);
  ImGui::BeginDisabled(!changed || !problem.empty());
  if (ImGui::Button("Apply settings")) out.push(cmd::ApplySettings{edit});
  ImGui::EndDisabled();
  ui.remember("apply-settings");
  if (changed) {
    ImGui::SameLine();
    if (ImGui::Button("Revert")) edit = s.world()->settings;
  }
  ImGui::End();
}

}  // namespace ta::app
