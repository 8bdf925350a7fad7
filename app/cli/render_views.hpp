#pragma once
// The views `render` draws, for both domains: the pieces of a trajectories view (so it can be
// drawn once or animated) and the game's views from its networks.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "temporal_views.hpp"
#include "view_figures.hpp"

namespace ta::cli {

struct TrajectoryView {
  render::PolicyData policy;
  std::vector<render::Path> paths;
  std::string title;
  render::Scale scale;
};

struct GameViewArgs {
  std::string setting, expr, view;
  std::vector<std::string> load, starts;  // starts: 'r,c' cells (default: the corners; relaxed: the layout's start)
  std::uint64_t seed = 1;                 // relaxed: the random layout shown
  std::optional<render::ColorMap> colors;
};
// evf, policy or trajectories of a composed task of the game; trajectories or automaton of a
// temporal formula (beyond the thesis: the planner's episodes from the networks).
render::Figure game_view_figure(const GameViewArgs& a);
TrajectoryView game_trajectory_view(const GameViewArgs& a);
bool is_game_formula(const GameViewArgs& a);  // the expression is a temporal formula
figures::GameTemporalScene game_temporal_view(const GameViewArgs& a);

}  // namespace ta::cli
