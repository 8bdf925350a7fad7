#pragma once
// What the game's views and figures show of one composed task (thesis Figs. 4.6, 4.7, 5.12-5.15,
// 5.19, 5.20): the composed networks' EVF beside the exact one under the same rewards, the GPI
// policy, and greedy episodes played in the game itself. Data only; render/ draws it.
#include <vector>

#include "dqn/dqn_eval.hpp"
#include "evf/evf.hpp"
#include "dqn/game_episode.hpp"
#include "game/game_oracle.hpp"
#include "dqn/network_set.hpp"
#include "evf/rollouts.hpp"

namespace ta::dqn {

// dsp and discounted, on the fixed layout.
struct FixedLayoutValues {
  GoalSet goals;
  Evf learned, exact;       // Q̄(s, o, a) over the oracle's states, goals in object order
  std::vector<int> policy;  // GPI of `learned`, per state
};
FixedLayoutValues fixed_layout_values(NetworkSet& set, const TaskExpr& expr);

// relaxed, on one layout (all objects present): per board cell p, goal g and move a at
// (p * 6 + g) * 4 + a; NaN on walls and on the objects' cells.
struct RelaxedValues {
  game::Layout layout;
  GoalSet goals;
  std::vector<double> learned, exact;
};
RelaxedValues relaxed_values(NetworkSet& set, const TaskExpr& expr, const game::Layout& layout);

// The composed task's greedy episode from a layout (the fixed one with the player at `start` for
// dsp and discounted), played in the game (at most 50 steps).
GameEpisode play_episode(NetworkSet& set, const TaskExpr& expr, const game::Layout& layout);

// Each task composed and its GPI policy played from every start of the fixed layout (dsp,
// discounted), its returns beside V* under the setting's own rewards.
struct ComposedReturns {
  std::vector<std::string> tasks;
  std::vector<GoalSet> goals;
  std::vector<StartReturns> returns;
};
ComposedReturns composed_returns(NetworkSet& set, const std::vector<std::string>& tasks);

}  // namespace ta::dqn
