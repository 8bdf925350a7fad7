#include "verify.hpp"

#include <algorithm>

#include "task_lattice.hpp"
#include "rollouts.hpp"
#include "evf_algebra.hpp"
#include "exact_solver.hpp"
#include "rng.hpp"

namespace ta {

VerifyReport verify_composition(const GridMap& map, const VerifyOptions& opt) {
  const GridDomain domain(map);
  const std::size_t n = domain.goal_count();
  const TaskFamily family(domain, RewardSpec::for_class(opt.task_class, domain.diameter()));
  const RewardSpec& spec = family.spec();

  VerifyReport r;
  r.map = map.name;
  r.task_class = opt.task_class;
  r.goals = n;
  r.diameter = domain.diameter();
  r.rbar_min = spec.rbar_min;

  const MapGenerators gens = map_generators(map);
  const TaskLattice& lattice = gens.lattice;
  r.generators_named = gens.from_map;
  r.generators = lattice.bases().names;

  // the learned-once knowledge: Q̄_SUP, Q̄_INF and one EVF per generator
  const Evf sup = solve_evf(family, task_sup(n, spec));
  const Evf inf = solve_evf(family, task_inf(n, spec));
  std::vector<Evf> generator_evfs;
  for (const auto& set : lattice.bases().sets) generator_evfs.push_back(solve_evf(family, boolean_task(set, spec)));
  std::vector<const Evf*> bases;
  for (const auto& e : generator_evfs) bases.push_back(&e);

  // the tasks to check: all 2^|G|, or a seeded sample plus the bounds and generators
  const std::vector<GoalSet> tasks = goal_sets_to_check(lattice, opt.seed, opt.sample, opt.exhaustive_goals);
  r.sampled = n >= 64 || tasks.size() < (std::uint64_t{1} << n);  // a sample reaching 2^|G| is all of them

  Evf composed;
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    const GoalSet& desired = tasks[i];
    const Expressibility ex = lattice.express(desired);
    // generators separate every goal, so every goal set is expressible
    if (!ex.expressible) throw std::logic_error("a generated task is not expressible");
    r.all_exact_expressions = r.all_exact_expressions && ex.expression->exact;
    const Task task = boolean_task(desired, spec);
    compose_into(ex.expression->expr, bases, sup, inf, composed);
    const Evf direct = solve_evf(family, task);
    const double err = max_abs_difference(composed.q, direct.q);
    if (err > r.max_abs_error || r.worst_task.empty()) {
      r.max_abs_error = std::max(r.max_abs_error, err);
      r.worst_task = print_expr(ex.expression->expr, lattice.bases().names);
    }
    r.isomorphism_max_abs_error = std::max(r.isomorphism_max_abs_error, max_abs_difference(evf_of_goal_set(desired, sup, inf).q, direct.q));
    // the composed greedy policy against V* of the task (Theorem 4.2.1: V* = max_g V̄*)
    const StartReturns ev = returns_from_every_start(family, task, composed.greedy_policy(), direct.values());
    r.suboptimal_starts += family.states() - ev.optimal_starts;
    ++r.tasks;
    if (opt.progress) opt.progress(i + 1, tasks.size());
  }
  return r;
}

}  // namespace ta
