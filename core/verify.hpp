#pragma once
// The zero-shot composition check of thesis chapter 5, end to end on exact EVFs: for every task
// the generators produce (or a seeded sample), compose the generator EVFs by the task's minimal
// expression, solve the task directly, and compare values and greedy returns.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "grid_map.hpp"
#include "task.hpp"

namespace ta {

struct VerifyOptions {
  TaskClass task_class = TaskClass::Dsp;
  std::uint64_t seed = 1;
  std::size_t sample = 256;          // tasks sampled when |G| > exhaustive_goals
  std::size_t exhaustive_goals = 10;
  std::function<void(std::size_t done, std::size_t total)> progress;
};

struct VerifyReport {
  std::string map;
  TaskClass task_class = TaskClass::Dsp;
  std::size_t goals = 0;
  std::size_t tasks = 0;
  double max_abs_error = 0.0;           // composed vs directly solved EVFs, over all tasks
  std::size_t suboptimal_starts = 0;    // (task, start) pairs where the composed greedy return is below V*
  double isomorphism_max_abs_error = 0.0;  // section 5.3: EVF from Q̄_SUP/Q̄_INF vs direct
  bool sampled = false;
  bool generators_named = false;        // the map's named tasks, else the Boolean-table ones
  std::vector<std::string> generators;
  int diameter = 0;
  double rbar_min = 0.0;
  bool all_exact_expressions = true;
  std::string worst_task;               // the expression with the largest error
  bool passed() const { return max_abs_error <= 1e-9 && suboptimal_starts == 0; }
};

VerifyReport verify_composition(const GridMap& map, const VerifyOptions& opt);

}  // namespace ta
