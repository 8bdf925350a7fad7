#pragma once
// Temporal tasks in the object game, dsp and discounted. The fixed layout is a map whose goals are
// the objects (game::GameOracle), so the product, the oracle and both agents are the map's; the
// game brings its vocabulary (the predicates over objects), the objects' order (formulas and
// automata read objects in object order, the grid in its own) and EVFs from networks.
#include <string>
#include <vector>

#include "dqn/network_set.hpp"
#include "game/game_oracle.hpp"
#include "temporal/temporal_report.hpp"

namespace ta {

// The formula's automaton over the six objects, in object order (thesis 4.4.2's predicates).
Automaton compile_game_automaton(const std::string& formula);
// The same automaton with the objects in the grid's goal order (the product's).
Automaton in_grid_order(const Automaton& object_order, const game::GameOracle& oracle);
// The predicates as base tasks of the grid (their goals in the grid's order).
BaseTasks grid_predicates(const game::GameOracle& oracle);

// The agents' EVFs: the oracle's exact tables, or the set's networks (Q̄_SUP's network for the
// planner; the composed networks for the skill machine), both with goals in the grid's order.
EvfSource exact_game_source(const game::GameOracle& oracle);
EvfSource network_source(dqn::NetworkSet& set, const game::GameOracle& oracle);

// The formula judged from the fixed layout's 58 starts: the report's automaton in object order.
TemporalReport judge_game_temporal(const game::GameOracle& oracle, const std::string& formula, const EvfSource& evfs,
                                   const std::vector<TemporalAgent>& agents);

}  // namespace ta
