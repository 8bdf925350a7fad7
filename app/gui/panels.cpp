// The left column: Domain, Base tasks and Compose.
#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <filesystem>

#include "app.hpp"
#include "learning.hpp"
#include "map_catalog.hpp"

namespace ta::app {
namespace {

const LearnerKind kTrainable[] = {LearnerKind::Exact, LearnerKind::Eql, LearnerKind::Stream, LearnerKind::Model};
const char* const kTrainableLabels[] = {"exact (solver)", "eql (extended Q-learning)", "stream (all tasks, one stream)", "model (model-based)"};

void problem_text(const Problem& p) {
  if (p.empty()) return;
  ImGui::PushStyleColor(ImGuiCol_Text, ImVec4{0.85f, 0.1f, 0.1f, 1});
  ImGui::TextWrapped("%s", p.message.c_str());
  ImGui::PopStyleColor();
}

std::string goal_list(const GridMap& m, const GoalSet& s, std::size_t most = 12) {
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

// Wrapped text in a colour (ImGui's coloured text does not wrap).
void wrapped(ImVec4 colour, const std::string& text) {
  ImGui::PushStyleColor(ImGuiCol_Text, colour);
  ImGui::TextWrapped("%s", text.c_str());
  ImGui::PopStyleColor();
}

void wrapped_disabled(const std::string& text) { wrapped(ImGui::GetStyle().Colors[ImGuiCol_TextDisabled], text); }

}  // namespace

void App::domain_panel() {
  if (!ImGui::Begin("Domain")) {
    ImGui::End();
    return;
  }
  const auto names = shipped_map_names();
  ImGui::SetNextItemWidth(200 * ui_scale_);
  // a shipped map by its name, a map file by its file name
  const std::string origin = session_.map_origin();
  const bool shipped = std::find(names.begin(), names.end(), origin) != names.end();
  const std::string shown = (shipped ? origin : std::filesystem::path(origin).filename().string()) + (session_.edited() ? " (edited)" : "");
  if (ImGui::BeginCombo("map", shown.c_str())) {
    for (const auto& n : names)
      if (ImGui::Selectable(n.c_str(), n == origin)) open_shipped(n);
    ImGui::EndCombo();
  }
  remember("map-combo");
  ImGui::SameLine();
  if (ImGui::Button("Open file..."))
    ask_open();
  const GridDomain& d = session_.world()->domain;
  wrapped_disabled(std::to_string(d.map().rows) + " x " + std::to_string(d.map().cols) + ", " + std::to_string(d.state_count()) + " states, " +
                   std::to_string(d.goal_count()) + " goals, diameter " + std::to_string(d.diameter()));
  problem_text(session_.map_problem());

  ImGui::TextUnformatted("Edit on the Map view:");
  int tool = static_cast<int>(session_.tool);
  ImGui::RadioButton("no tool (pick goals)", &tool, static_cast<int>(EditTool::None));
  ImGui::SameLine();
  ImGui::RadioButton("walls", &tool, static_cast<int>(EditTool::Wall));
  ImGui::SameLine();
  ImGui::RadioButton("goals", &tool, static_cast<int>(EditTool::Goal));
  if (tool != static_cast<int>(session_.tool)) {
    session_.tool = static_cast<EditTool>(tool);
    if (session_.tool != EditTool::None) select_view(View::Map);
  }

  WorldSettings& w = settings_edit_;
  int cls = w.task_class == TaskClass::Dsp ? 0 : 1;
  ImGui::RadioButton("shortest path (DSP)", &cls, 0);
  ImGui::SameLine();
  ImGui::RadioButton("discounted", &cls, 1);
  w.task_class = cls == 0 ? TaskClass::Dsp : TaskClass::Discounted;
  ImGui::SetNextItemWidth(120 * ui_scale_);
  ImGui::InputDouble("r_U (desired goal)", &w.r_full, 0.1, 1.0, "%.3f");
  if (w.task_class == TaskClass::Dsp) {
    ImGui::SetNextItemWidth(120 * ui_scale_);
    ImGui::InputDouble("r_∅ (other goal)", &w.r_empty, 0.1, 1.0, "%.3f");
    ImGui::SetNextItemWidth(120 * ui_scale_);
    ImGui::InputDouble("step reward", &w.step, 0.01, 0.1, "%.3f");
  } else {
    ImGui::SetNextItemWidth(120 * ui_scale_);
    ImGui::InputDouble("γ", &w.gamma, 0.01, 0.05, "%.3f");
  }
  float slip = static_cast<float>(w.slip);
  ImGui::SetNextItemWidth(160 * ui_scale_);
  if (ImGui::SliderFloat("slip", &slip, 0.0f, static_cast<float>(kMaxSlip), "%.2f")) w.slip = slip;
  ImGui::Checkbox("dense internal reward (thesis 5.5.1)", &w.dense_internal);
  const std::string problem = settings_problem(w);
  if (!problem.empty()) problem_text({problem, 0, 0});
  const bool changed = !(w == session_.world()->settings);
  ImGui::BeginDisabled(!changed || !problem.empty());
  if (ImGui::Button("Apply settings")) session_.apply_settings(w);
  ImGui::EndDisabled();
  remember("apply-settings");
  if (changed) {
    ImGui::SameLine();
    if (ImGui::Button("Revert")) w = session_.world()->settings;
  }
  ImGui::End();
}

void App::tasks_panel() {
  if (!ImGui::Begin("Base tasks")) {
    ImGui::End();
    return;
  }
  const GridMap& m = session_.world()->map();
  const BaseTasks& b = session_.bases();
  const auto t = session_.trained();
  int remove = -1;
  if (ImGui::BeginTable("bases", 3, ImGuiTableFlags_RowBg)) {
    ImGui::TableSetupColumn("name", ImGuiTableColumnFlags_WidthFixed, ImGui::CalcTextSize("MMMMMM").x);
    ImGui::TableSetupColumn("goals", ImGuiTableColumnFlags_WidthStretch);
    ImGui::TableSetupColumn("remove", ImGuiTableColumnFlags_WidthFixed, ImGui::CalcTextSize("remove").x + 2 * ImGui::GetStyle().FramePadding.x);
    for (std::size_t i = 0; i < b.names.size(); ++i) {
      ImGui::PushID(static_cast<int>(i));
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      const bool editing = session_.tool == EditTool::AssignGoals && session_.assign_base == i;
      if (ImGui::Selectable(b.names[i].c_str(), editing)) {
        session_.tool = editing ? EditTool::None : EditTool::AssignGoals;
        session_.assign_base = i;
        if (session_.tool == EditTool::AssignGoals) select_view(View::Map);
      }
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("click, then click goals on the Map view to add or remove them");
      ImGui::TableNextColumn();
      // as many goals as fit on the line, then how many there are
      const float room = ImGui::GetContentRegionAvail().x;
      std::size_t most = 12;
      while (most > 1 && ImGui::CalcTextSize(goal_list(m, b.sets[i], most).c_str()).x > room) --most;
      ImGui::TextUnformatted(goal_list(m, b.sets[i], most).c_str());
      if (ImGui::IsItemHovered() && b.sets[i].count() > most) ImGui::SetTooltip("%s", goal_list(m, b.sets[i], 64).c_str());
      ImGui::TableNextColumn();
      if (ImGui::SmallButton("remove")) remove = static_cast<int>(i);
      ImGui::PopID();
    }
    ImGui::EndTable();
  }
  if (remove >= 0) session_.remove_base_task(static_cast<std::size_t>(remove));
  ImGui::SetNextItemWidth(90 * ui_scale_);
  ImGui::InputText("##newname", &new_task_name_);
  ImGui::SameLine();
  if (ImGui::Button("Add task")) {
    task_problem_.clear();
    if (session_.add_base_task(new_task_name_, &task_problem_)) {
      session_.tool = EditTool::AssignGoals;
      select_view(View::Map);
    }
  }
  ImGui::SameLine();
  if (ImGui::Button("Minimal set")) session_.use_generators();
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("ceil(log2 |G|) = %d base tasks that generate all 2^|G| tasks", session_.lattice().k() > 0 ? static_cast<int>(std::ceil(std::log2(std::max<std::size_t>(2, m.goals.size())))) : 0);
  if (!task_problem_.empty()) problem_text({task_problem_, 0, 0});
  if (!session_.lattice().separates_all_goals())
    wrapped({0.7f, 0.4f, 0.0f, 1}, "These base tasks separate " + std::to_string(session_.lattice().classes().size()) + " classes of the " + std::to_string(m.goals.size()) +
                                       " goals: only tasks that treat the goals of a class alike are expressible (Minimal set separates them all).");

  ImGui::Separator();
  training_controls();
  ImGui::End();
}

namespace {

std::string thousands(long n) {
  std::string s = std::to_string(n);
  for (int i = static_cast<int>(s.size()) - 3; i > (n < 0 ? 1 : 0); i -= 3) s.insert(static_cast<std::size_t>(i), ",");
  return s;
}

std::string speed_label(double steps_per_second) { return steps_per_second <= 0 ? "full speed" : thousands(static_cast<long>(steps_per_second)) + " steps/s"; }

}  // namespace

void App::training_controls() {
  const auto t = session_.trained();
  ImGui::SetNextItemWidth(230 * ui_scale_);
  ImGui::Combo("learner", &learner_, kTrainableLabels, 4);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("the learner for Train; it shows the one that made the EVFs on screen");
  ImGui::SetNextItemWidth(110 * ui_scale_);
  ImGui::InputInt("seed", &seed_);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(140 * ui_scale_);
  if (ImGui::BeginCombo("speed", speed_label(speeds_[static_cast<std::size_t>(speed_)]).c_str())) {
    for (std::size_t i = 0; i < speeds_.size(); ++i)
      if (ImGui::Selectable(speed_label(speeds_[i]).c_str(), static_cast<int>(i) == speed_)) set_speed(static_cast<int>(i));
    ImGui::EndCombo();
  }
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("slow learning down to watch the EVFs form; applies at once, also while training");
  const JobStatus st = trainer_.status();
  if (ImGui::Button("Train")) train(trainable_learner(learner_));
  remember("train-button");
  ImGui::SameLine();
  ImGui::BeginDisabled(!st.active());
  if (st.state == JobState::Paused ? ImGui::Button("Resume") : ImGui::Button("Pause")) st.state == JobState::Paused ? trainer_.resume() : trainer_.pause();
  remember("pause-button");
  ImGui::EndDisabled();
  ImGui::SameLine();
  // a demo's single step: one chunk of the chosen speed, paused before and after
  const long chunk = step_chunk(speeds_[static_cast<std::size_t>(speed_)]);
  const bool can_step = st.state == JobState::Paused || (!st.active() && trainable_learner(learner_) != LearnerKind::Exact);
  ImGui::BeginDisabled(!can_step);
  if (ImGui::Button("Step")) step_training();
  remember("step-training");
  ImGui::EndDisabled();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) ImGui::SetTooltip("learn %s more steps, then pause (Pause first, or start paused)", thousands(chunk).c_str());
  ImGui::SameLine();
  ImGui::BeginDisabled(!st.active());
  if (ImGui::Button("Cancel")) trainer_.cancel();
  remember("cancel-button");
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(!t);
  if (ImGui::Button("Save...")) ask_save();
  ImGui::EndDisabled();
  ImGui::SameLine();
  if (ImGui::Button("Load...")) browser_.open("Load saved EVFs (.npz)", FileBrowser::Mode::OpenFile, {".npz"}, [this](const std::string& p) {
      load_models(p);
      return notice_.starts_with("error") ? notice_ : std::string();
    });
  // the bar: the share of EVF entries already within 1e-5 of the exact ones, over every table
  const bool exact = st.title == "train exact" || (t && t->learner == LearnerKind::Exact);
  char overlay[200];
  if (exact && !st.active()) {
    std::snprintf(overlay, sizeof overlay, "exact EVFs from the solver");
  } else {
    std::string eta;
    if (st.state == JobState::Running && st.fraction > 0.02 && st.fraction < 1 && st.seconds > 0.5)
      eta = ", about " + std::to_string(static_cast<long>(std::ceil(st.seconds * (1 - st.fraction) / st.fraction))) + " s left";
    std::snprintf(overlay, sizeof overlay, "%s · %.0f%% of entries converged · %s steps%s", job_state_name(st.state), 100 * std::max(0.0, st.fraction),
                  thousands(st.samples).c_str(), eta.c_str());
  }
  ImGui::ProgressBar(static_cast<float>(std::clamp(st.fraction, 0.0, 1.0)), {-1, 0}, overlay);
  remember("progress");
  if (!st.detail.empty() && !(exact && !st.active())) ImGui::TextWrapped("%s", st.detail.c_str());
  if (st.active() && st.samples_per_second > 0) ImGui::TextDisabled("%s steps/s, %.1f s so far (pauses excluded)", thousands(static_cast<long>(st.samples_per_second)).c_str(), st.seconds);
  if (t) {
    const std::string state = t->finished ? (t->converged ? "converged" : "not converged") : st.state == JobState::Cancelled ? "cancelled, partly learned" : "live";
    ImGui::TextDisabled("EVFs on screen: %s%s (%s)", t->source.c_str(), t->learner == LearnerKind::Exact ? "" : (", " + thousands(t->samples) + " steps").c_str(), state.c_str());
  }
}

LearnerKind trainable_learner(int index) { return kTrainable[std::clamp(index, 0, 3)]; }
int trainable_index(LearnerKind k) {
  for (int i = 0; i < 4; ++i)
    if (kTrainable[i] == k) return i;
  return 0;
}

void App::compose_panel() {
  if (!ImGui::Begin("Compose")) {
    ImGui::End();
    return;
  }
  const auto& names = session_.bases().names;
  bool go = false;
  // the field takes what the Compose button leaves
  ImGui::SetNextItemWidth(-(ImGui::CalcTextSize("Compose").x + 2 * ImGui::GetStyle().FramePadding.x + ImGui::GetStyle().ItemSpacing.x));
  if (ImGui::InputText("##expr", &expr_text_, ImGuiInputTextFlags_EnterReturnsTrue)) go = true;
  remember("expr-input");
  const ImVec2 input_min = ImGui::GetItemRectMin();
  ImGui::SameLine();
  if (ImGui::Button("Compose")) go = true;
  remember("compose-button");
  if (go) session_.compose(expr_text_);
  // the error under the field, with a caret at its column
  const ExpressionState& e = session_.expression();
  if (!e.error.empty() && e.text == expr_text_) {
    const float pad = ImGui::GetStyle().FramePadding.x;
    // the caret goes under the column-th character (columns count characters, not bytes)
    std::size_t bytes = 0;
    for (int col = 1; col < e.error.column && bytes < e.text.size(); ++col) {
      ++bytes;
      while (bytes < e.text.size() && (static_cast<unsigned char>(e.text[bytes]) & 0xC0) == 0x80) ++bytes;
    }
    const float x = input_min.x + pad + ImGui::CalcTextSize(e.text.substr(0, bytes).c_str()).x;
    ImGui::SetCursorScreenPos({x - ImGui::CalcTextSize("^").x / 2, ImGui::GetCursorScreenPos().y});
    ImGui::TextColored({0.85f, 0.1f, 0.1f, 1}, "^");
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4{0.85f, 0.1f, 0.1f, 1});
    ImGui::TextWrapped("%s", e.error.message.c_str());
    ImGui::PopStyleColor();
    remember("expr-error");
  } else {
    ImGui::TextDisabled("= %s", session_.composed_title().c_str());
    rects_.erase("expr-error");
  }
  // operator and name buttons insert at the end
  auto insert = [&](const std::string& s) { expr_text_ += (expr_text_.empty() || expr_text_.back() == '(' || s == ")" ? "" : " ") + s; };
  for (const char* op : {"|", "&", "!", "^", "(", ")", "1", "0"}) {
    if (ImGui::SmallButton(op)) insert(op);
    ImGui::SameLine();
  }
  if (ImGui::SmallButton("clear")) expr_text_.clear();
  for (std::size_t i = 0; i < names.size() && i < 24; ++i) {
    if (i % 8 != 0) ImGui::SameLine();
    if (ImGui::SmallButton(names[i].c_str())) insert(names[i]);
  }
  wrapped_disabled("| or   & and   ! not   ^ xor   1 all goals   0 none   (F1: syntax)");

