#include "dqn/game_values.hpp"

#include <algorithm>
#include <cmath>

#include "dqn/network_algebra.hpp"

namespace ta::dqn {

FixedLayoutValues fixed_layout_values(NetworkSet& set, const TaskExpr& expr) {
  const GameInputs inputs(set.image_size());
  const NetworkValues values = set.predicate_values(fixed_layout_queries(inputs, set.setting()));
  const game::GameOracle exact(set.setting(), set.value_spec());
  FixedLayoutValues out{set.goals_of(expr), evf_of_fixed_layout(compose_values(expr, values), values.actions), {}, {}};
  out.exact = exact.evf(out.goals);
  out.policy = out.learned.greedy_policy();
  return out;
}

RelaxedValues relaxed_values(NetworkSet& set, const TaskExpr& expr, const game::Layout& layout) {
  const GameInputs inputs(set.image_size());
  game::ObjectMask all;
  all.fill(true);
  RelaxedValues out{layout, set.goals_of(expr), {}, game::relaxed_evf(layout, all, set.goals_of(expr), set.value_spec())};
  constexpr std::size_t kA = 4, kCells = game::kBoardSize * game::kBoardSize;
  out.learned.assign(kCells * game::kObjects * kA, NAN);
  std::vector<game::GameState> boards;
  for (const Cell c : game::free_cells())
    if (std::find(layout.objects.begin(), layout.objects.end(), c) == layout.objects.end()) {
      game::Layout at = layout;
      at.player = c;
      boards.push_back({at, all});
    }
  const QueryBatch q = states_queries(game::Setting::Relaxed, boards, 0, boards.size(), inputs);
  const std::vector<float> v = compose_values(expr, set.predicate_values(q));
  for (std::size_t i = 0; i < v.size(); ++i) {
    const std::size_t sample = i / kA;
    const Cell p = boards[sample / game::kObjects].layout.player;
    out.learned[(static_cast<std::size_t>(p.row * game::kBoardSize + p.col) * game::kObjects + q.goals[sample]) * kA + i % kA] = v[i];
  }
  // the exact table also has values where a present desired object stands: not a player's cell here
  for (const Cell c : layout.objects)
    for (std::size_t k = 0; k < game::kObjects * kA; ++k) out.exact[static_cast<std::size_t>(c.row * game::kBoardSize + c.col) * game::kObjects * kA + k] = NAN;
  return out;
}

GameEpisode play_episode(NetworkSet& set, const TaskExpr& expr, const game::Layout& layout) {
  const GameInputs inputs(set.image_size());
  const BatchPolicy policy = composed_policy(set, expr, inputs);
  game::GameEnv env(set.setting(), set.goals_of(expr), 10);  // pictures unused
  env.reset_to(layout);
  GameEpisode out;
  out.cells.push_back(env.state().layout.player);
  out.present.push_back(env.state().present);
  while (!env.state().done) {
    env.step(policy({env.state()}).at(0));
    out.cells.push_back(env.state().layout.player);
    out.present.push_back(env.state().present);
  }
  out.collected = env.state().collected;
  return out;
}

ComposedReturns composed_returns(NetworkSet& set, const std::vector<std::string>& tasks) {
  const NetworkValues values = set.predicate_values(fixed_layout_queries(GameInputs(set.image_size()), set.setting()));
  const game::GameOracle oracle(set.setting());
  ComposedReturns out;
  for (const std::string& t : tasks) {
    const TaskExpr expr = set.parse(t);
    const GoalSet goals = set.goals_of(expr);
    const std::vector<int> policy = evf_of_fixed_layout(compose_values(expr, values), values.actions).greedy_policy();
    out.tasks.push_back(t);
    out.goals.push_back(goals);
    out.returns.push_back(returns_from_every_start(oracle.family(), oracle.grid_task(goals), policy, oracle.optimal_values(goals), 50));
  }
  return out;
}

std::vector<double> relaxed_goal_values(const std::vector<double>& q, std::size_t goal) {
  constexpr std::size_t kA = 4, kCells = game::kBoardSize * game::kBoardSize;
  std::vector<double> out(kCells, NAN);
  for (std::size_t p = 0; p < kCells; ++p) {
    double best = -INFINITY;
    bool any = false;
    for (std::size_t a = 0; a < kA; ++a) {
      const double x = q[(p * game::kObjects + goal) * kA + a];
      if (std::isnan(x)) continue;
      any = true;
      best = std::max(best, x);
    }
    if (any) out[p] = best;
  }
  return out;
}

}  // namespace ta::dqn
