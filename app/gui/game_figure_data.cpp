#include "game_figure_data.hpp"

#include <cmath>
#include <cstdio>

#include "dqn/dqn_eval.hpp"

namespace ta::app {

namespace {

// relaxed: each layout is a game played by the composed networks, 6-19 ms each with the shipped
// ones (1000 took 6-19 s a task in `dqn eval`); 100 judge a success rate to about ±5%
constexpr std::size_t kLawLayouts = 100;

// A mean of float32 gaps that are all zero can print as -0.0000: shown as 0 below the last digit.
double shown_gap(double gap, double digit) { return std::abs(gap) < digit / 2 ? 0.0 : gap; }

GameLaws laws_of(dqn::NetworkSet& set, const GameSnapshot& in) {
  char line[256];
  if (in.setting == game::Setting::Relaxed) {
    auto score = [&](dqn::ComposedValues values) {
      const dqn::RelaxedScore s = dqn::evaluate_composed_relaxed(set, {in.task}, kLawLayouts, 1, {}, values).scores[0];
      std::snprintf(line, sizeof line, "success %.1f%%, optimal %.1f%%, mean return gap %.3f", 100 * s.success_rate(), 100 * s.optimal_fraction(),
                    shown_gap(s.mean_return_gap, 1e-3));
      return std::string(line);
    };
    GameLaws laws{in.title + " on " + std::to_string(kLawLayouts) + " seeded layouts\nthe networks composed: " + score(dqn::ComposedValues::Networks), std::nullopt, std::nullopt, {}};
    // the game's own ceiling (5.5.2: each task its own absorbing set): exact EVFs through the same
    // algebra; undefined for undiscounted values, where an unreachable goal is worth -inf
    if (set.value_spec().gamma < 1.0) laws.ceiling = "exact EVFs composed (the game's own ceiling, 5.5.2): " + score(dqn::ComposedValues::Exact);
    return laws;
  }
  const dqn::ComposedResult r = dqn::evaluate_composed(set, {in.task});
  const dqn::TableScore& s = r.scores[0];
  std::snprintf(line, sizeof line, "%s: optimal from %zu of %zu starts, mean return gap %.4f, EVF error %.3f", in.title.c_str(), s.policy.optimal_starts,
                s.policy.starts, shown_gap(s.policy.mean_return_gap, 1e-4), s.evf_error_max());
  return {line, figures::game_return_gaps(set), figures::game_evf_errors(set), std::nullopt};
}

}  // namespace

GameFigureData compute_game_figure_data(const GameSnapshot& in, const GameFigureData* previous, const std::function<void()>& check) {
  dqn::NetworkSet set(in.setting, in.nets, in.values);
  const TaskExpr expr = set.parse(in.task);
  const bool same_views = previous && previous->views_key == in.views_key;
  GameFigureData out{in.views_key, in.starts_key, in.setting, in.layout, in.title, same_views ? previous->views : figures::game_task_grids(set, expr, in.layout), {}, {}, {}, {}};
  check();
  if (same_views && previous->starts_key == in.starts_key) {
    out.episodes = previous->episodes;
    out.paths = previous->paths;
    out.temporal = previous->temporal;
  } else if (!in.formula.empty()) {
    out.temporal = figures::game_temporal_scene(set, in.formula, in.layout, in.starts);
  } else {
    out.episodes = figures::game_episodes(set, expr, in.layout, in.starts);
    out.paths = figures::game_paths(out.episodes);
  }
  check();
  if (same_views && previous->laws) out.laws = previous->laws;
  else if (in.laws && !in.formula.empty()) out.laws = GameLaws{in.title + ": a temporal formula, judged against the exact product in Trajectories", {}, {}, {}};
  else if (in.laws) out.laws = laws_of(set, in);
  return out;
}

}  // namespace ta::app
