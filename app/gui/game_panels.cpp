#include "game_panels.hpp"

#include <imgui_stdlib.h>

#include "panel_widgets.hpp"

#include <algorithm>
#include <cmath>

namespace ta::app {

void GamePanels::draw_domain(const GameContent& g, const UiContext& ui, Commands& out) {
  if (ImGui::Begin("Domain")) {
    // the thesis's pictures are 84 x 84; the shipped networks see smaller ones (42, or 40 in relaxed)
    const int side = g.network_set().image_size();
    ImGui::TextWrapped("Object game (thesis 4.4.2): a 10 x 10 board, six objects; the networks see only its %d x %d pictures.", side, side);
    for (game::Setting s : {game::Setting::Dsp, game::Setting::Discounted, game::Setting::Relaxed}) {
      if (ImGui::RadioButton(game::setting_name(s), g.setting() == s) && g.setting() != s) out.push(cmd::OpenGame{s});
      ui.remember(std::string("game-") + game::setting_name(s));
      ImGui::SameLine();
    }
    ImGui::NewLine();
    if (g.setting() == game::Setting::Relaxed) {
      ImGui::TextWrapped("relaxed (5.5.2): objects collected on entering, random layouts; layout %llu", static_cast<unsigned long long>(g.layout_seed()));
      if (ImGui::Button("New layout")) out.push(cmd::NewLayout{});
      ui.remember("new-layout");
    } else {
      ImGui::TextWrapped(g.setting() == game::Setting::Dsp ? "dsp: the fixed layout, PICKUP ends an episode, -0.1 a step"
                                                            : "discounted: the fixed layout, goal rewards 2 / 0, gamma 0.9");
    }
    if (ImGui::Button("Back to the maps")) out.push(cmd::CloseGame{});
    ui.remember("close-game");
  }
  ImGui::End();
}

void GamePanels::draw_networks(const GameContent& g, const UiContext& ui, const JobStatus& training, Commands& out) {
  if (ImGui::Begin("Base tasks")) {
    ImGui::TextWrapped("Base networks (extended DQN, thesis Algorithm 2); every other task is composed from them zero-shot.");
    for (const NetworkInfo& n : g.networks()) {
      const double last = n.log.empty() ? NAN : n.log.back().second;
      char line[160];
      std::snprintf(line, sizeof line, "%s: %ld steps, %s %.1f%%", n.task.c_str(), n.steps, g.setting() == game::Setting::Relaxed ? "success" : "optimal from", 100 * last);
      ImGui::Bullet();
      ImGui::TextWrapped("%s", line);
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", n.file.c_str());
    }
    ui.remember("network-list");
    if (ImGui::Button("Load network...")) out.push(cmd::OpenDialog{cmd::Dialog::LoadNetwork});
    ui.remember("game-load-network");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("a .npz of this setting (from taskalgebra-cli dqn train) takes the place of its task's network");
    ImGui::Separator();
    // train one again, live, as `dqn train` would (compact, the CPU preset; relaxed: its recipe)
    static const char* const kTasks[] = {"Blue", "Purple", "Square", "SUP"};
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 6);
    ImGui::Combo("##train-task", &train_task, kTasks, 4);
    // room for 1,000,000 beside the field's - and + buttons; beside the task when that fits
    const ImGuiStyle& style = ImGui::GetStyle();
    const float steps_w = ImGui::CalcTextSize("10000000").x + 2 * style.FramePadding.x + 2 * (ImGui::GetFrameHeight() + style.ItemInnerSpacing.x);
    same_line_if_fits(steps_w + style.ItemInnerSpacing.x + ImGui::CalcTextSize("steps").x);
    ImGui::SetNextItemWidth(steps_w);
    ImGui::InputInt("steps", &train_steps, 1000, 10000);
    ui.remember("game-steps-field");  // the whole field with its buttons and label
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip(g.setting() == game::Setting::Relaxed ? "the shipped relaxed networks took 480,000 steps (Purple 560,000, SUP 840,000): 17-28 minutes each"
                                                               : "the shipped networks took 30,000 steps (about 2 minutes each) and were optimal from 99%% of starts by 15,000");
    train_steps = std::clamp(train_steps, 100, 1'000'000);
    same_line_if_fits(ImGui::GetFontSize() * 4 + style.ItemInnerSpacing.x + ImGui::CalcTextSize("seed").x);
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 4);
    ImGui::InputInt("seed", &train_seed, 0);
    train_seed = std::max(train_seed, 0);
    const bool active = training.active();
    ImGui::BeginDisabled(active);
    if (ImGui::Button("Train")) out.push(cmd::TrainNetwork{kTasks[train_task], train_steps, static_cast<std::uint64_t>(train_seed)});
    ImGui::EndDisabled();
    ui.remember("game-train");
    ImGui::SameLine();
    ImGui::BeginDisabled(!active);
    const bool paused = training.state == JobState::Paused;
    if (ImGui::Button(paused ? "Resume" : "Pause")) paused ? out.push(cmd::ResumeTraining{}) : out.push(cmd::PauseTraining{});
    ui.remember("game-pause");
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) out.push(cmd::CancelTraining{});
    ui.remember("game-cancel");
    ImGui::EndDisabled();
    // a network trained here (finished or cancelled) makes way for the shipped one in one click
    const std::vector<std::string> in_app = g.trained_in_app();
    if (!active)
      for (const std::string& task : in_app) {
        if (ImGui::Button(("Restore the shipped " + task + " network").c_str())) out.push(cmd::RestoreShipped{task});
        ui.remember("game-restore-" + task);
      }
    // a finished or cancelled run is shown while its network is in the set, and forgotten after
    if (active || (training.state != JobState::Idle && !in_app.empty())) {
      progress_bar(training.fraction, "");
      ui.remember("game-progress");
      ImGui::TextWrapped("%s", training.detail.c_str());
      ImGui::Text("%s: %.0f steps/s, %.0f s", job_state_name(training.state), training.samples_per_second, training.seconds);
    }
    // the learning curve of the network being trained (or last trained), with room to read it
    const char* judged = g.setting() == game::Setting::Relaxed ? "success rate" : "optimal fraction";
    for (const NetworkInfo& n : g.networks())
      if (n.file.ends_with("in the app") && !n.log.empty()) {
        std::vector<float> y;
        for (const auto& [steps, f] : n.log) y.push_back(static_cast<float>(f));
        wrapped_disabled(n.task + ": " + judged + " from 0 to 1, judged every " + thousands(judge_every(g.setting())) + " steps; now " +
                         std::to_string(static_cast<int>(std::lround(100 * y.back()))) + "% after " + thousands(n.log.back().first));
        ImGui::PlotLines("##curve", y.data(), static_cast<int>(y.size()), 0, nullptr, 0.0f, 1.0f, {-1, ImGui::GetFontSize() * 6});
        ui.remember("game-curve");
      }
  }
  ImGui::End();
}