  ImGui::Separator();
  // goals picked on a view: their minimal expression, or why there is none
  if (session_.picked().empty()) {
    wrapped_disabled("Click goals on the Map view (no tool) to pick a goal set: Compose then shows its minimal expression.");
  } else {
    bool ok = false;
    const std::string ex = session_.picked_expression(&ok);
    ImGui::TextWrapped("picked %s", goal_list(session_.world()->map(), session_.picked()).c_str());
    if (ok) {
      ImGui::TextWrapped("minimal expression: %s", ex.c_str());
      if (ImGui::Button("Compose it")) {
        expr_text_ = ex.substr(0, ex.find("   ("));
        session_.compose(expr_text_);
        session_.picked() = GoalSet(session_.world()->domain.goal_count());
      }
      ImGui::SameLine();
    } else {
      wrapped({0.85f, 0.1f, 0.1f, 1}, ex);
    }
    if (ImGui::Button("Clear picks")) session_.picked() = GoalSet(session_.world()->domain.goal_count());
  }
  ImGui::Separator();
  ImGui::TextUnformatted("History");
  ImGui::BeginChild("history", {0, 0}, false);
  std::string picked;
  for (const auto& h : session_.history()) {
    if (ImGui::Selectable(h.c_str(), h == session_.expression().text)) picked = h;
    remember("history-" + h);
  }
  if (!picked.empty()) {
    expr_text_ = picked;
    session_.compose(picked, false);
  }
  ImGui::EndChild();
  ImGui::End();
}

}  // namespace ta::app
