#include "grid_env.hpp"

#include <stdexcept>

namespace ta {

GridEnv::GridEnv(const TaskFamily& family, Task task, int step_limit)
    : family_(&family), task_(std::move(task)), step_limit_(step_limit) {
  if (task_.goal_reward.size() != family.goals()) throw std::invalid_argument("task and map have different goal counts");
  if (step_limit <= 0) throw std::invalid_argument("the step limit must be positive");
}

std::size_t GridEnv::reset(std::uint64_t seed) {
  rng_.reseed(seed);
  return reset();
}

std::size_t GridEnv::reset() { return reset_to(static_cast<std::size_t>(rng_.below(family_->states()))); }

std::size_t GridEnv::reset_to(std::size_t state) {
  if (state >= family_->states()) throw std::out_of_range("start state out of range");
  state_ = state;
  steps_ = 0;
  done_ = false;
  return state_;
}

StepResult GridEnv::step(int action) {
  if (done_) throw std::logic_error("step() after the episode ended; call reset()");
  if (action < 0 || action >= static_cast<int>(kActions)) throw std::out_of_range("action out of range");
  ++steps_;
  const GridDomain& d = family_->domain();
  if (family_->ends_episode(task_, state_, action)) {
    done_ = true;
    return {state_, task_.goal_reward[static_cast<std::size_t>(d.goal_of(state_))], true, false};
  }
  const auto outs = family_->outcomes(state_, action);
  const Outcome* pick = &sample_outcome(outs, &rng_);
  state_ = pick->next;
  const bool truncated = steps_ >= step_limit_;
  done_ = truncated;
  return {state_, pick->reward, false, truncated};
}

}  // namespace ta
