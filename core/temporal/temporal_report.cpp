#include "temporal/temporal_report.hpp"

#include <memory>

#include "evf/evf_algebra.hpp"
#include "evf/rollouts.hpp"

namespace ta {

const char* agent_name(TemporalAgent a) { return a == TemporalAgent::Planner ? "planner" : "skill-machine"; }

EvfSource table_source(const TaskFamily& family, std::vector<Evf> bases, Evf sup) {
  struct Tables {
    std::vector<Evf> bases;
    Evf sup, inf;
  };
  auto t = std::make_shared<Tables>(Tables{std::move(bases), sup, inf_from_sup(family, sup)});
  return {std::move(sup), family.spec(), [t](const TaskExpr& e) {
            std::vector<const Evf*> ptrs;
            for (const Evf& b : t->bases) ptrs.push_back(&b);
            return compose(e, ptrs, t->sup, t->inf);
          }};
}

EvfSource learn_temporal_evfs(const TaskFamily& family, const BaseTasks& bases, LearnerKind kind, const LearnerOptions& opt) {
  std::vector<Task> tasks;
  for (const GoalSet& g : bases.sets) tasks.push_back(boolean_task(g, family.spec()));
  tasks.push_back(task_sup(family.goals(), family.spec()));
  LearnedTables t = learn_tables(family, tasks, kind, opt);
  Evf sup = std::move(t.evfs.back());
  t.evfs.pop_back();
  return table_source(family, std::move(t.evfs), std::move(sup));
}

namespace {

AgentScore score(const std::string& name, const ProductTask& task, const ProductTask::Evaluation& e, const std::vector<double>* optimal) {
  AgentScore s;
  s.agent = name;
  const std::size_t q0 = task.automaton().initial;
  for (std::size_t state = 0; state < task.family().states(); ++state) {
    const double ret = e.value[task.index(state, q0)];
    const double best = optimal ? (*optimal)[task.index(state, q0)] : ret;
    s.returns.push_back(ret);
    ++s.starts;
    s.optimal_starts += is_optimal_return(ret, best);
    s.success_starts += e.success[task.index(state, q0)] >= 1 - 1e-9;
    s.mean_return += ret;
    s.optimal_mean_return += best;
  }
  const double n = static_cast<double>(s.starts);
  s.mean_return /= n;
  s.optimal_mean_return /= n;
  s.mean_return_gap = s.optimal_mean_return - s.mean_return;
  return s;
}

}  // namespace

TemporalReport judge_temporal(const TaskFamily& family, const BaseTasks& bases, const Automaton& automaton, const EvfSource& evfs,
                              const std::vector<TemporalAgent>& agents, const std::function<void()>& every_sweep) {
  TemporalReport r;
  r.automaton = automaton;
  const ProductTask task(family, r.automaton, every_sweep);
  const ProductTask::Solution oracle = task.solve();
  r.scores.push_back(score("oracle", task, task.evaluate(oracle.action), &oracle.value));
  r.policies.push_back(oracle.action);
  for (TemporalAgent a : agents) {
    std::vector<int> policy;
    if (a == TemporalAgent::Planner) {
      policy = planner_policy(task, evfs.sup, evfs.values);
    } else {
      SkillMachine m = skill_machine(task, TaskLattice(family.goals(), bases), evfs.compose);
      policy = std::move(m.action);
      r.skills = std::move(m.choice.skill);
    }
    r.scores.push_back(score(agent_name(a), task, task.evaluate(policy), &oracle.value));
    r.policies.push_back(std::move(policy));
  }
  return r;
}

}  // namespace ta
