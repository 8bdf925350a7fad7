#include "experiments/scenarios.hpp"

#include <algorithm>

#include "evf/evf_algebra.hpp"
#include "evf/exact_solver.hpp"
#include "problem/map_catalog.hpp"

namespace ta {

Scenario::Scenario(const std::string& map, TaskClass c, double slip, bool dense_internal)
    : domain(load_shipped_map(map), slip),
      family(domain, RewardSpec::for_class(c, domain.diameter()), dense_internal ? dense_internal_bonus(domain) : std::vector<double>{}),
      named(domain.map(), family.spec()) {}

SolvedScenario::SolvedScenario(const std::string& map, TaskClass c, double slip, bool dense_internal) : Scenario(map, c, slip, dense_internal) {
  for (const auto& t : named.tasks) bases.push_back(solve_evf(family, t));
  sup = solve_evf(family, task_sup(domain.goal_count(), family.spec()));
  inf = solve_evf(family, task_inf(domain.goal_count(), family.spec()));
}

Evf SolvedScenario::evf_of(const std::string& expr) const {
  std::vector<const Evf*> ptrs;
  for (const auto& b : bases) ptrs.push_back(&b);
  return compose(named.parse(expr), ptrs, sup, inf);
}

StandardVsEvf standard_vs_evf(const SolvedScenario& fr) {
  const TaskFamily& f = fr.family;
  const std::size_t states = fr.domain.state_count();
  const Task task = fr.task_of("T & L");
  StandardVsEvf out{Evf(states, 1), {}, fr.evf_of("T & L"), {}, {}};
  const std::vector<double> qt = solve_q(f, fr.task_of("T")), ql = solve_q(f, fr.task_of("L"));
  for (std::size_t i = 0; i < out.standard.q.size(); ++i) out.standard.q[i] = std::min(qt[i], ql[i]);
  out.standard_policy = greedy_policy_of_q(out.standard.q);
  const std::vector<double> optimal = values_of_q(solve_q(f, task));
  out.standard_returns = returns_from_every_start(f, task, out.standard_policy, optimal);
  out.evf_returns = returns_from_every_start(f, task, out.composed.greedy_policy(), optimal);
  return out;
}

}  // namespace ta
