#pragma once
// Networks judged against the game's oracle: a network's Q̄ over the fixed layout as an EVF table
// (so the one EVF algebra composes networks like tables), and a policy's returns from every start
// against the optimal ones.
#include <vector>

#include "evf.hpp"
#include "game_inputs.hpp"
#include "network.hpp"

namespace ta::dqn {

// Q̄(s, o, a) of the network for every board s and goal object o (states in the oracle's order).
Evf network_evf(nn::Network<float>& net, const GameInputs& inputs);

struct PolicyScore {
  std::size_t starts = 0, optimal_starts = 0;  // optimal: the return equals V* within 1e-6
  double mean_return_gap = 0;                  // mean over starts of V* - return
  double optimal_fraction() const { return starts ? static_cast<double>(optimal_starts) / static_cast<double>(starts) : 0.0; }
};
// A greedy policy (one action per board) played on the task from every start (at most 50 steps).
PolicyScore score_policy(const game::GameOracle& oracle, const GoalSet& task, const std::vector<int>& policy);

// Per goal object: the largest |Q̄_net - Q̄*| over states and actions (the EVF error).
std::vector<double> evf_errors(const Evf& learned, const Evf& exact);

}  // namespace ta::dqn
