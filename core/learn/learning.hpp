#pragma once
// One entry point to every learner, for the CLI, the experiments and the app's worker (through LearningRun):
// learn the EVFs of some tasks of a family and say what it cost in environment steps.
#include <optional>
#include <string>
#include <vector>

#include "evf/evf.hpp"
#include "learn/learner_options.hpp"
#include "problem/task_family.hpp"

namespace ta {

enum class LearnerKind { Exact, Eql, Ql, Stream, Model };
const char* learner_name(LearnerKind k);
std::optional<LearnerKind> parse_learner(const std::string& s);

struct LearnedTables {
  std::vector<Evf> evfs;  // one per task; for ql a standard Q stored as an Evf with one "goal"
  long samples = 0;       // environment steps, all runs together
  bool converged = true;  // every run reached the exact table (1e-5) within its budget
};

// Runs until every table is within 1e-5 of the exact one (the reference protocol) or the budget
// is spent. exact: solved, 0 samples. eql, ql: one run per task. stream, model: one run for all.
LearnedTables learn_tables(const TaskFamily& family, const std::vector<Task>& tasks, LearnerKind kind, const LearnerOptions& opt);

// NOT without extra learning: Q̄_INF from Q̄_SUP. In both classes the two differ only by the goal
// reward at the end of the same path: DSP Q̄_INF = Q̄_SUP - (r_U - r_∅), discounted
// Q̄_INF = Q̄_SUP r_∅ / r_U, except at STAY on a goal other than g, where both are r̄_MIN.
Evf inf_from_sup(const TaskFamily& family, const Evf& sup);

}  // namespace ta
