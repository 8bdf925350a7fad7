// The view area: a tab per view, each drawn by render/ and scaled to fit; clicks on cells and
// lattice nodes; the Laws, Experiments and Tour tabs.
#include <imgui.h>

#include <cmath>
#include <algorithm>
#include <cstdlib>
#include <cstring>

#include "app.hpp"
#include "canonical.hpp"

namespace ta::app {

App::FigureKey App::figure_key() const {
  const JobStatus a = analyst_.status();
  return {view_, session_.result_version(), laws_.version(), experiment_.version(), a.active() && a.title != "laws", session_.tool, session_.assign_base,
          law_row_, play_.shown, session_.picked(), play_.starts, session_.map_problem().cell};
}

const ViewFigure& App::figure() {
  if (play_world_ != session_.world().get()) {
    // a new map: one start near each corner, drawn whole until the user clicks new ones
    play_world_ = session_.world().get();
    play_ = {};
    play_.starts = session_.world()->domain.corner_starts();
  }
  const FigureKey key = figure_key();
  if (figure_ && figure_key_ == key) return *figure_;
  switch (view_) {
    case View::Map: figure_ = map_view(session_); break;
    case View::Evf: figure_ = evf_view(session_); break;
    case View::Actions: figure_ = actions_view(session_); break;
    case View::Policy: figure_ = policy_view(session_); break;
    case View::Trajectories: figure_ = trajectories_view(session_, play_, &longest_path_); break;
    case View::Rewards: figure_ = rewards_view(session_); break;
    case View::Table: figure_ = table_view(session_); break;
    case View::Hasse: figure_ = hasse_view(session_); break;
    case View::Laws: {
      const auto l = laws_.get();
      figure_ = l && l->world == session_.world() ? laws_map_view(session_, l->report, law_row_) : message_figure("laws", "Checking the laws...");
      break;
    }
    case View::Experiments: {
      // a running experiment clears the previous figure
      const auto e = experiment_.get();
      figure_ = key.experiment_running ? message_figure("experiments", "Running the experiment: its figure appears when every run is done.")
                : e                    ? experiment_view(*e)
                                       : message_figure("experiments", "Run an experiment above.");
      break;
    }
    case View::Tour: figure_ = message_figure("tour", "Tour"); break;
  }
  figure_key_ = key;
  return *figure_;
}

float App::figure_text_scale(ImVec2 avail) const {
  // text grows with the view (a projector's full screen) and with --ui-scale, never below 0.8
  return ui_scale_ * std::clamp(std::min(avail.x / 1100.0f, avail.y / 760.0f), 0.8f, 1.8f);
}

void App::draw_figure(const ViewFigure& f, ImVec2 avail, bool interactive) {
  if (avail.x < 50 || avail.y < 50) return;
  render::Style st;
  st.font = font_;
  st.scale = figure_text_scale(avail);
  // laid out for the whole area at that text size (a figure that needs more room scrolls), or at
  // its own proportions as large as fits, its text no smaller than the view's
  ImVec2 size{std::floor(std::max(avail.x, f.min_width * st.scale)), std::floor(std::max(avail.y, f.min_height * st.scale))};
  if (f.keep_aspect) {
    const float k = std::min(avail.x / static_cast<float>(f.width), avail.y / static_cast<float>(f.height));
    size = {std::floor(static_cast<float>(f.width) * k), std::floor(static_cast<float>(f.height) * k)};
    st.scale = std::clamp(st.scale, k, 1.4f * k);
  }
  const bool scroll = size.x > avail.x || size.y > avail.y;
  if (scroll) ImGui::BeginChild("figure-scroll", avail, false, ImGuiWindowFlags_HorizontalScrollbar);
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddRectFilled(origin, {origin.x + size.x, origin.y + size.y}, IM_COL32_WHITE);
  render::draw_at(dl, st, origin, size, f.draw);
  ImGui::SetCursorScreenPos(origin);
  ImGui::InvisibleButton("figure", size);
  remember("figure");
  figure_style_ = st;
  if (interactive) figure_input(f, st, origin, size);
  if (scroll) ImGui::EndChild();
}

void App::figure_input(const ViewFigure& f, const render::Style& st, ImVec2 origin, ImVec2 size) {
  const ImVec2 m = ImGui::GetIO().MousePos;
  const ImVec2 local{m.x - origin.x, m.y - origin.y};
  if (f.grid && ImGui::IsItemHovered()) {
    const render::GridLayout g = f.grid(st, size);
    const Cell c{static_cast<int>(std::floor((local.y - g.origin.y) / g.cell)), static_cast<int>(std::floor((local.x - g.origin.x) / g.cell))};
    if (c.row >= 0 && c.col >= 0 && c.row < g.rows && c.col < g.cols) {
      if (ImGui::IsMouseClicked(0)) {
        last_drag_ = c;
        click_cell(c, false);
      } else if (ImGui::IsMouseDown(0) && !(c == last_drag_)) {
        last_drag_ = c;
        click_cell(c, true);
      }
      const int st_idx = session_.world()->domain.state_at(c);
      const Evf* e = session_.composed();
      if (e && st_idx >= 0) {
        const auto v = e->values();
        ImGui::SetTooltip("cell %d,%d   V = %.4g", c.row, c.col, v[static_cast<std::size_t>(st_idx)]);
      }
    }
  }
  if ((f.hasse || f.table_row) && ImGui::IsItemClicked(0)) {
    const int node = f.hasse ? f.hasse(st, size).node_at(local, st.size(st.text) * 2.4f) : f.table_row(st, size, local.y);
    if (node >= 0 && static_cast<std::size_t>(node) < f.node_expressions.size()) {
      expr_text_ = f.node_expressions[static_cast<std::size_t>(node)];
      session_.compose(expr_text_);
      notice_ = "composed " + expr_text_ + (f.hasse ? " from the lattice" : " from the table");
    }
  }
}

void App::click_cell(Cell c, bool drag) {
  const GridMap& m = session_.world()->map();
  const int goal = m.goal_at(c);
  switch (session_.tool) {
    case EditTool::Wall:
      session_.toggle_wall(c);
      break;
    case EditTool::Goal:
      if (!drag) session_.toggle_goal(c);
      break;
    case EditTool::AssignGoals:
      if (goal >= 0) session_.toggle_goal_of_base(session_.assign_base, static_cast<std::size_t>(goal));
      break;
    case EditTool::None:
      if (drag) break;
      if (view_ == View::Trajectories) {
        const int s = session_.world()->domain.state_at(c);
        if (s >= 0) {
          if (play_.shown > (1u << 29)) play_.starts.clear();  // the first click replaces the corner starts
          if (play_.starts.size() >= 4) play_.starts.erase(play_.starts.begin());
          play_.starts.push_back(static_cast<std::size_t>(s));
          play_.shown = 1;
          playing_ = true;
        }
      } else if (goal >= 0) {
        GoalSet& p = session_.picked();
        p.contains(static_cast<std::size_t>(goal)) ? p.erase(static_cast<std::size_t>(goal)) : p.insert(static_cast<std::size_t>(goal));
      }
      break;
  }
  if (!session_.map_problem().empty()) notice_ = "error: " + session_.map_problem().message;
  else if (notice_.starts_with("error")) notice_.clear();  // the map is valid again
}

void App::view_panel() {
  ImGui::Begin("View");
  // tabs keep their names readable and scroll when the window is narrow
  if (ImGui::BeginTabBar("views", ImGuiTabBarFlags_FittingPolicyScroll)) {
    for (View v : kViews) {
      const bool force = select_tab_ && v == view_;
      if (ImGui::BeginTabItem(view_label(v), nullptr, force ? ImGuiTabItemFlags_SetSelected : 0)) {
        if (!select_tab_) view_ = v;
        ImGui::EndTabItem();
      }
      remember(std::string("tab-") + view_name(v));
    }
    select_tab_ = false;
    ImGui::EndTabBar();
  }
  evf_state_banner();
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  if (view_ == View::Laws) {
    laws_panel(avail);
  } else if (view_ == View::Experiments) {
    experiments_panel(avail);
  } else if (view_ == View::Tour) {
    tour_panel(avail);
  } else {
    if (view_ == View::Trajectories) {
      if (ImGui::Button(playing_ ? "Pause" : "Play")) toggle_play();
      remember("play-button");
      ImGui::SameLine();
      if (ImGui::Button("Step")) {
        playing_ = false;
        // past the end: start again from the first step
        play_.shown = play_.shown >= longest_path_ ? 1 : play_.shown + 1;
      }
      remember("step-button");
      ImGui::SameLine();
      if (ImGui::Button("Clear starts")) play_ = {};
      ImGui::SameLine();
      ImGui::TextDisabled("click cells to add start states (up to 4); Space plays / pauses");
      // the animation: one step every 0.15 s
      play_clock_ += ImGui::GetIO().DeltaTime;
      if (playing_ && play_clock_ > 0.15) {
        play_clock_ = 0;
        if (play_.shown < longest_path_) ++play_.shown;
        else playing_ = false;
      }
    }
    const ViewFigure& f = figure();
    draw_figure(f, ImGui::GetContentRegionAvail(), true);
  }
  ImGui::End();
}

void App::evf_state_banner() {
  // say plainly when what is drawn comes from EVFs that are not (yet) learned
  const auto t = session_.trained();
  if (!t || t->finished || view_ == View::Tour || view_ == View::Experiments) return;
  if (trainer_.busy()) {
    if (trainer_.status().state == JobState::Paused)
      ImGui::TextColored({0.1f, 0.35f, 0.7f, 1}, "Paused after %ld steps: the EVFs shown are partly learned. Resume, or Step to learn one chunk more.", t->samples);
    else
      ImGui::TextColored({0.1f, 0.35f, 0.7f, 1}, "Live: the EVFs are being learned (%ld steps so far); the view follows them.", t->samples);
    return;
  }
  ImGui::PushStyleColor(ImGuiCol_Text, ImVec4{0.75f, 0.35f, 0.0f, 1});
  ImGui::TextWrapped("These EVFs are only partly learned: training stopped after %ld steps, so the values, policies and compositions shown here are not yet optimal.", t->samples);
  ImGui::PopStyleColor();
  if (ImGui::Button("Use the exact EVFs")) train(LearnerKind::Exact);
  remember("use-exact");
  ImGui::SameLine();
  if (ImGui::Button("Train again")) train(trainable_learner(learner_));
}

void App::laws_panel(ImVec2 avail) {
  const auto t = session_.trained();
  const auto l = laws_.get();
  const bool current = l && t && l->world == session_.world() && l->generation == t->generation;
  // checked again whenever finished EVFs are new
  if (t && t->finished && !analyst_.busy() && laws_checked_ != session_.result_version() && !current) {
    laws_checked_ = session_.result_version();
    analyst_.start("laws", laws_job(t, laws_));
  } else if (t && t->finished && current) {
    laws_checked_ = session_.result_version();
  }
  ImGui::TextWrapped("Each law evaluated on the current EVFs (%s, slip %.2f%s): the largest |left - right| over every entry of Q̄, and the homomorphism against the exact solver.",
                     t ? t->source.c_str() : "none", session_.world()->settings.slip, session_.world()->settings.dense_internal ? ", dense internal reward" : "");
  if (!l || !current) {
    ImGui::TextDisabled(analyst_.busy() ? "checking..." : "waiting for finished EVFs");
    return;
  }
  if (laws_shown_ != laws_.version()) {
    // new results: show the worst law first
    laws_shown_ = laws_.version();
    law_row_ = 0;
    for (std::size_t i = 0; i < l->report.laws.size(); ++i)
      if (l->report.laws[i].max_error > l->report.laws[law_row_].max_error) law_row_ = i;
  }
  const float table_w = avail.x * 0.52f;
  ImGui::BeginChild("lawtable", {table_w, 0});
  // columns keep a readable width on every map; the table scrolls sideways instead
  if (ImGui::BeginTable("laws", 3, ImGuiTableFlags_RowBg | ImGuiTableFlags_Borders | ImGuiTableFlags_ScrollX | ImGuiTableFlags_ScrollY | ImGuiTableFlags_SizingFixedFit)) {
    float law_w = ImGui::CalcTextSize("largest error").x, where_w = ImGui::CalcTextSize("where").x;
    for (const LawResult& r : l->report.laws) {
      law_w = std::max(law_w, ImGui::CalcTextSize(r.name.c_str()).x);
      where_w = std::max(where_w, ImGui::CalcTextSize(r.worst.c_str()).x);
    }
    ImGui::TableSetupScrollFreeze(0, 1);  // the header stays; every column can scroll into view
    ImGui::TableSetupColumn("law", ImGuiTableColumnFlags_WidthFixed, law_w);
    ImGui::TableSetupColumn("largest error", ImGuiTableColumnFlags_WidthFixed, ImGui::CalcTextSize("largest error").x);
    ImGui::TableSetupColumn("where", ImGuiTableColumnFlags_WidthFixed, where_w);
    ImGui::TableHeadersRow();
    for (std::size_t i = 0; i < l->report.laws.size(); ++i) {
      const LawResult& r = l->report.laws[i];
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      if (ImGui::Selectable(r.name.c_str(), law_row_ == i, ImGuiSelectableFlags_SpanAllColumns)) law_row_ = i;
      ImGui::TableNextColumn();
      const bool broken = r.max_error > 1e-9;
      ImGui::TextColored(broken ? ImVec4{0.85f, 0.1f, 0.1f, 1} : ImVec4{0.1f, 0.5f, 0.1f, 1}, "%.3g", r.max_error);
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(r.worst.c_str());
    }
    ImGui::EndTable();
  }
  ImGui::EndChild();
  ImGui::SameLine();
  ImGui::BeginChild("lawmap");
  draw_figure(figure(), ImGui::GetContentRegionAvail(), false);
  ImGui::EndChild();
}

void App::experiments_panel(ImVec2) {
  const char* names[] = {"samples (thesis Fig. 4.5: steps per Four Rooms task)", "forty-goals (thesis Fig. 5.18: steps until all 2^40 tasks)"};
  ImGui::SetNextItemWidth(380 * ui_scale_);
  ImGui::Combo("experiment", &experiment_choice_, names, 2);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(100 * ui_scale_);
  ImGui::InputInt("runs", &experiment_runs_);
  experiment_runs_ = std::clamp(experiment_runs_, 1, 100);
  const JobStatus st = analyst_.status();
  const bool running = st.active() && st.title != "laws";
  ImGui::BeginDisabled(running);
  const bool run = ImGui::Button("Run");
  remember("experiment-run");
  if (run) analyst_.start(experiment_choice_ == 0 ? "samples" : "forty-goals", experiment_job(experiment_choice_ == 0 ? "samples" : "forty-goals", experiment_runs_, 1, experiment_));
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(!running);
  if (ImGui::Button("Cancel")) analyst_.cancel();
  ImGui::EndDisabled();
  if (running || st.state == JobState::Cancelled) {
    ImGui::SameLine();
    ImGui::ProgressBar(static_cast<float>(std::max(0.0, st.fraction)), {-1, 0}, (std::string(job_state_name(st.state)) + "  " + st.detail).c_str());
  }
  const auto shown = experiment_.get();
  const std::string caption = experiment_caption(running ? st.title : shown ? shown->name : experiment_choice_ == 0 ? "samples" : "forty-goals");
  ImGui::TextWrapped("%s", caption.c_str());
  draw_figure(figure(), ImGui::GetContentRegionAvail(), false);
}

void App::tour_panel(ImVec2) {
  struct Step {
    const char* title;
    const char* text;
    const char* figure;  // a canonical figure, or "" for the live ones below
  };
  static const Step steps[] = {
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
  };
  const int n = static_cast<int>(sizeof steps / sizeof steps[0]);
  tour_step_ = std::clamp(tour_step_, 0, n - 1);
  ImGui::BeginDisabled(tour_step_ == 0);
  if (ImGui::Button("< Back")) --tour_step_;
  remember("tour-back");
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(tour_step_ == n - 1);
  if (ImGui::Button("Next >")) ++tour_step_;
  remember("tour-next");
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::Text("step %d of %d", tour_step_ + 1, n);
  const Step& s = steps[tour_step_];
  ImGui::TextUnformatted(s.title);
  ImGui::TextWrapped("%s", s.text);
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  if (std::strcmp(s.figure, "live") == 0) {
    draw_figure(policy_view(session_), avail, false);
    return;
  }
  if (!*s.figure) {
    if (!tour_standard_) tour_standard_ = standard_vs_evf_view();
    draw_figure(*tour_standard_, avail, false);
    return;
  }
  auto built = tour_figures_.find(s.figure);
  if (built == tour_figures_.end()) {
    const figures::CanonicalFigure* c = figures::find_canonical(s.figure);
    if (!c) return;
    built = tour_figures_.emplace(s.figure, c->build()).first;
    built->second.keep_aspect = true;  // the thesis figures are composed for their proportions
  }
  draw_figure(built->second, avail, false);
}

}  // namespace ta::app
