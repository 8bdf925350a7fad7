#pragma once
// A model-based extended learner (beyond the thesis, whose future work asks for fewer samples):
// the dynamics are deterministic, so every (state, action) needs to be tried only once. The
// agent records each transition it sees, explores by walking (over what it already knows) to the
// nearest state with an untried action, and after every new transition re-plans Q̄ for every
// known goal on the recorded model. Untried pairs keep their initial value 0.
#include <cstdint>
#include <vector>

#include "evf/evf.hpp"
#include "problem/grid_env.hpp"
#include "learn/tabular_learner.hpp"

namespace ta {

class ModelBasedExtendedLearner {
 public:
  // Learns the EVFs of several tasks of one family from the same experience (they share the
  // model; only terminal rewards differ). opt.target, when given, is the first task's exact EVF;
  // targets (optional) has one exact EVF per task and overrides it.
  ModelBasedExtendedLearner(const TaskFamily& family, std::vector<Task> tasks, LearnerOptions opt,
                            std::vector<const std::vector<double>*> targets = {});
  LearnerProgress step(long n);
  const LearnerProgress& progress() const { return progress_; }
  const Evf& evf(std::size_t task = 0) const { return q_[task]; }
  std::size_t tried_pairs() const { return tried_count_; }

 private:
  struct Known {
    bool tried = false;
    std::uint32_t next = 0;
    double reward = 0.0;  // internal reward of a non-terminal pair (tasks own their terminal rewards)
  };
  int explore_action(std::size_t s);
  void plan();
  const TaskFamily* family_;
  std::vector<Task> tasks_;
  LearnerOptions opt_;
  GridEnv env_;
  std::vector<Evf> q_;
  std::vector<Known> model_;
  std::size_t tried_count_ = 0;
  std::vector<bool> known_goal_;
  std::vector<ConvergenceTracker> trackers_;
  LearnerProgress progress_;
  std::size_t state_;
};

}  // namespace ta
