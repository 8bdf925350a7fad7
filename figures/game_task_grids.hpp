#pragma once
// The object game's views of one composed task, computed from a network set (core's views,
// episodes and returns) and turned into figure data by render/'s conversions: what the app's game
// views, `render --game` and the game figures draw.
#include <vector>

#include "game_data.hpp"
#include "dqn/game_values.hpp"

namespace ta::figures {

using render::BoxPlotData;
using render::CellGrid;
using render::EvfGridData;
using render::Path;

// Everything the game's views draw of one composed task: on the fixed layout (dsp, discounted)
// or on `layout` (relaxed), the networks' and the exact values with their GPI arrows, and the
// per-goal maps (game_evf_grid).
struct GameTaskGrids {
  GridDomain board;
  CellGrid learned, exact;
  std::vector<int> learned_arrows, exact_arrows;
  EvfGridData evf;
  EvfGridData difference;  // networks - exact, per object and of the max over goals (one row)
};
GameTaskGrids game_task_grids(dqn::NetworkSet& set, const TaskExpr& expr, const game::Layout& relaxed_layout);
// Greedy episodes of the composed task from each start (the fixed layout with the player there;
// relaxed: `relaxed_layout` with the player there), coloured by path_color.
std::vector<Path> game_paths(dqn::NetworkSet& set, const TaskExpr& expr, const game::Layout& relaxed_layout, const std::vector<Cell>& starts);
// The same episodes with the objects left at every step (the pixel board's animation).
std::vector<dqn::GameEpisode> game_episodes(dqn::NetworkSet& set, const TaskExpr& expr, const game::Layout& relaxed_layout, const std::vector<Cell>& starts);
std::vector<Path> game_paths(const std::vector<dqn::GameEpisode>& episodes);

// All 64 tasks composed from the set (dsp, discounted): per task a box of the return gaps
// V*(s) - return over the 58 starts, labelled by its objects' bits, and the starts not optimal;
// the y axis from 0 to `top`, the largest gap rounded up to a quarter, its tick to suit.
struct RangedBoxPlot {
  BoxPlotData plot;
  double top = 0.25;
};
RangedBoxPlot game_return_gaps(dqn::NetworkSet& set);
// The same 64 tasks' EVF errors (max over states, goals and actions of |Q_net - Q*|), one bar each
// (a box from 0 to the error), labelled alike; the y axis from 0 to `top`.
RangedBoxPlot game_evf_errors(dqn::NetworkSet& set);

}  // namespace ta::figures
