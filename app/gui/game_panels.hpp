#pragma once
// The app's panels while the object game is open, in the places of Domain, Base tasks, Compose
// and View: the setting and layout, the networks, the expression, and the game's views.
#include <algorithm>
#include <iterator>
#include <memory>
#include <optional>
#include <string>
#include <tuple>

#include "commands.hpp"
#include "figure_area.hpp"
#include "game_app_views.hpp"
#include "trajectory_player.hpp"
#include "ui_context.hpp"

namespace ta::app {

class GamePanels {
 public:
  GameView view = GameView::Board;
  bool select_tab = true;
  std::string text;  // the Compose field
  TrajectoryPlayer player;

  void select(GameView v) {
    view = v;
    select_tab = true;
  }
  // A presenter's clicker steps through the views, in their tabs' order.
  void present_step(int delta) {
    const int n = static_cast<int>(std::size(kGameViews)), at = static_cast<int>(std::find(std::begin(kGameViews), std::end(kGameViews), view) - std::begin(kGameViews));
    select(kGameViews[std::clamp(at + delta, 0, n - 1)]);
  }
  void draw_domain(const GameContent& g, const UiContext& ui, Commands& out);
  void draw_networks(const GameContent& g, const UiContext& ui, const JobStatus& training, Commands& out);
  // what Train starts: a base task (Blue, Purple, Square, SUP), its steps and seed
  int train_task = 0, train_steps = 30000, train_seed = 1;
  void draw_compose(const GameContent& g, const UiContext& ui, Commands& out);
  // data: what the worker last computed (nullptr before any); fresh: it is for the content as it
  // is now (else the view says it is updating); error: why the computation failed, or ""
  void draw_view(const GameContent& g, std::shared_ptr<const GameFigureData> data, bool fresh, const std::string& error, const UiContext& ui, Commands& out);
  // The current view's figure (Export writes it).
  const ViewFigure& figure(const GameContent& g, std::shared_ptr<const GameFigureData> data);
  const render::Style& figure_style() const { return area_.style(); }

 private:
  FigureArea area_;
  std::optional<ViewFigure> figure_;
  // what figure_ was drawn from: the view, its data (held, so a new computation never reuses its
  // address), the starts' key and the episode shown
  std::optional<std::tuple<GameView, std::shared_ptr<const GameFigureData>, std::uint64_t, std::size_t>> key_;
};

}  // namespace ta::app
