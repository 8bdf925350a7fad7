#pragma once
// Tabular learners of thesis section 4.3: extended Q-learning (Algorithm 1) and standard
// Q-learning, its baseline. Each is a small type with step(n) and a snapshot, so a caller (the
// CLI, a test, a worker thread) can run, pause and resume it between calls.
#include <cstdint>
#include <optional>
#include <vector>

#include "evf/evf.hpp"
#include "problem/grid_env.hpp"
#include "learn/learner_options.hpp"
#include "problem/task_family.hpp"

namespace ta {

struct LearnerProgress {
  long steps = 0;       // environment steps so far
  long episodes = 0;    // finished episodes
  bool converged = false;
  bool diverged = false;  // a NaN or infinity appeared
};

// True while a learner may take another step.
inline bool may_continue(const LearnerProgress& p, const LearnerOptions& o) {
  return !p.converged && !p.diverged && (o.episode_budget <= 0 || p.episodes < o.episode_budget);
}

// Counts the table entries still farther than the tolerance from the target, updated on every
// write, so "converged, checked every step" costs O(1) a write; also spots NaN and infinity.
class ConvergenceTracker {
 public:
  ConvergenceTracker(const std::vector<double>& table, const std::vector<double>* target, double tolerance);
  void written(std::size_t index, double value);
  bool converged() const { return target_ && wrong_count_ == 0; }
  bool diverged() const { return diverged_; }

 private:
  const std::vector<double>* target_;
  double tolerance_;
  std::vector<bool> wrong_;
  long wrong_count_ = 0;
  bool diverged_ = false;
};

// Converged when every tracker is; diverged when any is.
void update_progress(LearnerProgress& p, const std::vector<ConvergenceTracker>& trackers);

// Algorithm 1: Q̄(s, g, a) for every goal met so far; r̄_MIN for stopping at another goal.
// Given several tasks it is the `stream` learner: one stream of experience (actions ε-greedy on
// the first task), and for each transition the off-policy extended update of every task, each
// with its own reward for that transition (they differ only at goals).
class ExtendedQLearning {
 public:
  ExtendedQLearning(const TaskFamily& family, Task task, LearnerOptions opt);
  // targets: one exact EVF per task for the convergence test (all must converge), or empty
  ExtendedQLearning(const TaskFamily& family, std::vector<Task> tasks, LearnerOptions opt,
                    std::vector<const std::vector<double>*> targets);
  // Runs up to n environment steps; stops early on convergence or divergence.
  LearnerProgress step(long n);
  const LearnerProgress& progress() const { return progress_; }
  const Evf& evf(std::size_t task = 0) const { return q_[task]; }
  Evf snapshot(std::size_t task = 0) const { return q_[task]; }
  const std::vector<bool>& known_goals() const { return known_; }

 private:
  const TaskFamily* family_;
  std::vector<Task> tasks_;
  LearnerOptions opt_;
  GridEnv env_;
  std::vector<Evf> q_;
  std::vector<bool> known_;
  std::vector<std::size_t> known_list_;
  std::vector<ConvergenceTracker> trackers_;
  LearnerProgress progress_;
  std::size_t state_;
};

// Standard Q-learning on Q(s, a), layout [s * 5 + a].
class QLearning {
 public:
  QLearning(const TaskFamily& family, Task task, LearnerOptions opt);
  LearnerProgress step(long n);
  const LearnerProgress& progress() const { return progress_; }
  const std::vector<double>& q() const { return q_; }

 private:
  const TaskFamily* family_;
  LearnerOptions opt_;
  GridEnv env_;
  std::vector<double> q_;
  ConvergenceTracker tracker_;
  LearnerProgress progress_;
  std::size_t state_;
};

}  // namespace ta
