#pragma once
// The view area's tabs that are more than a figure: the trajectories' player, the Laws table,
// the Experiments runner and the Tour. Each owns its state and asks for jobs by command.
#include <map>
#include <optional>
#include <string>

#include "commands.hpp"
#include "figure_area.hpp"
#include "ui_context.hpp"

namespace ta::app {

// Greedy trajectories from up to four starts, drawn step by step.
struct TrajectoryPlayer {
  TrajectoryPlay play;
  const World* world = nullptr;  // the world play.starts belong to
  std::size_t longest = 0;       // steps of the longest path drawn
  bool playing = false;
  double clock = 0;

  void follow(const Session& s);  // a new map: one start near each corner, drawn whole
  void toggle();                  // Space, Play / Pause
  void add_start(std::size_t state);
  void draw_controls(const UiContext& ui);
};

struct LawsTab {
  std::size_t row = 0;         // the law whose map is shown
  std::uint64_t shown = 0;     // the laws snapshot the table last showed
  std::uint64_t checked = 0;   // the result version laws were last asked for

  // the table beside the map of the selected law (drawn by `area`)
  void draw(const Session& s, const UiContext& ui, Commands& out, const ViewFigure& map, FigureArea& area);
};

struct ExperimentsTab {
  int choice = 0, runs = 5;

  std::string chosen() const { return choice == 0 ? "samples" : "forty-goals"; }
  void draw(const Session& s, const UiContext& ui, Commands& out, const ViewFigure& plot, FigureArea& area);
};

struct TourTab {
  int step = 0;
  std::map<std::string, ViewFigure> figures;  // the canonical figures shown so far, by name
  std::optional<ViewFigure> standard;          // standard value functions vs EVFs

  void draw(const Session& s, const UiContext& ui, FigureArea& area);
};

}  // namespace ta::app