void GamePanels::draw_compose(const GameContent& g, const UiContext& ui, Commands& out) {
  if (ImGui::Begin("Compose")) {
    bool go = false;
    ImGui::SetNextItemWidth(-(ImGui::CalcTextSize("Compose").x + 2 * ImGui::GetStyle().FramePadding.x + ImGui::GetStyle().ItemSpacing.x));
    if (ImGui::InputText("##game-expr", &text, ImGuiInputTextFlags_EnterReturnsTrue)) go = true;
    ui.remember("game-expr-input");
    ImGui::SameLine();
    if (ImGui::Button("Compose")) go = true;
    if (go) out.push(cmd::Compose{text});
    const ExpressionState& e = g.expression();
    if (!e.error.empty() && e.text == text) {
      wrapped(kErrorColour, e.error.message);
      ui.remember("game-expr-error");
    } else {
      ImGui::TextDisabled("= %s", game_title(g).c_str());
    }
    ButtonFlow names;
    for (const char* name : {"Blue", "Purple", "Beige", "Square", "Circle", "|", "&", "!", "^", "(", ")"})
      if (names.button(name)) text += (text.empty() || text.back() == '(' || std::string(name) == ")" ? "" : " ") + std::string(name);
    if (names.button("clear")) text.clear();
    ui.remember("game-clear");
    // the temporal words, on lines of their own (beyond the thesis: formulas over events)
    ButtonFlow words;
    for (const char* word : {"then", "never", "eventually", "always", "until"})
      if (words.button(word)) text += (text.empty() ? "" : " ") + std::string(word);
    std::string objects;
    for (std::size_t o : g.objects().members()) objects += (objects.empty() ? "" : ", ") + game::object_name(o);
    if (e.temporal()) ImGui::TextWrapped("a temporal formula: its episodes in Trajectories, its automaton in Automaton");
    else ImGui::TextWrapped("desires: %s", objects.empty() ? "nothing" : objects.c_str());
    wrapped_disabled("Click objects on the Board or Value + policy view to add or remove them.");
  }
  ImGui::End();
}

