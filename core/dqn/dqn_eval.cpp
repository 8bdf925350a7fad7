#include "dqn_eval.hpp"

#include <algorithm>
#include <cmath>

#include "network_algebra.hpp"
#include "objects.hpp"
#include "task_lattice.hpp"
#include "rollouts.hpp"

namespace ta::dqn {

Evf network_evf(nn::Network<float>& net, const GameInputs& inputs) {
  nn::Tensor<float> batch = inputs.batch(static_cast<int>(inputs.boards() * game::kObjects));
  for (std::size_t s = 0; s < inputs.boards(); ++s)
    for (std::size_t g = 0; g < game::kObjects; ++g) inputs.write(batch, static_cast<int>(s * game::kObjects + g), s, g);
  const nn::Tensor<float>& q = net.forward(batch);
  return evf_of_fixed_layout(std::vector<float>(q.data.begin(), q.data.end()), net.outputs());
}

Evf evf_of_fixed_layout(const std::vector<float>& q, int actions) {
  const std::size_t goals = game::kObjects, states = q.size() / goals / static_cast<std::size_t>(actions);
  Evf out(states, goals, 0.0);
  for (std::size_t i = 0; i < states * goals; ++i)
    for (std::size_t a = 0; a < kActions; ++a)
      out.q[i * kActions + a] = a < static_cast<std::size_t>(actions) ? q[i * static_cast<std::size_t>(actions) + a] : -1e9;
  return out;
}

PolicyScore score_policy(const game::GameOracle& oracle, const GoalSet& task, const std::vector<int>& policy) {
  const std::vector<double> best = oracle.optimal_values(task);
  const StartReturns r = returns_from_every_start(oracle.family(), oracle.grid_task(task), policy, best, 50);
  PolicyScore out;
  out.starts = r.returns.size();
  for (std::size_t s = 0; s < out.starts; ++s) {
    const double gap = best[s] - r.returns[s];
    out.optimal_starts += std::abs(gap) <= 1e-6;
    out.mean_return_gap += gap / static_cast<double>(out.starts);
  }
  return out;
}

std::vector<double> evf_errors(const Evf& learned, const Evf& exact) {
  std::vector<double> worst(exact.goals, 0.0);
  for (std::size_t s = 0; s < exact.states; ++s)
    for (std::size_t g = 0; g < exact.goals; ++g)
      for (std::size_t a = 0; a < kActions; ++a) {
        const std::size_t i = (s * exact.goals + g) * kActions + a;
        worst[g] = std::max(worst[g], std::abs(learned.q[i] - exact.q[i]));
      }
  return worst;
}

}  // namespace ta::dqn

namespace ta::dqn {

double TableScore::evf_error_max() const { return evf_errors.empty() ? 0.0 : *std::max_element(evf_errors.begin(), evf_errors.end()); }

double success_fraction(const GoalSet& task, const std::vector<int>& policy, game::Setting setting) {
  if (task.empty()) return NAN;
  game::GameEnv env(setting, task, 10);  // the pictures are not looked at
  std::size_t successes = 0;
  const auto& cells = game::free_cells();
  for (const Cell start : cells) {
    game::Layout layout = game::fixed_layout();
    layout.player = start;
    env.reset_to(layout);
    while (!env.state().done) {
      const auto s = static_cast<std::size_t>(std::find(cells.begin(), cells.end(), env.state().layout.player) - cells.begin());
      env.step(policy.at(s));
    }
    successes += env.state().collected >= 0 && task.contains(static_cast<std::size_t>(env.state().collected));
  }
  return static_cast<double>(successes) / static_cast<double>(cells.size());
}

TableScore score_table(const Evf& table, const GoalSet& task, const game::GameOracle& setting, const game::GameOracle& values) {
  const std::vector<int> policy = table.greedy_policy();
  return {score_policy(setting, task, policy), evf_errors(table, values.evf(task)), success_fraction(task, policy, setting.setting())};
}

}  // namespace ta::dqn

namespace ta::dqn {

RelaxedScore play_relaxed(const GoalSet& task, const GamePolicy& policy, std::size_t layouts, std::uint64_t seed) {
  RelaxedScore out;
  if (task.empty()) return out;  // nothing to collect: no success to count
  game::GameEnv env(game::Setting::Relaxed, task, 10);  // the pictures are not looked at
  env.rng().reseed(seed);
  const game::GameRewards r = game::rewards_of(game::Setting::Relaxed);
  for (std::size_t i = 0; i < layouts; ++i) {
    env.reset();
    const game::Layout start = env.state().layout;
    double ret = 0;
    while (!env.state().done) ret += env.step(policy(env.state())).reward;
    const bool success = env.state().collected >= 0;
    out.successes += success;
    const double best = game::relaxed_optimal_return(start, task).value_or(r.step * 50);
    out.mean_return_gap += (best - ret) / static_cast<double>(layouts);
  }
  out.layouts = layouts;
  return out;
}

GamePolicy network_policy(nn::Network<float>& net, const GameInputs& inputs, game::Setting setting) {
  return [&net, &inputs, setting](const game::GameState& s) {
    const QueryBatch q = board_queries(setting, s.layout, s.present, inputs);
    const nn::Tensor<float>& v = net.forward(q.input);
    return gpi_action(std::vector<float>(v.data.begin(), v.data.end()), q.actions, 0, static_cast<int>(game::kObjects));
  };
}

}  // namespace ta::dqn

namespace ta::dqn {

std::vector<std::string> all_game_tasks() {
  BaseTasks gens;
  for (const std::string& name : game::generator_names()) {
    gens.names.push_back(name);
    gens.sets.push_back(game::desired_objects(game::parse_game_task(name)));
  }
  std::vector<std::string> out;
  for (const GeneratedTask& t : TaskLattice(game::kObjects, gens).enumerate()) out.push_back(print_expr(t.expression.expr, gens.names));
  return out;
}

ComposedResult evaluate_composed(NetworkSet& set, const std::vector<std::string>& tasks) {
  ComposedResult out;
  std::vector<TaskExpr> exprs;
  for (const std::string& t : tasks) exprs.push_back(set.parse(t));  // refuses names the networks cannot make
  const NetworkValues values = set.predicate_values(fixed_layout_queries(GameInputs(set.image_size()), set.setting()));
  const game::GameOracle oracle(set.setting()), value_oracle(set.setting(), set.value_spec());
  std::size_t starts = 0, optimal = 0, with_goals = 0;
  double success = 0;
  for (std::size_t i = 0; i < exprs.size(); ++i) {
    const GoalSet goals = set.goals_of(exprs[i]);
    const TableScore s = score_table(evf_of_fixed_layout(compose_values(exprs[i], values), values.actions), goals, oracle, value_oracle);
    starts += s.policy.starts;
    optimal += s.policy.optimal_starts;
    out.mean_return_gap += s.policy.mean_return_gap / static_cast<double>(exprs.size());
    if (std::isfinite(s.success)) {
      success += s.success;
      ++with_goals;
    }
    out.tasks.push_back(tasks[i]);
    out.goals.push_back(goals);
    out.scores.push_back(s);
  }
  out.optimal_fraction = starts ? static_cast<double>(optimal) / static_cast<double>(starts) : 0.0;
  if (with_goals) out.success_rate = success / static_cast<double>(with_goals);
  return out;
}

}  // namespace ta::dqn
