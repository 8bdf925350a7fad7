#pragma once
// The View panel: a tab per view, the current view's figure (rebuilt only when what it is drawn
// from changes) and what clicks on it mean.
#include <optional>

#include "commands.hpp"
#include "figure_area.hpp"
#include "ui_context.hpp"
#include "trajectory_player.hpp"
#include "view_tabs.hpp"

namespace ta::app {

class ViewPanel {
 public:
  View view = View::Evf;
  bool select_tab = true;  // the next draw makes `view` the selected tab
  TrajectoryPlayer player;
  LawsTab laws;
  ExperimentsTab experiments;
  TourTab tour;

  void select(View v) {
    view = v;
    select_tab = true;
  }
  // A presenter's clicker steps the Tour; from another view it first opens the Tour where it was left.
  void present_step(int delta) { view == View::Tour ? tour.go(delta) : select(View::Tour); }
  void draw(const MapContent& s, const MapEditing& e, const UiContext& ui, Commands& out);
  // The current view's figure (Export writes it).
  const ViewFigure& figure(const MapContent& s, const MapEditing& e, const UiContext& ui);
  const render::Style& figure_style() const { return area_.style(); }

 private:
  // everything a view is drawn from: the figure is rebuilt when it changes
  struct Key {
    View view;
    std::uint64_t result, laws, experiment, temporal;
    bool experiment_running;
    MapEditing editing;
    std::size_t law_row, shown;
    GoalSet picked;
    std::vector<std::size_t> starts;
    std::optional<Cell> problem;
    bool operator==(const Key&) const = default;
  };
  Key key(const MapContent& s, const MapEditing& e, const UiContext& ui) const;
  ViewFigure build(const MapContent& s, const MapEditing& e, const UiContext& ui, const Key& k);
  void tabs(const UiContext& ui);
  void state_banner(const MapContent& s, const UiContext& ui, Commands& out) const;
  void clicked(const MapContent& s, const MapEditing& e, const FigureInput& in, const ViewFigure& f, Commands& out);

  FigureArea area_;
  std::optional<ViewFigure> figure_;
  std::optional<Key> key_;
};

}  // namespace ta::app
