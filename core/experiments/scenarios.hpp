#pragma once
// The thesis's worked examples as ready data: a shipped map with its domain, task family, named
// tasks and (solved) their exact EVFs, from which any expression composes zero-shot. The
// figures, the app's tour and the tests use these; nothing here draws.
#include <string>
#include <vector>

#include "problem/domain.hpp"
#include "evf/evf.hpp"
#include "algebra/map_tasks.hpp"
#include "evf/rollouts.hpp"
#include "problem/task_family.hpp"

namespace ta {

// A shipped map (four-rooms: T and L; xy-plane: the dense Left/Down/Top/Right; four-rooms-40)
// with its domain, a task class's family and the map's named tasks.
class Scenario {
 public:
  // dense_internal: the dense internal reward of thesis 5.5.1 on every step
  Scenario(const std::string& map, TaskClass c, double slip = 0.0, bool dense_internal = false);
  Scenario(const Scenario&) = delete;  // the family refers to the domain
  Scenario& operator=(const Scenario&) = delete;

  GridDomain domain;
  TaskFamily family;
  MapTasks named;

  Task task_of(const std::string& expr) const { return named.task_of(named.parse(expr)); }
};

// The same with the exact EVFs of the named tasks and of Q̄_SUP, Q̄_INF.
class SolvedScenario : public Scenario {
 public:
  SolvedScenario(const std::string& map, TaskClass c, double slip = 0.0, bool dense_internal = false);

  std::vector<Evf> bases;  // of named.tasks
  Evf sup, inf;
  // The EVF of an expression over the named tasks, composed zero-shot (thesis 5.2).
  Evf evf_of(const std::string& expr) const;
};

// Thesis 3.6 on Four Rooms: T ∧ L from the min of the standard optimal Q functions fails
// (each knows only its nearest goal), where the min of the EVFs succeeds (Theorem 5.2.3).
struct StandardVsEvf {
  Evf standard;                      // min(Q_T, Q_L), one "goal"
  std::vector<int> standard_policy;  // its greedy policy, per state
  Evf composed;                      // min(Q̄_T, Q̄_L)
  StartReturns standard_returns, evf_returns;
};
StandardVsEvf standard_vs_evf(const SolvedScenario& four_rooms);

}  // namespace ta
