#pragma once
// Greedy rollouts and their returns, judged against the optimal values of the exact solver.
#include <algorithm>
#include <cmath>
#include <vector>

#include "evf/evf.hpp"
#include "support/rng.hpp"
#include "problem/task_family.hpp"

namespace ta {

struct Trajectory {
  std::vector<std::size_t> states;  // from the start, including the last state
  std::vector<int> actions;
  double ret = 0.0;                 // discounted return under the task's own rewards
  bool terminated = false;
  int goal = -1;                    // the goal where it stopped, or -1
};

// Follows a deterministic policy (one action per state); with slip, draws outcomes from rng.
Trajectory rollout(const TaskFamily& family, const Task& task, const std::vector<int>& policy, std::size_t start,
                   int step_limit, Rng* rng = nullptr);

// One episode's return and whether it ended within the limit, without recording the path.
struct EpisodeOutcome {
  double ret;
  bool terminated;
};
EpisodeOutcome run_episode(const TaskFamily& family, const Task& task, const std::vector<int>& policy, std::size_t start,
                           int step_limit, Rng& rng);

// Returns of many episodes from uniform random starts, summarised for a box plot: quartiles,
// whiskers at the furthest returns within 1.5 IQR of the box, and the failures (timeouts).
struct ReturnSummary {
  std::size_t episodes = 0, failures = 0;
  double mean = 0, median = 0, q1 = 0, q3 = 0, whisker_low = 0, whisker_high = 0, min = 0, max = 0;
};
ReturnSummary summarise_random_starts(const TaskFamily& family, const Task& task, const std::vector<int>& policy,
                                      std::size_t episodes, int step_limit, Rng& rng);
// The same summary of given returns (failures left 0 for the caller).
ReturnSummary summarise_returns(std::vector<double> returns);

struct StartReturns {
  std::vector<double> returns;   // per start state (a truncated episode keeps its partial return)
  std::vector<double> optimal;   // V*(s) of the task
  std::size_t optimal_starts = 0;
  std::size_t failures = 0;      // episodes that never stopped within the step limit
  double mean_return = 0.0;
  double optimal_mean_return = 0.0;
};

// The greedy policy's return from every start state of a deterministic family, against V*.
StartReturns returns_from_every_start(const TaskFamily& family, const Task& task, const std::vector<int>& policy,
                                          const std::vector<double>& optimal_values, int step_limit = 0);

// Tolerance for "as good as optimal" when comparing returns summed in different orders.
inline constexpr double kReturnTolerance = 1e-9;
// A return is optimal when it is within kReturnTolerance (relative, at least absolute) of V*:
// the one test of "optimal from a start" for tables, networks and the relaxed game.
inline bool is_optimal_return(double ret, double optimal) { return ret >= optimal - kReturnTolerance * std::max(1.0, std::abs(optimal)); }

}  // namespace ta
