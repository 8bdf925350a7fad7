#include "algebra/solvable.hpp"

#include <cmath>
#include <stdexcept>

#include "algebra/task_lattice.hpp"

namespace ta {

std::vector<SolvableCount> solvable_after_learning(std::size_t max_learned) {
  std::vector<SolvableCount> out;
  for (std::size_t k = 1; k <= max_learned; ++k) {
    const std::size_t goals = std::size_t{1} << k;  // k generators separate at most 2^k goals
    const TaskLattice lattice(goals, generators_from_well_order(goals));
    // 2^(classes) Boolean tasks; 2^k - 1 non-empty unions by disjunction; k without transfer
    out.push_back({k, static_cast<double>(lattice.log2_task_count()) * std::log10(2.0), std::log10(std::pow(2.0, static_cast<double>(k)) - 1.0),
                   std::log10(static_cast<double>(k))});
  }
  return out;
}

std::vector<BaseTasksNeeded> base_tasks_needed(const std::vector<std::size_t>& goal_counts) {
  std::vector<BaseTasksNeeded> out;
  for (const std::size_t g : goal_counts) {
    const TaskLattice lattice(g, generators_from_well_order(g));
    if (!lattice.separates_all_goals()) throw std::logic_error("generators do not separate the goals");
    out.push_back({g, static_cast<std::size_t>(lattice.k()), g});
  }
  return out;
}

}  // namespace ta
