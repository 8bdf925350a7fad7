#pragma once
// Temporal tasks in the relaxed game (thesis 5.5.2's rules): entering an object's cell collects it,
// which is the event (the object gone); layouts are random. Per layout the oracle searches the
// product of (player cell, objects left, automaton state) breadth first (every move costs the step
// reward, so the shortest way to each ending is the best); the agents act from the relaxed networks'
// values of each board they see.
#include <functional>
#include <string>
#include <vector>

#include "dqn/network_set.hpp"
#include "game/board.hpp"
#include "temporal/temporal_report.hpp"

namespace ta {

// A board's values: Q̄(board, g, a) of the task `expr` composed, at [g * 4 + a] (the relaxed
// networks', or the exact ones), and the rewards they are in.
struct BoardValueSource {
  std::function<std::vector<double>(const game::Layout&, const game::ObjectMask&, const TaskExpr&)> q;
  RewardSpec values;
};
BoardValueSource network_board_values(dqn::NetworkSet& set);
BoardValueSource exact_board_values();

// The best return from the layout (its player, every object present), and whether it succeeds;
// nullopt when no sequence of moves ends the episode (objects out of reach).
struct RelaxedOptimum {
  double value = 0;
  bool success = false;
};
std::optional<RelaxedOptimum> relaxed_temporal_optimum(const game::Layout& layout, const Automaton& automaton, const RewardSpec& rewards);

// One episode of an agent (at most step_limit moves): the planner re-plans at every move over the
// events that move the automaton (each goal valued by V̄_SUP of the board it is seen from); the
// skill machine follows, per automaton state, the composed skill of the transition it aims for.
struct RelaxedEpisode {
  std::vector<Cell> cells;
  std::vector<std::size_t> automaton;
  std::vector<game::ObjectMask> present;
  double ret = 0;
  bool success = false, failure = false;
};
RelaxedEpisode play_relaxed(const game::Layout& layout, const Automaton& automaton, const BaseTasks& bases, const BoardValueSource& values,
                            TemporalAgent agent, int step_limit = 200);

// The oracle and the agents on `layouts` seeded random layouts: the report's scores count layouts
// as starts; `progress(done, total)` after each layout.
TemporalReport judge_relaxed_temporal(const std::string& formula, const BoardValueSource& values, const std::vector<TemporalAgent>& agents, std::size_t layouts,
                                      std::uint64_t seed, const std::function<void(std::size_t, std::size_t)>& progress = {});

}  // namespace ta
