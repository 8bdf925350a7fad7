#pragma once
// The thesis's worked examples as ready data: a shipped map with its domain, task family, named
// tasks and (on request) their exact EVFs, from which any expression composes zero-shot. The
// figures and the app's tour draw these; nothing here draws.
#include <string>
#include <vector>

#include "domain.hpp"
#include "evf.hpp"
#include "map_tasks.hpp"
#include "rollouts.hpp"
#include "task_family.hpp"

namespace ta {

class Scenario {
 public:
  // A shipped map (four-rooms: T and L; xy-plane: the dense Left/Down/Top/Right; four-rooms-40)
  // in a task class; with_evfs solves the named tasks' EVFs and Q̄_SUP, Q̄_INF exactly.
  Scenario(const std::string& map, TaskClass c, bool with_evfs = true);
  Scenario(const Scenario&) = delete;  // the family refers to the domain
  Scenario& operator=(const Scenario&) = delete;

  GridDomain domain;
  TaskFamily family;
  MapTasks named;
  std::vector<Evf> bases;  // exact EVFs of named.tasks (empty without EVFs)
  Evf sup, inf;

  Task task_of(const std::string& expr) const { return named.task_of(named.parse(expr)); }
  // The EVF of an expression over the named tasks, composed from the base EVFs (thesis 5.2).
  Evf evf_of(const std::string& expr) const;
};

// Thesis Fig. 4.2's point on Four Rooms: T ∧ L from the min of the standard optimal Q functions
// fails where the min of the EVFs succeeds (Theorem 5.2.3).
struct StandardVsEvf {
  Evf standard;                      // min(Q_T, Q_L), one "goal"
  std::vector<int> standard_policy;  // its greedy policy, per state
  Evf composed;                      // min(Q̄_T, Q̄_L)
  StartReturns standard_returns, evf_returns;
};
StandardVsEvf standard_vs_evf(const Scenario& four_rooms);

}  // namespace ta