const ViewFigure& GamePanels::figure(const GameContent& g, std::shared_ptr<const GameFigureData> data) {
  if (data && data->setting != g.setting()) data.reset();  // another setting's views: not drawn meanwhile
  // the board is the content's; the other views are the data's (a new computation, a new pointer)
  auto k = view == GameView::Board || (view == GameView::Automaton && !data) ? std::make_tuple(view, std::shared_ptr<const GameFigureData>{}, g.views_key(), std::size_t{0})
                                   : std::make_tuple(view, data, g.starts_key(), view == GameView::Trajectories ? player.shown : std::size_t{0});
  if (!figure_ || key_ != k) {
    if (view != GameView::Board && view != GameView::Automaton && !data) figure_ = message_figure(game_view_name(view), "computing the networks' values over the board ...");
    else switch (view) {
      case GameView::Board: figure_ = game_board_view(g); break;
      case GameView::Evf: figure_ = game_evf_view(*data); break;
      case GameView::Policy: figure_ = game_policy_view(*data); break;
      case GameView::Trajectories: figure_ = game_trajectories_view(*data, player.shown, &player.longest); break;
      case GameView::Automaton: figure_ = game_automaton_view(g, data.get()); break;
      case GameView::Laws: figure_ = game_laws_view(*data); break;
    }
    key_ = std::move(k);
  }
  return *figure_;
}

void GamePanels::draw_view(const GameContent& g, std::shared_ptr<const GameFigureData> data, bool fresh, const std::string& error, const UiContext& ui, Commands& out) {
  begin_view_window(ui);
  if (!ui.presenting && ImGui::BeginTabBar("game-views", ImGuiTabBarFlags_FittingPolicyScroll)) {
    for (GameView v : kGameViews) {
      const bool force = select_tab && v == view;
      if (ImGui::BeginTabItem(game_view_label(v), nullptr, force ? ImGuiTabItemFlags_SetSelected : 0)) {
        if (!select_tab) view = v;
        ImGui::EndTabItem();
      }
      ui.remember(std::string("game-tab-") + game_view_name(v));
    }
    select_tab = false;
    ImGui::EndTabBar();
  }
  if (view == GameView::Trajectories) player.draw_controls(ui, out, "click cells to add starts (up to 6); Space plays / pauses");
  if (!error.empty()) wrapped(kErrorColour, "the views could not be computed: " + error);
  const ViewFigure& f = figure(g, std::move(data));
  const ImVec2 top_left = ImGui::GetCursorScreenPos(), avail = ImGui::GetContentRegionAvail();
  const FigureInput in = area_.draw(f, avail, true, {}, ui);
  if (!fresh && error.empty() && view != GameView::Board) {
    // over the figure's top right corner (clear of the centred title), so the figure keeps its
    // place while the worker computes the views for the latest change
    const char* note = "updating ...";
    const ImVec2 pad = ImGui::GetStyle().FramePadding, size = ImGui::CalcTextSize(note);
    const ImVec2 corner{top_left.x + avail.x - size.x - 2 * pad.x, top_left.y};
    ImDrawList* dl = ImGui::GetWindowDrawList();
    dl->AddRectFilled(corner, {corner.x + size.x + 2 * pad.x, corner.y + size.y + 2 * pad.y}, IM_COL32(255, 250, 220, 235));
    dl->AddText({corner.x + pad.x, corner.y + pad.y}, IM_COL32(90, 70, 0, 255), note);
    ui.remember_rect("game-updating", {corner, {corner.x + size.x + 2 * pad.x, corner.y + size.y + 2 * pad.y}});
  }
  ImGui::End();
  if (!in.cell || in.drag) return;
  if (view == GameView::Trajectories) {
    out.push(cmd::AddStart{*in.cell});
    return;
  }
  const auto& objects = g.layout().objects;
  for (std::size_t o = 0; o < objects.size(); ++o)
    if (objects[o] == *in.cell) out.push(cmd::ToggleObject{o});
}

}  // namespace ta::app
