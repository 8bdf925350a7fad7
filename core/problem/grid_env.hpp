#pragma once
// A gymnasium-like episode interface over a task family: reset(seed) draws a uniform start
// over the free cells; step(action) returns the next state, the task's reward, whether the
// episode terminated (STAY on a goal) and whether it was truncated (the step limit).
#include <cstdint>

#include "support/rng.hpp"
#include "problem/task_family.hpp"

namespace ta {

// One step of a task's episode, the only place its dynamics and rewards are applied: STAY on a
// goal where the task ends episodes pays the goal's reward and terminates; any other action
// draws its outcome (the slip) from rng and pays the step reward. GridEnv, rollouts and
// episode summaries all step through it.
struct Transition {
  std::size_t next;
  double reward;
  bool terminated;
};
Transition take_step(const TaskFamily& family, const Task& task, std::size_t state, int action, Rng* rng);

struct StepResult {
  std::size_t next_state;
  double reward;
  bool terminated;
  bool truncated;
};

class GridEnv {
 public:
  GridEnv(const TaskFamily& family, Task task, int step_limit = 1000);

  std::size_t reset(std::uint64_t seed);
  std::size_t reset();  // continues the current random stream
  // Starts from a chosen state (for evaluations from every start).
  std::size_t reset_to(std::size_t state);
  StepResult step(int action);

  std::size_t state() const { return state_; }
  int steps() const { return steps_; }
  const Task& task() const { return task_; }
  Rng& rng() { return rng_; }

 private:
  const TaskFamily* family_;
  Task task_;
  int step_limit_;
  Rng rng_;
  std::size_t state_ = 0;
  int steps_ = 0;
  bool done_ = true;
};

}  // namespace ta
