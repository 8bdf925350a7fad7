#include "dqn/dqn_eval.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include "dqn/exact_composition.hpp"
#include "game/game_oracle.hpp"
#include "dqn/network_algebra.hpp"
#include "game/objects.hpp"
#include "algebra/task_lattice.hpp"
#include "evf/rollouts.hpp"

namespace ta::dqn {

Evf network_evf(nn::Network<float>& net, const GameInputs& inputs) {
  nn::Tensor<float> batch = inputs.batch(static_cast<int>(inputs.boards() * game::kObjects));
  for (std::size_t s = 0; s < inputs.boards(); ++s)
    for (std::size_t g = 0; g < game::kObjects; ++g) inputs.write(batch, static_cast<int>(s * game::kObjects + g), s, g);
  return evf_of_fixed_layout(net.predict(batch), net.outputs());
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
    out.optimal_starts += is_optimal_return(r.returns[s], best[s]);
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

namespace {

constexpr std::size_t kStatesPerPass = 32;  // 192 pictures: the patch matrices stay near 30 MB

// GPI actions of states by slices: values(queries) gives N x actions values for the slice.
std::vector<int> gpi_actions(game::Setting setting, const std::vector<game::GameState>& states, const GameInputs& inputs,
                             const std::function<std::vector<float>(const QueryBatch&)>& values) {
  std::vector<int> out;
  for (std::size_t first = 0; first < states.size(); first += kStatesPerPass) {
    const std::size_t count = std::min(kStatesPerPass, states.size() - first);
    const QueryBatch q = states_queries(setting, states, first, count, inputs);
    const std::vector<float> v = values(q);
    for (std::size_t i = 0; i < count; ++i) out.push_back(gpi_action(v, q.actions, static_cast<int>(i * game::kObjects), static_cast<int>(game::kObjects)));
  }
  return out;
}

}  // namespace

RelaxedScore play_relaxed(const GoalSet& task, const BatchPolicy& policy, std::size_t layouts, std::uint64_t seed,
                          const std::function<void(std::size_t done, std::size_t total)>& progress) {
  RelaxedScore out;
  if (task.empty()) return out;  // nothing to collect: no success to count
  const game::GameRewards r = game::rewards_of(game::Setting::Relaxed);
  // at most kBlock games at a time, their environments reused, so memory does not grow with --layouts
  constexpr std::size_t kBlock = 1024;
  std::vector<std::unique_ptr<game::GameEnv>> envs;
  for (std::size_t i = 0; i < std::min(layouts, kBlock); ++i) envs.push_back(std::make_unique<game::GameEnv>(game::Setting::Relaxed, task, 10));  // pictures unused
  Rng rng(seed);
  for (std::size_t first = 0; first < layouts; first += kBlock) {
    const std::size_t n = std::min(kBlock, layouts - first);
    std::vector<double> best, ret(n, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
      envs[i]->reset_to(game::random_layout(rng));
      best.push_back(game::relaxed_optimal_return(envs[i]->state().layout, task).value_or(r.step * 50));
    }
    for (;;) {
      std::vector<std::size_t> active;
      std::vector<game::GameState> states;
      for (std::size_t i = 0; i < n; ++i)
        if (!envs[i]->state().done) {
          active.push_back(i);
          states.push_back(envs[i]->state());
        }
      if (active.empty()) break;
      const std::vector<int> actions = policy(states);
      for (std::size_t k = 0; k < active.size(); ++k) ret[active[k]] += envs[active[k]]->step(actions[k]).reward;
    }
    for (std::size_t i = 0; i < n; ++i) {
      out.successes += envs[i]->state().collected >= 0;
      out.optimal += is_optimal_return(ret[i], best[i]);
      out.mean_return_gap += (best[i] - ret[i]) / static_cast<double>(layouts);
    }
    if (progress) progress(first + n, layouts);
  }
  out.layouts = layouts;
  return out;
}

BatchPolicy network_policy(nn::Network<float>& net, const GameInputs& inputs, game::Setting setting, const std::vector<bool>& goals) {
  return [&net, &inputs, setting, goals](const std::vector<game::GameState>& states) {
    return gpi_actions(setting, states, inputs, [&](const QueryBatch& q) {
      std::vector<float> values = net.predict(q.input);
      set_values_outside(values, q, goals, -INFINITY);  // GPI over the goal buffer alone
      return values;
    });
  };
}

std::vector<double> relaxed_evf_errors(nn::Network<float>& net, const std::vector<bool>& goals, const GameInputs& inputs, const GoalSet& task,
                                       const RewardSpec& values, std::size_t layouts, std::uint64_t seed) {
  std::vector<double> errors;
  Rng rng(seed);
  game::ObjectMask all;
  all.fill(true);
  for (std::size_t k = 0; k < layouts; ++k) {
    game::Layout layout = game::random_layout(rng);
    const std::vector<double> exact = game::relaxed_evf(layout, all, task, values);
    std::vector<game::GameState> boards;
    for (const Cell c : game::free_cells())
      if (std::find(layout.objects.begin(), layout.objects.end(), c) == layout.objects.end()) {
        layout.player = c;
        boards.push_back({layout, all});
      }
    const QueryBatch q = states_queries(game::Setting::Relaxed, boards, 0, boards.size(), inputs);
    const std::vector<float> v = net.predict(q.input);
    const auto actions = static_cast<std::size_t>(q.actions);
    for (std::size_t i = 0; i < v.size(); ++i) {
      const std::size_t sample = i / actions, g = q.goals[sample];
      const Cell p = boards[sample / game::kObjects].layout.player;
      const double x = exact[(static_cast<std::size_t>(p.row * game::kBoardSize + p.col) * game::kObjects + g) * actions + i % actions];
      if (goals.at(g)) errors.push_back(std::abs(v[i] - x));
    }
  }
  return errors;
}

BatchPolicy composed_policy(NetworkSet& set, const TaskExpr& expr, const GameInputs& inputs) {
  return [&set, expr, &inputs](const std::vector<game::GameState>& states) {
    return gpi_actions(set.setting(), states, inputs, [&](const QueryBatch& q) { return compose_values(expr, set.predicate_values(q)); });
  };
}

ComposedRelaxedResult evaluate_composed_relaxed(NetworkSet& set, const std::vector<std::string>& tasks, std::size_t layouts, std::uint64_t seed,
                                                const std::function<void(std::size_t done, std::size_t total)>& progress, ComposedValues values) {
  ComposedRelaxedResult out;
  const GameInputs inputs(set.image_size());
  std::size_t with_goals = 0;
  double success = 0, optimal = 0;
  for (const std::string& t : tasks) {
    const TaskExpr e = set.parse(t);
    out.tasks.push_back(t);
    out.goals.push_back(set.goals_of(e));
    const BatchPolicy policy = values == ComposedValues::Exact ? exact_composed_policy(set, e) : composed_policy(set, e, inputs);
    out.scores.push_back(play_relaxed(out.goals.back(), policy, layouts, seed));
    if (out.scores.back().layouts) {
      success += out.scores.back().success_rate();
      optimal += out.scores.back().optimal_fraction();
      out.mean_return_gap += out.scores.back().mean_return_gap;
      ++with_goals;
    }
    if (progress) progress(out.tasks.size(), tasks.size());
  }
  if (with_goals) {
    out.success_rate = success / static_cast<double>(with_goals);
    out.optimal_fraction = optimal / static_cast<double>(with_goals);
    out.mean_return_gap /= static_cast<double>(with_goals);
  }
  return out;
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
