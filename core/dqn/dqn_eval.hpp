#pragma once
// Networks judged against the game's oracle: a network's Q̄ over the fixed layout as an EVF table
// (so the one EVF algebra composes networks like tables), and a policy's returns from every start
// against the optimal ones.
#include <cmath>
#include <functional>
#include <vector>

#include "evf/evf.hpp"
#include "dqn/game_inputs.hpp"
#include "nn/network.hpp"
#include "dqn/network_set.hpp"

namespace ta::dqn {

// Q̄(s, o, a) of the network for every board s and goal object o (states in the oracle's order).
Evf network_evf(nn::Network<float>& net, const GameInputs& inputs);
// The table of values over fixed_layout_queries (sample s * 6 + o); actions the setting lacks
// are -1e9.
Evf evf_of_fixed_layout(const std::vector<float>& q, int actions);

struct PolicyScore {
  std::size_t starts = 0, optimal_starts = 0;  // optimal: the return equals V* within 1e-6
  double mean_return_gap = 0;                  // mean over starts of V* - return
  double optimal_fraction() const { return starts ? static_cast<double>(optimal_starts) / static_cast<double>(starts) : 0.0; }
};
// A greedy policy (one action per board) played on the task from every start (at most 50 steps).
PolicyScore score_policy(const game::GameOracle& oracle, const GoalSet& task, const std::vector<int>& policy);

// Per goal object: the largest |Q̄_net - Q̄*| over states and actions (the EVF error).
std::vector<double> evf_errors(const Evf& learned, const Evf& exact);

// The share of starts from which the greedy policy, played in the game itself (GameEnv, at most
// 50 steps), collects an object the task desires; NaN for a task that desires none.
double success_fraction(const GoalSet& task, const std::vector<int>& policy, game::Setting setting);

// A policy of the relaxed game played on seeded random layouts (thesis 5.5.2): a success is a
// desired object collected within the 50 steps; the gap is to each layout's optimal return.
struct RelaxedScore {
  std::size_t layouts = 0, successes = 0, optimal = 0;  // optimal: the layout's best return, within 1e-6
  double mean_return_gap = 0;
  double optimal_fraction() const { return layouts ? static_cast<double>(optimal) / static_cast<double>(layouts) : NAN; }
  double success_rate() const { return layouts ? static_cast<double>(successes) / static_cast<double>(layouts) : NAN; }
};
// A policy over a batch of game states (one action each), so the networks see many boards at once.
using BatchPolicy = std::function<std::vector<int>(const std::vector<game::GameState>&)>;
// Every layout is played at once, step by step (the layouts: random_layout from Rng(seed), the
// same as GameEnv::reset after reseeding).
// `progress` hears (layouts played, layouts) after each block of 1,024.
RelaxedScore play_relaxed(const GoalSet& task, const BatchPolicy& policy, std::size_t layouts, std::uint64_t seed,
                          const std::function<void(std::size_t done, std::size_t total)>& progress = {});
// GPI on any board: argmax_a max_g Q(s, g, a), of one network over the goals it knows (its goal
// buffer), or of an expression composed from a network set over all six.
BatchPolicy network_policy(nn::Network<float>& net, const GameInputs& inputs, game::Setting setting, const std::vector<bool>& goals);
BatchPolicy composed_policy(NetworkSet& set, const TaskExpr& expr, const GameInputs& inputs);

// The relaxed game's EVF error of one network: |Q̄_net - Q̄*| at the goals it knows, for every move
// and every player cell of `layouts` seeded layouts (all objects present), Q̄* from relaxed_evf
// under the rewards the values are in.
std::vector<double> relaxed_evf_errors(nn::Network<float>& net, const std::vector<bool>& goals, const GameInputs& inputs, const GoalSet& task,
                                       const RewardSpec& values, std::size_t layouts, std::uint64_t seed);

// A task's table (learned or composed) on the fixed layout, judged: its GPI policy's returns from
// every start against the setting's optimum, and its values against the exact EVF under the
// rewards the values are in (`values`: the training's γ and wrong-goal reward).
struct TableScore {
  PolicyScore policy;
  std::vector<double> evf_errors;  // per goal object
  double success = 0;              // success_fraction
  double evf_error_max() const;
};
TableScore score_table(const Evf& table, const GoalSet& task, const game::GameOracle& setting, const game::GameOracle& values);

// The 64 tasks Blue, Purple and Square generate, as minimal expressions over them.
std::vector<std::string> all_game_tasks();

// Every task composed from a network set and judged on the fixed layout (dsp, discounted), and
// the totals: optimal (task, start) pairs over all, the mean over tasks of the mean return gap,
// the mean success rate of the tasks that desire an object.
struct ComposedResult {
  std::vector<std::string> tasks;
  std::vector<GoalSet> goals;
  std::vector<TableScore> scores;
  double optimal_fraction = 0, mean_return_gap = 0, success_rate = NAN;
};
ComposedResult evaluate_composed(NetworkSet& set, const std::vector<std::string>& tasks);
// The relaxed game: every task's composed policy on the same seeded layouts.
struct ComposedRelaxedResult {
  std::vector<std::string> tasks;
  std::vector<GoalSet> goals;
  std::vector<RelaxedScore> scores;
  double success_rate = NAN, optimal_fraction = NAN, mean_return_gap = 0;  // over the tasks that desire an object
};
// Whose values are composed: the networks', or the oracle's exact EVFs of the same learned tasks
// (exact_composition.hpp: the ceiling composition has in this game).
enum class ComposedValues { Networks, Exact };
ComposedRelaxedResult evaluate_composed_relaxed(NetworkSet& set, const std::vector<std::string>& tasks, std::size_t layouts, std::uint64_t seed,
                                                const std::function<void(std::size_t done, std::size_t total)>& progress = {},
                                                ComposedValues values = ComposedValues::Networks);

}  // namespace ta::dqn
