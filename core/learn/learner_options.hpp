#pragma once
// How a tabular learner runs: one set of options for every learner and every caller (the CLI,
// the experiments, the app's worker). The reference protocol is the default: ε = 1, α = 1,
// converged when every entry is within 1e-5 of the exact table.
#include <cstdint>
#include <vector>

namespace ta {

struct LearnerOptions {
  std::uint64_t seed = 1;
  long max_steps = 20'000'000;    // per learning run (per task for eql and ql)
  long episode_budget = 0;        // the episode-budget mode: stop after this many episodes (0: no limit)
  double alpha = 1.0;
  double epsilon = 1.0;           // probability of a uniform random action
  int episode_step_limit = 10000; // truncation of one episode
  // the convergence test: every entry within `tolerance` of `target` (learn_tables and
  // LearningRun set the target to the exact table)
  const std::vector<double>* target = nullptr;
  double tolerance = 1e-5;
  // start with every goal in G (Algorithm 1 starts empty); used by the throughput benchmark
  bool all_goals_known = false;
};

}  // namespace ta
