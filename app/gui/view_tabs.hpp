#pragma once
// The map's view tabs that are more than a figure: the Laws table, the Experiments runner and
// the Tour. Each owns its state and asks for jobs by command.
#include <map>
#include <optional>
#include <string>

#include "commands.hpp"
#include "figure_area.hpp"
#include "ui_context.hpp"

namespace ta::app {

struct LawsTab {
  std::size_t row = 0;         // the law whose map is shown
  std::uint64_t shown = 0;     // the laws snapshot the table last showed
  std::uint64_t checked = 0;   // the result version laws were last asked for
  bool reveal = false;         // the table scrolls to the row new results selected

  // New results select their worst law: called before the map is built, so the row lit and the
  // map drawn are the same law in every frame.
  void follow(const UiContext& ui);
  // the table beside the map of the selected law (drawn by `area`)
  void draw(const MapContent& s, const UiContext& ui, Commands& out, const ViewFigure& map, FigureArea& area);
};

struct ExperimentsTab {
  int choice = 0, runs = 5;

  std::string chosen() const { return choice == 0 ? "samples" : "forty-goals"; }
  void draw(const MapContent& s, const UiContext& ui, Commands& out, const ViewFigure& plot, FigureArea& area);
};

struct TourTab {
  int step = 0;
  std::map<std::string, ViewFigure> figures;  // the canonical figures shown so far, by name
  std::optional<ViewFigure> standard;          // standard value functions vs EVFs

  static int step_count();
  void go(int delta);  // the next or previous step, clamped to the first and the last
  void draw(const MapContent& s, const UiContext& ui, FigureArea& area);
};

}  // namespace ta::app
