#include "evf/law_check.hpp"

#include <algorithm>
#include <cmath>

#include "algebra/boolean_laws.hpp"
#include "evf/evf_algebra.hpp"
#include "evf/exact_solver.hpp"
#include "support/rng.hpp"

namespace ta {
namespace {

// Folds one instance's largest error per state into a law's result.
void fold(LawResult& law, const std::vector<double>& per_state, const std::string& instance) {
  double worst = 0;
  for (std::size_t s = 0; s < per_state.size(); ++s) {
    law.per_state[s] = std::max(law.per_state[s], per_state[s]);
    worst = std::max(worst, per_state[s]);
  }
  if (worst > law.max_error || law.worst.empty()) {
    law.max_error = std::max(law.max_error, worst);
    law.worst = instance;
  }
  ++law.instances;
}

// Folds |x - y| of two tensors, the largest over each state's goals and actions.
void accumulate(LawResult& law, const Evf& x, const Evf& y, const std::string& instance) {
  std::vector<double> per_state(x.states, 0.0);
  const std::size_t row = x.goals * kActions;
  for (std::size_t s = 0; s < x.states; ++s)
    for (std::size_t i = s * row; i < (s + 1) * row; ++i) per_state[s] = std::max(per_state[s], std::abs(x.q[i] - y.q[i]));
  fold(law, per_state, instance);
}

LawResult empty_law(const std::string& name, bool homomorphism, std::size_t states) { return {name, homomorphism, 0, "", 0, std::vector<double>(states, 0.0)}; }

// One law of the algebra over every choice of base tasks when there are few, else a seeded sample.
LawResult check_law(const BooleanLaw& law, const std::vector<const Evf*>& bases, const std::vector<std::string>& names, const Evf& sup,
                    const Evf& inf, std::size_t max_instances, Rng& rng) {
  LawResult out = empty_law(law.name, false, sup.states);
  const auto& vars = law_variables();
  const TaskExpr lhs = parse_expr(law.lhs, vars), rhs = parse_expr(law.rhs, vars);
  const std::size_t k = bases.size();
  std::size_t choices = 1;
  for (int i = 0; i < law.arity; ++i) choices *= k;
  const std::size_t n = std::min(choices, max_instances);
  for (std::size_t t = 0; t < n && k > 0; ++t) {
    std::size_t code = choices <= max_instances ? t : static_cast<std::size_t>(rng.below(choices));
    std::vector<const Evf*> picked;
    std::string instance;
    for (int i = 0; i < law.arity; ++i) {
      picked.push_back(bases[code % k]);
      instance += std::string(i ? ", " : "") + vars[static_cast<std::size_t>(i)] + " = " + names[code % k];
      code /= k;
    }
    while (picked.size() < 3) picked.push_back(picked.front());
    accumulate(out, compose(lhs, picked, sup, inf), compose(rhs, picked, sup, inf), instance);
  }
  return out;
}

// The homomorphism, Theorem 4.2.1's recovery and the acting gap on one task of the lattice.
struct TaskChecks {
  LawResult hom, recovery, acting;
};
void check_task(TaskChecks& c, const TaskFamily& family, const TaskFamily& judge, const TaskExpr& e, const GoalSet& h, const std::vector<const Evf*>& bases,
                const Evf& sup, const Evf& inf, const std::string& text) {
  const Task task = boolean_task(h, family.spec());
  const Evf composed = compose(e, bases, sup, inf);
  accumulate(c.hom, composed, solve_evf(family, task), text);
  Evf recovered(family.states(), 1), optimal(family.states(), 1);
  recovered.q = composed.max_over_goals();
  optimal.q = solve_q(family, task);
  accumulate(c.recovery, recovered, optimal, text);
  // judged in the family's own rewards, the Q* above serves again
  const Task judged = boolean_task(h, judge.spec());
  const std::vector<double> best = values_of_q(&judge == &family ? optimal.q : solve_q(judge, judged));
  const PolicyValues pv = policy_values(judge, judged, composed.greedy_policy());
  std::vector<double> gap(best.size());
  for (std::size_t st = 0; st < best.size(); ++st)
    // a policy that never stops from here: counted as the largest gap a map can show
    gap[st] = std::isfinite(pv.v[st]) ? std::max(0.0, best[st] - pv.v[st]) : 1e3;
  fold(c.acting, gap, text + (pv.proper ? "" : " (never stops from some states)"));
}

}  // namespace

LawReport check_laws(const TaskFamily& family, const TaskLattice& lattice, const std::vector<const Evf*>& bases, const Evf& sup,
                     const Evf& inf, std::uint64_t seed, const std::function<void(std::size_t, std::size_t)>& progress,
                     std::size_t max_instances, const TaskFamily* sparse) {
  const TaskFamily& judge = sparse ? *sparse : family;
  const auto& names = lattice.bases().names;
  // samples sized by the EVF table (four-rooms-40: 64 instances a law, 256 tasks; a 625-goal room: 5 and 10)
  const std::size_t table = std::max<std::size_t>(1, family.states() * family.goals() * kActions);
  const std::vector<GoalSet> sets = goal_sets_to_check(lattice, seed, std::clamp<std::size_t>(kLawTaskValues / table, 8, 256));
  max_instances = std::clamp<std::size_t>(kLawInstanceValues / table, 4, max_instances);
  const std::size_t total = boolean_laws().size() + sets.size() + 1;
  std::size_t done = 0;
  auto tick = [&] {
    if (progress) progress(++done, total);
  };
  LawReport report;
  Rng rng(seed);
  for (const BooleanLaw& law : boolean_laws()) {
    report.laws.push_back(check_law(law, bases, names, sup, inf, max_instances, rng));
    tick();
  }
  const std::size_t states = family.states();
  TaskChecks c{empty_law("homomorphism  compose(expr) = exact EVF of the task", true, states),
               // Theorem 4.2.1: the task's optimal Q is the EVF maximised over goals (slip breaks this one)
               empty_law("recovery  max_g Q̄(s, g, a) = Q*(s, a) of the task", true, states),
               // what matters in the end: the composed greedy policy's expected return against the
               // optimum, in the task's own sparse rewards (exact policy evaluation, also under slip)
               empty_law("acting  V* - V of the composed greedy policy, sparse rewards", true, states)};
  for (const GoalSet& h : sets) {
    const Expressibility ex = lattice.express(h);
    if (ex.expressible) check_task(c, family, judge, ex.expression->expr, h, bases, sup, inf, print_expr(ex.expression->expr, names, Notation::Unicode));
    tick();
  }
  // the learned bases and bounds themselves, against their exact EVFs
  LawResult learned = empty_law("learning error  |learned - exact| of the bases and bounds", true, states);
  for (std::size_t i = 0; i < bases.size(); ++i) accumulate(learned, *bases[i], solve_evf(family, boolean_task(lattice.bases().sets[i], family.spec())), names[i]);
  accumulate(learned, sup, solve_evf(family, task_sup(family.goals(), family.spec())), "⊤");
  accumulate(learned, inf, solve_evf(family, task_inf(family.goals(), family.spec())), "⊥");
  tick();
  for (LawResult* l : {&c.hom, &c.recovery, &c.acting, &learned}) report.laws.push_back(std::move(*l));
  return report;
}

}  // namespace ta
