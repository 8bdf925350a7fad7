#include "tasks_panel.hpp"

#include <imgui_stdlib.h>

#include <algorithm>
#include <cmath>

#include "panel_widgets.hpp"

namespace ta::app {
namespace {

const LearnerKind kTrainable[] = {LearnerKind::Exact, LearnerKind::Eql, LearnerKind::Stream, LearnerKind::Model};
const char* const kTrainableLabels[] = {"exact (solver)", "eql (extended Q-learning)", "stream (all tasks, one stream)", "model (model-based)"};

std::string speed_label(double steps_per_second) { return steps_per_second <= 0 ? "full speed" : thousands(static_cast<long>(steps_per_second)) + " steps/s"; }

void base_task_table(const MapContent& s, const MapEditing& e, Commands& out) {
  const GridMap& m = s.world()->map();
  const BaseTasks& b = s.bases();
  if (!ImGui::BeginTable("bases", 3, ImGuiTableFlags_RowBg)) return;
  ImGui::TableSetupColumn("name", ImGuiTableColumnFlags_WidthFixed, ImGui::CalcTextSize("MMMMMM").x);
  ImGui::TableSetupColumn("goals", ImGuiTableColumnFlags_WidthStretch);
  ImGui::TableSetupColumn("remove", ImGuiTableColumnFlags_WidthFixed, ImGui::CalcTextSize("remove").x + 2 * ImGui::GetStyle().FramePadding.x);
  for (std::size_t i = 0; i < b.names.size(); ++i) {
    ImGui::PushID(static_cast<int>(i));
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    const bool editing = e.tool == EditTool::AssignGoals && e.base == i;
    if (ImGui::Selectable(b.names[i].c_str(), editing)) out.push(cmd::SetTool{editing ? EditTool::None : EditTool::AssignGoals, i});
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("click, then click goals on the Map view to add or remove them");
    ImGui::TableNextColumn();
    // as many goals as fit on the line, then how many there are
    const float room = ImGui::GetContentRegionAvail().x;
    std::size_t most = 12;
    while (most > 1 && ImGui::CalcTextSize(goal_list(m, b.sets[i], most).c_str()).x > room) --most;
    ImGui::TextUnformatted(goal_list(m, b.sets[i], most).c_str());
    if (ImGui::IsItemHovered() && b.sets[i].count() > most) ImGui::SetTooltip("%s", goal_list(m, b.sets[i], 64).c_str());
    ImGui::TableNextColumn();
    if (ImGui::SmallButton("remove")) out.push(cmd::RemoveTask{i});
    ImGui::PopID();
  }
  ImGui::EndTable();
}

// The bar: the share of EVF entries already within 1e-5 of the exact ones, over every table.
void training_progress(const MapContent& s, const UiContext& ui) {
  const JobStatus& st = ui.training;
  const auto t = s.trained();
  const bool exact = st.title == "train exact" || (t && t->learner == LearnerKind::Exact);
  std::string text = "exact EVFs from the solver";
  if (!exact || st.active()) {
    std::string eta;
    if (st.state == JobState::Running && st.fraction > 0.02 && st.fraction < 1 && st.seconds > 0.5)
      eta = ", about " + std::to_string(static_cast<long>(std::ceil(st.seconds * (1 - st.fraction) / st.fraction))) + " s left";
    char line[200];
    std::snprintf(line, sizeof line, "%s · %.0f%% of entries converged · %s steps%s", job_state_name(st.state), 100 * std::max(0.0, st.fraction),
                  thousands(st.samples).c_str(), eta.c_str());
    text = line;
  }
  progress_bar(st.fraction, "");
  ui.remember("progress");
  ImGui::TextWrapped("%s", text.c_str());
  if (!st.detail.empty() && !(exact && !st.active())) ImGui::TextWrapped("%s", st.detail.c_str());
  if (st.active() && st.samples_per_second > 0) ImGui::TextDisabled("%s steps/s, %.1f s so far (pauses excluded)", thousands(static_cast<long>(st.samples_per_second)).c_str(), st.seconds);
  if (t) {
    const std::string state = t->finished ? (t->converged ? "converged" : "not converged") : st.state == JobState::Cancelled ? "cancelled, partly learned" : "live";
    wrapped_disabled("EVFs on screen: " + t->source + (t->learner == LearnerKind::Exact ? "" : ", " + thousands(t->samples) + " steps") + " (" + state + ")");
  }
}

}  // namespace

LearnerKind trainable_learner(int index) { return kTrainable[std::clamp(index, 0, 3)]; }
int trainable_index(LearnerKind k) {
  for (int i = 0; i < 4; ++i)
    if (kTrainable[i] == k) return i;
  return 0;
}

void TrainingControls::draw(const MapContent& s, const UiContext& ui, Commands& out) {
  ImGui::SetNextItemWidth(230 * ui.ui_scale);
  ImGui::Combo("learner", &learner, kTrainableLabels, 4);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("the learner for Train; it shows the one that made the EVFs on screen");
  ImGui::SetNextItemWidth(110 * ui.ui_scale);
  ImGui::InputInt("seed", &seed);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(140 * ui.ui_scale);
  if (ImGui::BeginCombo("speed", speed_label(speeds[static_cast<std::size_t>(speed)]).c_str())) {
    for (std::size_t i = 0; i < speeds.size(); ++i)
      if (ImGui::Selectable(speed_label(speeds[i]).c_str(), static_cast<int>(i) == speed)) out.push(cmd::SetSpeed{static_cast<int>(i)});
    ImGui::EndCombo();
  }
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("slow learning down to watch the EVFs form; applies at once, also while training");
  const JobStatus& st = ui.training;
  if (ImGui::Button("Train")) out.push(cmd::Train{trainable_learner(learner)});
  ui.remember("train-button");
  ImGui::SameLine();
  ImGui::BeginDisabled(!st.active());
  if (st.state == JobState::Paused ? ImGui::Button("Resume") : ImGui::Button("Pause"))
    st.state == JobState::Paused ? out.push(cmd::ResumeTraining{}) : out.push(cmd::PauseTraining{});
  ui.remember("pause-button");
  ImGui::EndDisabled();
  ImGui::SameLine();
  // a demo's single step: one chunk of the chosen speed, paused before and after
  const long chunk = step_chunk(speeds[static_cast<std::size_t>(speed)]);
  const bool can_step = st.state == JobState::Paused || (!st.active() && trainable_learner(learner) != LearnerKind::Exact);
  ImGui::BeginDisabled(!can_step);
  if (ImGui::Button("Step")) out.push(cmd::StepTraining{});
  ui.remember("step-training");
  ImGui::EndDisabled();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) ImGui::SetTooltip("learn %s more steps, then pause (Pause first, or start paused)", thousands(chunk).c_str());
  ImGui::SameLine();
  ImGui::BeginDisabled(!st.active());
  if (ImGui::Button("Cancel")) out.push(cmd::CancelTraining{});
  ui.remember("cancel-button");
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(!s.trained());
  if (ImGui::Button("Save...")) out.push(cmd::OpenDialog{cmd::Dialog::SaveModels});
  ImGui::EndDisabled();
  ImGui::SameLine();
  if (ImGui::Button("Load...")) out.push(cmd::OpenDialog{cmd::Dialog::LoadModels});
  training_progress(s, ui);
}

