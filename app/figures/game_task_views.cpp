#include "game_task_views.hpp"

#include <algorithm>
#include <cmath>

#include "rollouts.hpp"
#include "view_figures.hpp"

namespace ta::figures {

using namespace render;

GameTaskViews game_task_views(dqn::NetworkSet& set, const TaskExpr& expr, const game::Layout& relaxed_layout) {
  if (set.setting() == game::Setting::Relaxed) {
    const dqn::RelaxedView v = dqn::relaxed_view(set, expr, relaxed_layout);
    GridDomain board(game::board_map(relaxed_layout));
    const auto learned = object_values(v.learned), exact = object_values(v.exact);
    GameTaskViews out{board, board_values(board, max_over_objects(learned)), board_values(board, max_over_objects(exact)), relaxed_arrows(v.learned),
                      relaxed_arrows(v.exact), {}};
    out.evf = game_evf_grid(out.board, learned, exact);
    return out;
  }
  const dqn::FixedLayoutView v = dqn::fixed_layout_view(set, expr);
  const game::GameOracle oracle(set.setting());
  const GridDomain& board = oracle.domain();
  return {board,
          state_values(board, v.learned.values()),
          state_values(board, v.exact.values()),
          arrows_of(board, v.policy),
          arrows_of(board, v.exact.greedy_policy()),
          game_evf_grid(board, object_values(board, v.learned), object_values(board, v.exact))};
}

std::vector<Path> game_paths(dqn::NetworkSet& set, const TaskExpr& expr, const game::Layout& relaxed_layout, const std::vector<Cell>& starts) {
  std::vector<Path> out;
  for (std::size_t i = 0; i < starts.size(); ++i) {
    game::Layout layout = set.setting() == game::Setting::Relaxed ? relaxed_layout : game::fixed_layout();
    layout.player = starts[i];
    out.push_back(path_of(dqn::play_episode(set, expr, layout), path_color(i)));
  }
  return out;
}

// One box per task of the return gaps V*(s) - G(s) over the 58 starts; the red count: starts
// where the composed policy is not optimal.
BoxPlotData game_return_gaps(dqn::NetworkSet& set) {
  const dqn::ComposedReturns r = dqn::composed_returns(set, dqn::all_game_tasks());
  BoxPlotData plot{"All 64 tasks composed from Blue, Purple and Square (" + std::string(game::setting_name(set.setting())) + "): return gap to the optimum from each of the 58 starts",
                           "V*(s) − return", {}, "off", 0.25};
  for (std::size_t t = 0; t < r.tasks.size(); ++t) {
    const StartReturns& sr = r.returns[t];
    std::vector<double> gaps;
    for (std::size_t k = 0; k < sr.returns.size(); ++k) gaps.push_back(sr.optimal[k] - sr.returns[k]);
    const ReturnSummary g = summarise_returns(gaps);
    std::string bits;
    for (std::size_t o = 0; o < game::kObjects; ++o) bits += r.goals[t].contains(o) ? '1' : '0';
    // whiskers to the extremes: a few non-optimal starts are what this figure is for
    plot.boxes.push_back({bits, g.q1, g.median, g.q3, g.min, g.max, sr.returns.size(), sr.returns.size() - sr.optimal_starts, false, 0});
  }
  return plot;
}


}  // namespace ta::figures
