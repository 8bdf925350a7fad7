#pragma once
// The app's panels while the object game is open, in the places of Domain, Base tasks, Compose
// and View: the setting and layout, the networks, the expression, and the game's views.
#include <memory>
#include <optional>
#include <string>
#include <tuple>

#include "commands.hpp"
#include "figure_area.hpp"
#include "game_app_views.hpp"
#include "ui_context.hpp"

namespace ta::app {

class GamePanels {
 public:
  GameView view = GameView::Board;
  bool select_tab = true;
  std::string text;  // the Compose field
  // the trajectories' animation
  std::size_t shown = std::size_t{1} << 30, longest = 0;
  bool playing = false;

  void select(GameView v) {
    view = v;
    select_tab = true;
  }
  void draw_domain(const GameSession& g, const UiContext& ui, Commands& out);
  void draw_networks(const GameSession& g, const UiContext& ui, const JobStatus& training, Commands& out);
  // what Train starts: a base task (Blue, Purple, Square, SUP), its steps and seed
  int train_task = 0, train_steps = 30000, train_seed = 1;
  void draw_compose(const GameSession& g, const UiContext& ui, Commands& out);
  // data: what the worker last computed (nullptr before any); fresh: it is for the session as it
  // is now (else the view says it is updating); error: why the computation failed, or ""
  void draw_view(const GameSession& g, std::shared_ptr<const GameViewData> data, bool fresh, const std::string& error, const UiContext& ui, Commands& out);
  // The current view's figure (Export writes it).
  const ViewFigure& figure(const GameSession& g, std::shared_ptr<const GameViewData> data);
  bool animating() const { return playing; }
  const render::Style& figure_style() const { return area_.style(); }

 private:
  void player_controls(const UiContext& ui, Commands& out);
  FigureArea area_;
  double clock_ = 0;
  std::optional<ViewFigure> figure_;
  // what figure_ was drawn from: the view, its data (held, so a new computation never reuses its
  // address), the starts' key and the episode shown
  std::optional<std::tuple<GameView, std::shared_ptr<const GameViewData>, std::uint64_t, std::size_t>> key_;
};

}  // namespace ta::app
