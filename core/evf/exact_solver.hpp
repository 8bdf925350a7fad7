#pragma once
// The ground truth: optimal extended Q̄* (thesis eq. 4.7) and standard Q* by value iteration.
// Gauss-Seidel sweeps: on deterministic maps they start from -inf, are Bellman-Ford on shortest
// paths and stop at the exact fixed point (no value changes); with slip they start from 0 and
// stop when no value moves by more than `tolerance`.
#include <vector>

#include "evf/evf.hpp"
#include "problem/task_family.hpp"

namespace ta {

struct SolveOptions {
  double tolerance = 1e-13;
  int max_sweeps = 200000;
};

struct SolveStats {
  int sweeps = 0;  // the most sweeps any goal needed
  bool converged = true;  // false only on the way to the error that max_sweeps raises
};

Evf solve_evf(const TaskFamily& family, const Task& task, const SolveOptions& opt = {}, SolveStats* stats = nullptr);
// Standard optimal Q*(s, a), layout [s * 5 + a].
std::vector<double> solve_q(const TaskFamily& family, const Task& task, const SolveOptions& opt = {}, SolveStats* stats = nullptr);

// V^π(s) of a deterministic policy (one action per state) by iterative policy evaluation: the
// exact expected return, also under slip. A policy that cannot stop from some state (improper)
// gets -inf there in DSP; `proper` says whether every value converged.
struct PolicyValues {
  std::vector<double> v;
  bool proper = true;
};
PolicyValues policy_values(const TaskFamily& family, const Task& task, const std::vector<int>& policy, const SolveOptions& opt = {});

}  // namespace ta
