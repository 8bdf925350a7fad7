#include "game_panels.hpp"

#include <imgui_stdlib.h>

#include "panel_widgets.hpp"

namespace ta::app {

void GamePanels::draw_domain(const GameSession& g, const UiContext& ui, Commands& out) {
  if (ImGui::Begin("Domain")) {
    ImGui::TextWrapped("Object game (thesis 4.4.2): a 10 x 10 board, six objects; the networks see only its 84 x 84 pictures.");
    for (game::Setting s : {game::Setting::Dsp, game::Setting::Discounted, game::Setting::Relaxed}) {
      if (ImGui::RadioButton(game::setting_name(s), g.setting() == s) && g.setting() != s) out.push(cmd::OpenGame{s});
      ui.remember(std::string("game-") + game::setting_name(s));
      ImGui::SameLine();
    }
    ImGui::NewLine();
    if (g.setting() == game::Setting::Relaxed) {
      ImGui::TextWrapped("relaxed (5.5.2): objects collected on entering, random layouts; layout %llu", static_cast<unsigned long long>(g.layout_seed()));
      if (ImGui::Button("New layout")) out.push(cmd::GameNewLayout{});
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

void GamePanels::draw_networks(const GameSession& g, const UiContext& ui) {
  if (ImGui::Begin("Base tasks")) {
    ImGui::TextWrapped("Base networks (extended DQN, thesis Algorithm 2); every other task is composed from them zero-shot.");
    for (const NetworkInfo& n : g.networks()) {
      const double last = n.log.empty() ? NAN : n.log.back().second;
      ImGui::BulletText("%s: %ld steps, %s %.1f%%", n.task.c_str(), n.steps, g.setting() == game::Setting::Relaxed ? "success" : "optimal from", 100 * last);
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", n.file.c_str());
    }
    ui.remember("network-list");
    wrapped_disabled("Train new ones with taskalgebra-cli dqn train (see the README); the app loads the shipped ones.");
  }
  ImGui::End();
}

void GamePanels::draw_compose(const GameSession& g, const UiContext& ui, Commands& out) {
  if (ImGui::Begin("Compose")) {
    bool go = false;
    ImGui::SetNextItemWidth(-(ImGui::CalcTextSize("Compose").x + 2 * ImGui::GetStyle().FramePadding.x + ImGui::GetStyle().ItemSpacing.x));
    if (ImGui::InputText("##game-expr", &text, ImGuiInputTextFlags_EnterReturnsTrue)) go = true;
    ui.remember("game-expr-input");
    ImGui::SameLine();
    if (ImGui::Button("Compose")) go = true;
    if (go) out.push(cmd::GameCompose{text});
    const ExpressionState& e = g.expression();
    if (!e.error.empty() && e.text == text) {
      wrapped(kErrorColour, e.error.message);
      ui.remember("game-expr-error");
    } else {
      ImGui::TextDisabled("= %s", game_title(g).c_str());
    }
    for (const char* name : {"Blue", "Purple", "Beige", "Square", "Circle", "|", "&", "!", "^", "(", ")"}) {
      if (ImGui::SmallButton(name)) text += (text.empty() || text.back() == '(' || std::string(name) == ")" ? "" : " ") + std::string(name);
      ImGui::SameLine();
    }
    if (ImGui::SmallButton("clear")) text.clear();
    std::string objects;
    for (std::size_t o : g.objects().members()) objects += (objects.empty() ? "" : ", ") + game::object_name(o);
    ImGui::TextWrapped("desires: %s", objects.empty() ? "nothing" : objects.c_str());
    wrapped_disabled("Click objects on the Board or Value + policy view to add or remove them.");
  }
  ImGui::End();
}

const ViewFigure& GamePanels::figure(GameSession& g) {
  const auto k = std::make_tuple(view, g.version(), view == GameView::Trajectories ? shown : 0);
  if (!figure_ || key_ != k) {
    switch (view) {
      case GameView::Board: figure_ = game_board_view(g); break;
      case GameView::Evf: figure_ = game_evf_view(g); break;
      case GameView::Policy: figure_ = game_policy_view(g); break;
      case GameView::Trajectories: figure_ = game_trajectories_view(g, shown, &longest); break;
      case GameView::Laws: figure_ = game_laws_view(g); break;
    }
    key_ = k;
  }
  return *figure_;
}

void GamePanels::player_controls(const UiContext& ui, Commands& out) {
  if (ImGui::Button(playing ? "Pause" : "Play")) {
    playing = !playing;
    if (playing && shown >= longest) shown = 0;
  }
  ui.remember("game-play");
  ImGui::SameLine();
  if (ImGui::Button("Step")) {
    playing = false;
    shown = shown >= longest ? 0 : shown + 1;
  }
  ui.remember("game-step");
  ImGui::SameLine();
  if (ImGui::Button("Reset starts")) out.push(cmd::GameResetStarts{});
  ImGui::SameLine();
  ImGui::TextDisabled("click cells to add starts");
  clock_ += ImGui::GetIO().DeltaTime;
  if (playing && clock_ > 0.15) {
    clock_ = 0;
    if (shown < longest) ++shown;
    else playing = false;
  }
}

void GamePanels::draw_view(GameSession& g, const UiContext& ui, Commands& out) {
  ImGui::Begin("View");
  if (ImGui::BeginTabBar("game-views", ImGuiTabBarFlags_FittingPolicyScroll)) {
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
  if (view == GameView::Trajectories) player_controls(ui, out);
  const ViewFigure& f = figure(g);
  const FigureInput in = area_.draw(f, ImGui::GetContentRegionAvail(), true, {}, ui);
  ImGui::End();
  if (!in.cell || in.drag) return;
  if (view == GameView::Trajectories) {
    out.push(cmd::GameAddStart{*in.cell});
    shown = 0;
    playing = true;
    return;
  }
  const auto& objects = g.layout().objects;
  for (std::size_t o = 0; o < objects.size(); ++o)
    if (objects[o] == *in.cell) out.push(cmd::GameToggleObject{o});
}

}  // namespace ta::app
