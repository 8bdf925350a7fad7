#include "evf/verify.hpp"

#include <algorithm>
#include <limits>

#include "algebra/task_lattice.hpp"
#include "evf/rollouts.hpp"
#include "evf/evf_algebra.hpp"
#include "evf/exact_solver.hpp"
#include "support/rng.hpp"

namespace ta {

std::vector<ComposedTaskCheck> check_composed_tasks(const TaskFamily& family, const TaskLattice& lattice, const std::vector<const Evf*>& bases,
                                                    const Evf& sup, const Evf& inf, const std::vector<GoalSet>& tasks,
                                                    const std::function<void(std::size_t done, std::size_t total)>& progress) {
  std::vector<ComposedTaskCheck> out;
  out.reserve(tasks.size());
  Evf composed;
  for (const GoalSet& desired : tasks) {
    const Expressibility ex = lattice.express(desired);
    // generators separate every goal, so every goal set is expressible
    if (!ex.expressible) throw std::logic_error("a generated task is not expressible");
    const Task task = boolean_task(desired, family.spec());
    compose_into(ex.expression->expr, bases, sup, inf, composed);
    const Evf direct = solve_evf(family, task);
    // standard Q functions (the ql baseline) have no goal axis: their values are not comparable
    const bool evfs = composed.q.size() == direct.q.size() && sup.goals == desired.universe();
    const double nan = std::numeric_limits<double>::quiet_NaN();
    ComposedTaskCheck c{desired, *ex.expression, evfs ? max_abs_difference(composed.q, direct.q) : nan,
                        evfs ? max_abs_difference(evf_of_goal_set(desired, sup, inf).q, direct.q) : nan, {}};
    // the composed greedy policy against V* of the task (Theorem 4.2.1: V* = max_g V̄*)
    c.returns = returns_from_every_start(family, task, composed.greedy_policy(), direct.values());
    out.push_back(std::move(c));
    if (progress) progress(out.size(), tasks.size());
  }
  return out;
}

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
  // every checked task is named by its minimal expression: refused before any solve when that cannot be
  if (lattice.classes().size() > kMaxCoverCodes)
    throw std::invalid_argument("verify names each task by its minimal expression, which covers at most " + std::to_string(kMaxCoverCodes) + " goal classes; " +
                                map.name + " has " + std::to_string(lattice.classes().size()));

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

  for (const ComposedTaskCheck& c : check_composed_tasks(family, lattice, bases, sup, inf, tasks, opt.progress)) {
    r.all_exact_expressions = r.all_exact_expressions && c.expression.exact;
    if (c.max_abs_error > r.max_abs_error || r.worst_task.empty()) {
      r.max_abs_error = std::max(r.max_abs_error, c.max_abs_error);
      r.worst_task = print_expr(c.expression.expr, lattice.bases().names);
    }
    r.isomorphism_max_abs_error = std::max(r.isomorphism_max_abs_error, c.isomorphism_error);
    r.suboptimal_starts += family.states() - c.returns.optimal_starts;
    ++r.tasks;
  }
  return r;
}

}  // namespace ta
