#include "problem/grid_env.hpp"

#include <stdexcept>

namespace ta {

Transition take_step(const TaskFamily& f, const Task& task, std::size_t s, int a, Rng* rng) {
  if (f.ends_episode(task, s, a)) return {s, task.goal_reward[static_cast<std::size_t>(f.domain().goal_of(s))], true};
  const Outcome& o = sample_outcome(f.outcomes(s, a), rng);
  return {o.next, o.reward, false};
}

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
  const Transition t = take_step(*family_, task_, state_, action, &rng_);
  state_ = t.next;
  const bool truncated = !t.terminated && steps_ >= step_limit_;
  done_ = t.terminated || truncated;
  return {state_, t.reward, t.terminated, truncated};
}

}  // namespace ta
