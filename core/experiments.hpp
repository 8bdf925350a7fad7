#pragma once
// The thesis's sample-complexity experiments as plain results, for the CLI (JSON) and the figures
// alike. Reference protocol: ε = 1, α = 1, γ = 1, goal reward 1, step reward -0.01, converged when
// every entry is within 1e-5 of the exact table, checked every step.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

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

struct MeanSd {
  double mean = 0, sd = 0;
};
MeanSd mean_sd(const std::vector<double>& x);
// Cumulative sums along each run, then mean and sd over runs, per position.
std::vector<MeanSd> cumulative(const std::vector<std::vector<double>>& runs);

}  // namespace ta
