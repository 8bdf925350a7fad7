#pragma once
// learn_tables as a run that advances in chunks: the same learners with the same seeds and
// budgets, stepped n environment steps at a time, so a caller (the app's worker thread) can show
// progress, pause and cancel between chunks and still get exactly what learn_tables returns.
#include <memory>
#include <vector>

#include "learn/learning.hpp"

namespace ta {

class ExtendedQLearning;
class ModelBasedExtendedLearner;

class LearningRun {
 public:
  // kind: exact, eql, stream or model (ql learns standard Q tables, not EVFs)
  LearningRun(const TaskFamily& family, std::vector<Task> tasks, LearnerKind kind, const LearnerOptions& opt);
  ~LearningRun();
  LearningRun(const LearningRun&) = delete;
  LearningRun& operator=(const LearningRun&) = delete;

  // Advances by up to n environment steps (exact: solves everything at once).
  void step(long n);
  bool finished() const { return finished_; }
  long samples() const;
  bool converged() const { return converged_; }
  // The task eql is learning now (stream, model, exact: 0).
  std::size_t current_task() const { return current_; }
  std::size_t task_count() const { return tasks_.size(); }
  // The EVF of every task as it is now (tasks eql has not reached yet are all zero).
  std::vector<Evf> snapshot() const;
  // Per task, the fraction of its EVF's entries already within the convergence tolerance of the
  // exact table (eql: tasks done count 1, tasks not started 0).
  std::vector<double> converged_fractions() const;
  // The exact EVFs the run converges to (its convergence targets).
  const std::vector<Evf>& exact() const { return exact_; }

 private:
  const TaskFamily* family_;
  std::vector<Task> tasks_;
  LearnerKind kind_;
  LearnerOptions opt_;
  std::vector<Evf> exact_;
  std::vector<Evf> done_;  // eql: the tables of finished tasks
  std::unique_ptr<ExtendedQLearning> eql_;
  std::unique_ptr<ModelBasedExtendedLearner> model_;
  std::size_t current_ = 0;
  long finished_samples_ = 0;
  bool finished_ = false;
  bool converged_ = true;
};

}  // namespace ta
