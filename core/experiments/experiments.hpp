#pragma once
// The thesis's sample-complexity experiments as plain results, for the CLI (JSON) and the figures
// alike. Reference protocol: ε = 1, α = 1, γ = 1, goal reward 1, step reward -0.01, converged when
// every entry is within 1e-5 of the exact table, checked every step.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "evf/rollouts.hpp"

namespace ta {

using Progress = std::function<void(int run, int runs)>;

// Thesis Fig. 4.5: steps to converge per run and task, for eql, ql and model (Four Rooms).
struct SampleCounts {
  std::vector<std::string> tasks;              // minimal expressions
  std::vector<std::vector<double>> eql, ql, model;  // [run][task]
};
SampleCounts sample_counts(int runs, std::uint64_t seed, const Progress& progress = {});

// Thesis Fig. 5.18 (four-rooms-40): steps per learned table, in learning order.
struct FortyGoalSamples {
  std::vector<std::vector<double>> boolean;      // [run][table]: Q̄_SUP then the 6 generators (eql)
  std::vector<std::vector<double>> disjunctive;  // [run][goal]: single-goal tasks (ql)
  std::vector<double> stream, model;             // [run]: the 7 Boolean tables at once
  bool converged = true;
};
FortyGoalSamples forty_goal_samples(int runs, std::uint64_t seed, const Progress& progress = {});

// Thesis Fig. 5.17 and a slip sweep on Four Rooms (DSP): base EVFs are each relaxed setting's
// exact optimum, Q̄_INF comes from Q̄_SUP, and every composed policy runs `episodes` random-start
// episodes in the sparse-reward version of its task.
struct RelaxedTask {
  std::string expr;
  ReturnSummary returns;
  bool has_optimum = true;  // a task with no absorbing goal has none
  double optimal_mean_return = 0;
};
struct RelaxedSetting {
  std::string name;
  std::vector<RelaxedTask> tasks;
  std::size_t failed_episodes = 0;
};
struct SlipPoint {
  double slip = 0, composed_mean_return = 0, optimal_mean_return = 0, worst_task_gap = 0;
  std::string worst_task;
  std::size_t improper_policies = 0;
};
struct RelaxedResult {
  int step_limit = 200;
  std::vector<RelaxedSetting> settings;
  std::vector<SlipPoint> slip;
};
RelaxedResult relaxed_experiment(std::size_t episodes, std::uint64_t seed, const std::function<void(const std::string&)>& progress = {});

struct MeanSd {
  double mean = 0, sd = 0;
};
MeanSd mean_sd(const std::vector<double>& x);
// Cumulative sums along each run, then mean and sd over runs, per position.
std::vector<MeanSd> cumulative(const std::vector<std::vector<double>>& runs);

}  // namespace ta
