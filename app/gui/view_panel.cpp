#include "view_panel.hpp"

#include <imgui.h>

namespace ta::app {

ViewPanel::Key ViewPanel::key(const MapContent& s, const MapEditing& e, const UiContext& ui) const {
  return {view, s.result_version(), ui.laws_version, ui.experiment_version, ui.temporal ? ui.temporal_version : 0, ui.analysis.active() && ui.analysis.title != "laws", e,
          laws.row, player.shown, s.picked(), s.starts(), s.map_problem().cell};
}

ViewFigure ViewPanel::build(const MapContent& s, const MapEditing& e, const UiContext& ui, const Key& k) {
  switch (view) {
    case View::Map: return map_view(s, e);
    case View::Evf: return evf_view(s);
    case View::Actions: return actions_view(s);
    case View::Policy: return policy_view(s);
    case View::Trajectories: return trajectories_view(s, player.shown, &player.longest, ui.temporal.get());
    case View::Automaton: return automaton_view(s, ui.temporal.get());
    case View::Rewards: return rewards_view(s);
    case View::Table: return table_view(s);
    case View::Hasse: return hasse_view(s);
    case View::Laws:
      return ui.laws && ui.laws->world == s.world() ? laws_map_view(s, ui.laws->report, laws.row) : message_figure("laws", "Checking the laws...");
    case View::Experiments:
      // a running experiment clears the previous figure
      if (k.experiment_running) return message_figure("experiments", "Running the experiment: its figure appears when every run is done.");
      return ui.experiment ? experiment_view(*ui.experiment) : message_figure("experiments", "Run an experiment above.");
    case View::Tour: break;
  }
  return message_figure("tour", "Tour");
}

const ViewFigure& ViewPanel::figure(const MapContent& s, const MapEditing& e, const UiContext& ui) {
  // asked between frames (Export, tests), the laws may be newer than the last frame showed: the
  // worst law is selected for them first, as a frame would, so the map is of the row lit
  if (view == View::Laws) laws.follow(ui);
  const Key k = key(s, e, ui);
  if (!figure_ || key_ != k) {
    figure_ = build(s, e, ui, k);
    key_ = k;
  }
  return *figure_;
}

void ViewPanel::tabs(const UiContext& ui) {
  // tabs keep their names readable and scroll when the window is narrow
  if (!ImGui::BeginTabBar("views", ImGuiTabBarFlags_FittingPolicyScroll)) return;
  for (View v : kViews) {
    const bool force = select_tab && v == view;
    if (ImGui::BeginTabItem(view_label(v), nullptr, force ? ImGuiTabItemFlags_SetSelected : 0)) {
      if (!select_tab) view = v;
      ImGui::EndTabItem();
    }
    ui.remember(std::string("tab-") + view_name(v));
  }
  select_tab = false;
  ImGui::EndTabBar();
}

void ViewPanel::state_banner(const MapContent& s, const UiContext& ui, Commands& out) const {
  // say plainly when what is drawn comes from EVFs that are not (yet) learned
  const auto t = s.trained();
  if (!t || t->finished || view == View::Tour || view == View::Experiments) return;
  if (ui.training.active()) {
    if (ui.training.state == JobState::Paused)
      ImGui::TextColored({0.1f, 0.35f, 0.7f, 1}, "Paused after %ld steps: the EVFs shown are partly learned. Resume, or Step to learn one chunk more.", t->samples);
    else
      ImGui::TextColored({0.1f, 0.35f, 0.7f, 1}, "Live: the EVFs are being learned (%ld steps so far); the view follows them.", t->samples);
    return;
  }
  ImGui::PushStyleColor(ImGuiCol_Text, ImVec4{0.75f, 0.35f, 0.0f, 1});
  ImGui::TextWrapped("These EVFs are only partly learned: training stopped after %ld steps, so the values, policies and compositions shown here are not yet optimal.", t->samples);
  ImGui::PopStyleColor();
  if (ImGui::Button("Use the exact EVFs")) out.push(cmd::Train{LearnerKind::Exact});
  ui.remember("use-exact");
  ImGui::SameLine();
  if (ImGui::Button("Train again")) out.push(cmd::Train{std::nullopt});
}

void ViewPanel::clicked(const MapContent& s, const MapEditing& e, const FigureInput& in, const ViewFigure& f, Commands& out) {
  if (in.node >= 0 && static_cast<std::size_t>(in.node) < f.node_expressions.size()) {
    const std::string& e = f.node_expressions[static_cast<std::size_t>(in.node)];
    out.push(cmd::Compose{e, true, "composed " + e + (f.hasse ? " from the lattice" : " from the table")});
  }
  if (!in.cell) return;
  if (e.tool != EditTool::None) {
    out.push(cmd::EditCell{*in.cell, in.drag});
    return;
  }
  if (in.drag) return;
  if (view == View::Trajectories) {
    out.push(cmd::AddStart{*in.cell});
  } else if (const int goal = s.world()->map().goal_at(*in.cell); goal >= 0) {
    GoalSet p = s.picked();
    const auto g = static_cast<std::size_t>(goal);
    p.contains(g) ? p.erase(g) : p.insert(g);
    out.push(cmd::SetPicked{p});
  }
}

void ViewPanel::draw(const MapContent& s, const MapEditing& e, const UiContext& ui, Commands& out) {
  begin_view_window(ui);
  if (!ui.presenting) tabs(ui);
  state_banner(s, ui, out);
  if (view == View::Laws) {
    laws.draw(s, ui, out, figure(s, e, ui), area_);
  } else if (view == View::Experiments) {
    experiments.draw(s, ui, out, figure(s, e, ui), area_);
  } else if (view == View::Tour) {
    tour.draw(s, ui, area_);
  } else {
    if (view == View::Trajectories) player.draw_controls(ui, out, "click cells to add start states (up to 4); Space plays / pauses");
    const ViewFigure& f = figure(s, e, ui);
    clicked(s, e, area_.draw(f, ImGui::GetContentRegionAvail(), true, value_tip(s), ui), f, out);
  }
  ImGui::End();
}

}  // namespace ta::app
