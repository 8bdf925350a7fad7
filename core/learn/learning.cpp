#include "learn/learning.hpp"

#include <stdexcept>

#include "evf/exact_solver.hpp"
#include "evf/inf_from_sup.hpp"
#include "learn/learning_run.hpp"
#include "learn/tabular_learner.hpp"

namespace ta {

const char* learner_name(LearnerKind k) {
  switch (k) {
    case LearnerKind::Exact: return "exact";
    case LearnerKind::Eql: return "eql";
    case LearnerKind::Ql: return "ql";
    case LearnerKind::Stream: return "stream";
    case LearnerKind::Model: return "model";
  }
  return "?";
}

std::optional<LearnerKind> parse_learner(const std::string& s) {
  for (auto k : {LearnerKind::Exact, LearnerKind::Eql, LearnerKind::Ql, LearnerKind::Stream, LearnerKind::Model})
    if (s == learner_name(k)) return k;
  return std::nullopt;
}

LearnedTables learn_tables(const TaskFamily& f, const std::vector<Task>& tasks, LearnerKind kind, const LearnerOptions& opt) {
  LearnedTables out;
  if (kind == LearnerKind::Ql) {
    // standard Q functions, one run per task (the baseline; a LearningRun learns only EVFs)
    LearnerOptions lo = opt;
    for (std::size_t i = 0; i < tasks.size(); ++i) {
      const auto q = solve_q(f, tasks[i]);
      lo.seed = opt.seed + i;
      lo.target = &q;
      QLearning l(f, tasks[i], lo);
      const auto p = l.step(opt.max_steps);
      out.samples += p.steps;
      out.converged = out.converged && p.converged;
      Evf table(f.states(), 1);
      table.q = l.q();
      out.evfs.push_back(std::move(table));
    }
    return out;
  }
  if (tasks.empty()) return out;
  // the EVF learners: one LearningRun, each step as large as the budget allows
  LearningRun run(f, tasks, kind, opt);
  while (!run.finished()) run.step(opt.max_steps);
  out.evfs = run.snapshot();
  out.samples = run.samples();
  out.converged = run.converged();
  return out;
}

Evf inf_from_sup(const TaskFamily& f, const Evf& sup) {
  const RewardSpec& spec = f.spec();
  const GridDomain& d = f.domain();
  Evf inf = sup;
  for (std::size_t s = 0; s < sup.states; ++s)
    for (std::size_t g = 0; g < sup.goals; ++g)
      for (int a = 0; a < static_cast<int>(kActions); ++a) {
        double& x = inf.at(s, g, a);
        // a goal out of reach ends every path at another goal: r̄_MIN in both bounds
        if (d.distance_to_goal(s, g) < 0) continue;
        if (d.is_terminal(s, a) && static_cast<std::size_t>(d.goal_of(s)) != g) x = spec.rbar_min;
        else x = inf_value_from_sup(x, spec);
      }
  return inf;
}

}  // namespace ta
