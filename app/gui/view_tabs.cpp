#include "view_tabs.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <iterator>

#include "canonical.hpp"
#include "panel_widgets.hpp"

namespace ta::app {

void LawsTab::follow(const UiContext& ui) {
  const auto& l = ui.laws;
  if (!l || shown == ui.laws_version) return;
  // new results: show the worst law first
  shown = ui.laws_version;
  reveal = true;
  row = 0;
  for (std::size_t i = 0; i < l->report.laws.size(); ++i)
    if (l->report.laws[i].max_error > l->report.laws[row].max_error) row = i;
}

void LawsTab::draw(const MapContent& s, const UiContext& ui, Commands& out, const ViewFigure& map, FigureArea& area) {
  const auto t = s.trained();
  const auto& l = ui.laws;
  const bool current = l && t && l->world == s.world() && l->generation == t->generation;
  // checked again whenever finished EVFs are new
  if (t && t->finished && !ui.analysis.active() && checked != s.result_version() && !current) {
    checked = s.result_version();
    out.push(cmd::CheckLaws{});
  } else if (t && t->finished && current) {
    checked = s.result_version();
  }
  ImGui::TextWrapped("Each law evaluated on the current EVFs (%s, slip %.2f%s): the largest |left - right| over every entry of Q̄, and the homomorphism against the exact solver.",
                     t ? t->source.c_str() : "none", s.world()->settings.slip, s.world()->settings.dense_internal ? ", dense internal reward" : "");
  if (!l || !current) {
    ImGui::TextDisabled(ui.analysis.active() ? "checking..." : "waiting for finished EVFs");
    return;
  }
  // the table beside the map when there is room for both, else above it, the full width
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  const bool beside = avail.x >= 1000 * ui.ui_scale;
  ImGui::BeginChild("lawtable", beside ? ImVec2{avail.x * 0.52f, 0} : ImVec2{0, std::floor(avail.y * 0.55f)});
  // every column stays in view at any width: the law and where it is worst wrap, the error does not
  if (ImGui::BeginTable("laws", 3, ImGuiTableFlags_RowBg | ImGuiTableFlags_Borders | ImGuiTableFlags_ScrollY | ImGuiTableFlags_SizingStretchProp)) {
    const float error_w = ImGui::CalcTextSize("largest error").x;
    ImGui::TableSetupScrollFreeze(0, 1);  // the header stays
    ImGui::TableSetupColumn("law", ImGuiTableColumnFlags_WidthStretch, 3.0f);
    ImGui::TableSetupColumn("largest error", ImGuiTableColumnFlags_WidthFixed, error_w);
    ImGui::TableSetupColumn("where", ImGuiTableColumnFlags_WidthStretch, 1.5f);
    ImGui::TableHeadersRow();
    for (std::size_t i = 0; i < l->report.laws.size(); ++i) {
      const LawResult& r = l->report.laws[i];
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      // the row is selectable over its whole (wrapped) height; the law's text is drawn over it
      const ImVec2 at = ImGui::GetCursorPos();
      const float law_h = ImGui::CalcTextSize(r.name.c_str(), nullptr, false, ImGui::GetContentRegionAvail().x).y;
      ImGui::PushID(static_cast<int>(i));
      if (ImGui::Selectable("##law", row == i, ImGuiSelectableFlags_SpanAllColumns | ImGuiSelectableFlags_AllowItemOverlap, {0, law_h})) row = i;
      ImGui::PopID();
      if (reveal && row == i) {
        ImGui::SetScrollHereY(0.5f);
        reveal = false;
      }
      ImGui::SetCursorPos(at);
      ImGui::TextWrapped("%s", r.name.c_str());
      ImGui::TableNextColumn();
      const bool broken = !r.holds();
      ImGui::TextColored(broken ? ImVec4{0.85f, 0.1f, 0.1f, 1} : ImVec4{0.1f, 0.5f, 0.1f, 1}, "%.3g", r.max_error);
      ImGui::TableNextColumn();
      ImGui::TextWrapped("%s", r.worst.c_str());
    }
    ImGui::EndTable();
  }
  ImGui::EndChild();
  if (beside) ImGui::SameLine();
  ImGui::BeginChild("lawmap");
  area.draw(map, ImGui::GetContentRegionAvail(), false, value_tip(s), ui);
  ImGui::EndChild();
}

void ExperimentsTab::draw(const MapContent& s, const UiContext& ui, Commands& out, const ViewFigure& plot, FigureArea& area) {
  const char* names[] = {"samples (thesis Fig. 4.5: steps per Four Rooms task)", "forty-goals (thesis Fig. 5.18: steps until all 2^40 tasks)"};
  ImGui::SetNextItemWidth(380 * ui.ui_scale);
  ImGui::Combo("experiment", &choice, names, 2);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(100 * ui.ui_scale);
  ImGui::InputInt("runs", &runs);
  runs = std::clamp(runs, 1, 100);
  const JobStatus& st = ui.analysis;
  const bool running = st.active() && st.title != "laws";
  ImGui::BeginDisabled(running);
  if (ImGui::Button("Run")) out.push(cmd::RunExperiment{chosen(), runs});
  ui.remember("experiment-run");
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(!running);
  if (ImGui::Button("Cancel")) out.push(cmd::CancelAnalysis{});
  ImGui::EndDisabled();
  if (running || st.state == JobState::Cancelled) progress_bar(st.fraction, std::string(job_state_name(st.state)) + "  " + st.detail);
  ImGui::TextWrapped("%s", experiment_caption(running ? st.title : ui.experiment ? ui.experiment->name : chosen()).c_str());
  area.draw(plot, ImGui::GetContentRegionAvail(), false, value_tip(s), ui);
}

namespace {

struct TourStep {
  const char* title;
  const char* text;
  const char* figure;  // a canonical figure, "" for standard vs EVFs, "live" for the content's policy
};
const TourStep kTourSteps[] = {
    {"1. Tasks are rewards at goals",
     "In Four Rooms every task shares the walls, the moves and the goals a-d; tasks differ only in what each goal pays. T rewards the top goals, "
     "L the left ones: a task is its vector of goal rewards.",
     "rewards-boolean"},
    {"2. Tasks form a Boolean algebra",
     "OR is the max of the rewards, AND the min, NOT flips desired and undesired (r_SUP + r_INF - r). With two base tasks the 16 tasks of Four Rooms "
     "form the lattice below, each with its expression.",
     "hasse-tasks"},
    {"3. Standard value functions do not compose",
     "Take the optimal Q functions of T and L and their min for T AND L: the policy is wrong from many starts, because Q(s, a) forgets which goal "
     "the value comes from. Counted below against V*.",
     ""},
    {"4. Extended value functions",
     "An EVF Q̄(s, g, a) is the value of reaching goal g specifically, for every goal: one value map per goal. Stopping at another goal costs "
     "r̄_MIN, which keeps the goals apart.",
     "evf-dsp"},
    {"5. Zero-shot composition",
     "The same operators on EVFs - max, min, Q̄_SUP + Q̄_INF - Q̄ - give the EVF of any Boolean expression with no further learning; acting "
     "greedily on it is optimal (thesis Theorem 5.2.3; Theorem 4.2.1 for acting).",
     "compose-dsp"},
    {"6. The explosion",
     "n base tasks generate 2^(2^n) tasks; ceil(log2 |G|) base tasks reach all 2^|G| of them. Forty goals: 6 generators and Q̄_SUP, then "
     "2^40 tasks for free.",
     "solvable"},
    {"7. Your turn",
     "Type an expression in Compose - (T | L) & !(T & L) - or click a node of the Hasse diagram; train the base tasks with a learner and "
     "watch the EVFs converge; add slip in Domain and open Laws to see what breaks.",
     "live"},
    {"8. Beyond the thesis: temporal tasks",
     "The thesis ends (section 6.1) with tasks in time: coffee, then the office, never a plant. The same EVFs solve them with no learning: "
     "the formula becomes an automaton, and the planner reads Q̄_SUP to choose each next goal. Open the office map and type "
     "(coffee then office) & never plant in Compose; Trajectories plays it, Automaton draws the machine.",
     "temporal-office"},
};
}  // namespace

int TourTab::step_count() { return static_cast<int>(std::size(kTourSteps)); }

void TourTab::go(int delta) { step = std::clamp(step + delta, 0, step_count() - 1); }

void TourTab::draw(const MapContent& s, const UiContext& ui, FigureArea& area) {
  const int n = step_count();
  step = std::clamp(step, 0, n - 1);
  ImGui::BeginDisabled(step == 0);
  if (ImGui::Button("< Back")) --step;
  ui.remember("tour-back");
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(step == n - 1);
  if (ImGui::Button("Next >")) ++step;
  ui.remember("tour-next");
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::Text("step %d of %d", step + 1, n);
  const TourStep& here = kTourSteps[step];
  ImGui::TextUnformatted(here.title);
  ImGui::TextWrapped("%s", here.text);
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  if (std::strcmp(here.figure, "live") == 0) {
    area.draw(policy_view(s), avail, false, value_tip(s), ui);
    return;
  }
  if (!*here.figure) {
    if (!standard) standard = standard_vs_evf_view();
    area.draw(*standard, avail, false, value_tip(s), ui);
    return;
  }
  auto built = figures.find(here.figure);
  if (built == figures.end()) {
    const figures::CanonicalFigure* c = figures::find_canonical(here.figure);
    if (!c) return;
    built = figures.emplace(here.figure, c->build()).first;
    built->second.keep_aspect = !built->second.reflows;  // the thesis figures are composed for their proportions
  }
  area.draw(built->second, avail, false, value_tip(s), ui);
}

}  // namespace ta::app
