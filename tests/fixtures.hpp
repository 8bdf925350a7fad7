#pragma once
// Shared scenarios: the shipped maps, their families and the 16 Four Rooms goal sets.
#include <vector>

#include "problem/domain.hpp"
#include "support/goal_set.hpp"
#include "problem/map_catalog.hpp"
#include "experiments/scenarios.hpp"
#include "problem/task_family.hpp"

namespace ta::test {

inline std::vector<GoalSet> all_goal_sets(std::size_t n) {
  std::vector<GoalSet> out;
  for (std::size_t mask = 0; mask < (std::size_t{1} << n); ++mask) {
    GoalSet s(n);
    for (std::size_t g = 0; g < n; ++g)
      if (mask >> g & 1U) s.insert(g);
    out.push_back(s);
  }
  return out;
}

using ta::Scenario;  // the shipped maps with their families (core/experiments/scenarios.hpp)

}  // namespace ta::test