void TasksPanel::draw(const MapContent& s, const MapEditing& e, const UiContext& ui, Commands& out) {
  if (!ImGui::Begin("Base tasks")) {
    ImGui::End();
    return;
  }
  const GridMap& m = s.world()->map();
  base_task_table(s, e, out);
  ImGui::SetNextItemWidth(90 * ui.ui_scale);
  ImGui::InputText("##newname", &new_name);
  ImGui::SameLine();
  if (ImGui::Button("Add task")) out.push(cmd::AddTask{new_name});
  ImGui::SameLine();
  if (ImGui::Button("Minimal set")) out.push(cmd::UseGenerators{});
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("ceil(log2 |G|) = %d base tasks that generate all 2^|G| tasks", static_cast<int>(std::ceil(std::log2(std::max<std::size_t>(2, m.goals.size())))));
  if (!problem.empty()) problem_text({problem});
  if (!s.lattice().separates_all_goals())
    wrapped({0.7f, 0.4f, 0.0f, 1}, "These base tasks separate " + std::to_string(s.lattice().classes().size()) + " classes of the " + std::to_string(m.goals.size()) +
                                       " goals: only tasks that treat the goals of a class alike are expressible (Minimal set separates them all).");
  ImGui::Separator();
  training.draw(s, ui, out);
  ImGui::End();
}

}  // namespace ta::app
