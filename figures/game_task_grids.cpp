#include "game_task_grids.hpp"

#include <algorithm>
#include <cmath>

#include "dqn/dqn_eval.hpp"
#include "evf/rollouts.hpp"
#include "view_figures.hpp"

namespace ta::figures {

using namespace render;

namespace {

// Per cell and object: a - b (NaN where either has no value).
std::vector<std::vector<double>> minus(const std::vector<std::vector<double>>& a, const std::vector<std::vector<double>>& b) {
  std::vector<std::vector<double>> out = a;
  for (std::size_t o = 0; o < a.size(); ++o)
    for (std::size_t i = 0; i < a[o].size(); ++i) out[o][i] = a[o][i] - b[o][i];
  return out;
}

GameTaskGrids views_of(GridDomain board, const std::vector<std::vector<double>>& learned, const std::vector<std::vector<double>>& exact,
                       std::vector<int> learned_arrows, std::vector<int> exact_arrows) {
  GameTaskGrids out{std::move(board), {}, {}, std::move(learned_arrows), std::move(exact_arrows), {}, {}};
  out.learned = board_values(out.board, max_over_objects(learned));
  out.exact = board_values(out.board, max_over_objects(exact));
  out.evf = game_evf_grid(out.board, learned, exact);
  // the difference row: each object's, and that of the max over goals
  std::vector<std::vector<double>> diff = minus(learned, exact);
  EvfGridData d = game_evf_grid(out.board, diff, diff);
  d.panels.resize(game::kObjects + 1);
  d.panel_rows = 1;
  const std::vector<double> max_l = max_over_objects(learned), max_e = max_over_objects(exact);
  std::vector<double> max_d(max_l.size());
  for (std::size_t i = 0; i < max_d.size(); ++i) max_d[i] = max_l[i] - max_e[i];
  d.panels.back().values = board_values(out.board, max_d);
  out.difference = std::move(d);
  return out;
}

// A task's label: its objects' bits, in object order.
std::string bits_of(const GoalSet& goals) {
  std::string bits;
  for (std::size_t o = 0; o < game::kObjects; ++o) bits += goals.contains(o) ? '1' : '0';
  return bits;
}

// The y axis from 0 to the largest whisker rounded up to a quarter, its tick to suit.
RangedBoxPlot with_range(BoxPlotData plot) {
  double top = 0.25;
  for (const auto& b : plot.boxes) top = std::max(top, std::ceil(b.whisker_high * 4) / 4);
  plot.tick = top <= 1 ? 0.25 : top <= 3 ? 0.5 : 1.0;
  return {std::move(plot), top};
}

}  // namespace

GameTaskGrids game_task_grids(dqn::NetworkSet& set, const TaskExpr& expr, const game::Layout& relaxed_layout) {
  if (set.setting() == game::Setting::Relaxed) {
    const dqn::RelaxedValues v = dqn::relaxed_values(set, expr, relaxed_layout);
    return views_of(GridDomain(game::board_map(relaxed_layout)), object_values(v.learned), object_values(v.exact), relaxed_arrows(v.learned),
                    relaxed_arrows(v.exact));
  }
  const dqn::FixedLayoutValues v = dqn::fixed_layout_values(set, expr);
  const GridDomain board(game::board_map(game::fixed_layout()));  // the oracle's board
  return views_of(board, object_values(board, v.learned), object_values(board, v.exact), arrows_of(board, v.policy), arrows_of(board, v.exact.greedy_policy()));
}

std::vector<dqn::GameEpisode> game_episodes(dqn::NetworkSet& set, const TaskExpr& expr, const game::Layout& relaxed_layout, const std::vector<Cell>& starts) {
  std::vector<dqn::GameEpisode> out;
  for (const Cell start : starts) {
    game::Layout layout = set.setting() == game::Setting::Relaxed ? relaxed_layout : game::fixed_layout();
    layout.player = start;
    out.push_back(dqn::play_episode(set, expr, layout));
  }
  return out;
}

std::vector<Path> game_paths(const std::vector<dqn::GameEpisode>& episodes) {
  std::vector<Path> out;
  for (const dqn::GameEpisode& e : episodes) out.push_back(path_of(e, path_color(out.size())));
  return out;
}

std::vector<Path> game_paths(dqn::NetworkSet& set, const TaskExpr& expr, const game::Layout& relaxed_layout, const std::vector<Cell>& starts) {
  return game_paths(game_episodes(set, expr, relaxed_layout, starts));
}

// One box per task of the return gaps V*(s) - G(s) over the 58 starts; the red count: starts
// where the composed policy is not optimal.
RangedBoxPlot game_return_gaps(dqn::NetworkSet& set) {
  const dqn::ComposedReturns r = dqn::composed_returns(set, dqn::all_game_tasks());
  std::size_t everywhere = 0;  // tasks optimal from every start: said in the title, since their boxes are flat
  for (const StartReturns& sr : r.returns) everywhere += sr.optimal_starts == sr.returns.size();
  BoxPlotData plot{"All 64 tasks composed from Blue, Purple and Square (" + std::string(game::setting_name(set.setting())) +
                       "): return gaps over the 58 starts; " + std::to_string(everywhere) + " of " + std::to_string(r.tasks.size()) + " optimal from every start",
                   "V*(s) − return", {}, "off", 0.25, ""};
  for (std::size_t t = 0; t < r.tasks.size(); ++t) {
    const StartReturns& sr = r.returns[t];
    std::vector<double> gaps;
    for (std::size_t k = 0; k < sr.returns.size(); ++k) gaps.push_back(sr.optimal[k] - sr.returns[k]);
    const ReturnSummary g = summarise_returns(gaps);
    // whiskers to the extremes: a few non-optimal starts are what this figure is for
    plot.boxes.push_back({bits_of(r.goals[t]), g.q1, g.median, g.q3, g.min, g.max, sr.returns.size(), sr.returns.size() - sr.optimal_starts, false, 0});
  }
  // flat boxes at 0 are the result, not a blank chart: the plot says so
  if (everywhere == r.tasks.size())
    plot.note = "Every box is flat at 0: from each of the " + std::to_string(r.returns.empty() ? 0 : r.returns[0].returns.size()) +
                " starts, each composed task's greedy return equals the optimum V*(s)";
  return with_range(std::move(plot));
}

RangedBoxPlot game_evf_errors(dqn::NetworkSet& set) {
  const dqn::ComposedResult r = dqn::evaluate_composed(set, dqn::all_game_tasks());
  BoxPlotData plot{"The same tasks' EVF error: the largest |Q_net − Q*| over states, goals and actions", "EVF error", {}, "off", 0.25, ""};
  for (std::size_t t = 0; t < r.tasks.size(); ++t) {
    const double e = r.scores[t].evf_error_max();
    plot.boxes.push_back({bits_of(r.goals[t]), 0.0, e, e, 0.0, e, 1, 0, false, 0});
  }
  return with_range(std::move(plot));
}


}  // namespace ta::figures
