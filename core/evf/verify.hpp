#pragma once
// The zero-shot composition check of thesis chapter 5, end to end on exact EVFs: for every task
// the generators produce (or a seeded sample), compose the generator EVFs by the task's minimal
// expression, solve the task directly, and compare values and greedy returns.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "evf/evf.hpp"
#include "problem/grid_map.hpp"
#include "evf/rollouts.hpp"
#include "problem/task.hpp"
#include "algebra/task_expr.hpp"
#include "problem/task_family.hpp"
#include "algebra/task_lattice.hpp"

namespace ta {

// One task composed zero-shot from the generators' EVFs by its minimal expression, judged
// against the task solved directly.
struct ComposedTaskCheck {
  GoalSet goals;
  MinimalExpr expression;
  double max_abs_error = 0.0;          // composed vs directly solved EVF (NaN for standard Q functions)
  double isomorphism_error = 0.0;      // section 5.3: EVF of the goal set from Q̄_SUP/Q̄_INF vs direct (likewise)
  StartReturns returns;                // the composed greedy policy from every start, against V*
  bool optimal_everywhere(std::size_t states) const { return returns.optimal_starts == states; }
};

// The check loop of every caller (verify, demo, compose --all): `bases` are the generators' EVFs,
// exact or learned, in the lattice's base order; `progress` (optional) after each task.
std::vector<ComposedTaskCheck> check_composed_tasks(const TaskFamily& family, const TaskLattice& lattice, const std::vector<const Evf*>& bases,
                                                    const Evf& sup, const Evf& inf, const std::vector<GoalSet>& tasks,
                                                    const std::function<void(std::size_t done, std::size_t total)>& progress = {});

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
