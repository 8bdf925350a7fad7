#include "temporal/game_temporal.hpp"

#include <memory>

#include "dqn/dqn_eval.hpp"
#include "game/objects.hpp"

namespace ta {

Automaton compile_game_automaton(const std::string& formula) {
  return compile_automaton(parse_formula(formula, game::predicate_names()), game::predicate_goals(), game::kObjects);
}

Automaton in_grid_order(const Automaton& object_order, const game::GameOracle& oracle) {
  Automaton grid = object_order;
  for (std::size_t q = 0; q < grid.states; ++q)
    for (std::size_t o = 0; o < game::kObjects; ++o) grid.next[q * grid.goals + oracle.goal_of_object(o)] = object_order.next[q * grid.goals + o];
  return grid;
}

BaseTasks grid_predicates(const game::GameOracle& oracle) {
  BaseTasks b{game::predicate_names(), {}};
  for (const GoalSet& objects : game::predicate_goals()) b.sets.push_back(oracle.grid_goals(objects));
  return b;
}

EvfSource exact_game_source(const game::GameOracle& oracle) {
  std::vector<Evf> bases;
  for (const GoalSet& objects : game::predicate_goals()) bases.push_back(oracle.in_grid_order(oracle.evf(objects)));
  return table_source(oracle.family(), std::move(bases), oracle.in_grid_order(oracle.evf(GoalSet(game::kObjects, true))));
}

EvfSource network_source(dqn::NetworkSet& set, const game::GameOracle& oracle) {
  // every network run once over the fixed layout's boards; each skill composes their outputs
  auto values = std::make_shared<const dqn::NetworkValues>(set.predicate_values(dqn::fixed_layout_queries(dqn::GameInputs(set.image_size()), set.setting())));
  auto table = [values, &oracle](const TaskExpr& e) { return oracle.in_grid_order(dqn::evf_of_fixed_layout(dqn::compose_values(e, *values), values->actions)); };
  return {table(TaskExpr::top()), set.value_spec(), table};
}

TemporalReport judge_game_temporal(const game::GameOracle& oracle, const std::string& formula, const EvfSource& evfs,
                                   const std::vector<TemporalAgent>& agents) {
  const Automaton objects = compile_game_automaton(formula);
  TemporalReport r = judge_temporal(oracle.family(), grid_predicates(oracle), in_grid_order(objects, oracle), evfs, agents);
  r.automaton = objects;
  return r;
}

}  // namespace ta
