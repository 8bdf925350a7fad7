#pragma once
// Thesis Fig. 5.5: how many tasks become solvable with no further learning, and how many base
// tasks a number of goals needs, with Boolean composition, with disjunction only, and without
// transfer. The Boolean counts come from the lattice the generators actually produce.
#include <cstddef>
#include <vector>

namespace ta {

struct SolvableCount {
  std::size_t learned = 0;  // base tasks learned (generators)
  double boolean_log10 = 0, disjunction_log10 = 0, no_transfer_log10 = 0;
};
// For 1..max_learned generators over the 2^k goals they can separate.
std::vector<SolvableCount> solvable_after_learning(std::size_t max_learned);

struct BaseTasksNeeded {
  std::size_t goals = 0, boolean = 0, disjunction = 0;
};
std::vector<BaseTasksNeeded> base_tasks_needed(const std::vector<std::size_t>& goal_counts);

}  // namespace ta
