#pragma once
// A temporal task on a map judged from every start: the automaton, the oracle (the product solved
// exactly) and the agents that act from EVFs, exact or learned (planner, skill machine).
#include <string>
#include <vector>

#include "algebra/task_lattice.hpp"
#include "learn/learning.hpp"
#include "temporal/agents.hpp"

namespace ta {

// The agents' EVFs from tables, one per base task (in the order of the names a formula reads)
// and Q̄_SUP, composed by the tables' algebra with Q̄_INF from Q̄_SUP.
EvfSource table_source(const TaskFamily& family, std::vector<Evf> bases, Evf sup);
// The tables learned (exact: solved).
EvfSource learn_temporal_evfs(const TaskFamily& family, const BaseTasks& bases, LearnerKind kind, const LearnerOptions& opt);

struct AgentScore {
  std::string agent;  // oracle, planner, skill-machine
  std::size_t starts = 0, optimal_starts = 0, success_starts = 0;
  double mean_return = 0, optimal_mean_return = 0, mean_return_gap = 0;
  std::vector<double> returns;  // one per start, starts in state order
};

struct TemporalReport {
  Automaton automaton;
  std::vector<AgentScore> scores;  // the oracle first, then the agents asked for
  std::vector<std::optional<TaskExpr>> skills;  // the skill machine's, per automaton state (when it was asked for)
  std::vector<std::vector<int>> policies;       // per score: the policy judged, at ProductTask::index
};

enum class TemporalAgent { Planner, SkillMachine };
const char* agent_name(TemporalAgent a);

// Judges the agents from every state of the map (the automaton in its initial state): a start is
// optimal when its return is the oracle's (is_optimal_return), a success when the episode ends in
// success with certainty (to 1e-9).
// every_sweep: as ProductTask's (a cancellation may throw from it).
TemporalReport judge_temporal(const TaskFamily& family, const BaseTasks& bases, const Automaton& automaton, const EvfSource& evfs,
                              const std::vector<TemporalAgent>& agents, const std::function<void()>& every_sweep = {});

}  // namespace ta
