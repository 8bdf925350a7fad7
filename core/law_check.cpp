#include "law_check.hpp"

#include <cmath>

#include "evf_algebra.hpp"
#include "exact_solver.hpp"
#include "rng.hpp"

namespace ta {
namespace {

struct Axiom {
  const char* name;
  const char* lhs;
  const char* rhs;
  int arity;
};

// The axioms of a Boolean algebra (thesis Def. 2.3.6) and the laws that follow from them.
const Axiom kAxioms[] = {
    {"commutative  a ∨ b = b ∨ a", "a | b", "b | a", 2},
    {"commutative  a ∧ b = b ∧ a", "a & b", "b & a", 2},
    {"associative  (a ∨ b) ∨ c = a ∨ (b ∨ c)", "(a | b) | c", "a | (b | c)", 3},
    {"associative  (a ∧ b) ∧ c = a ∧ (b ∧ c)", "(a & b) & c", "a & (b & c)", 3},
    {"distributive  a ∧ (b ∨ c) = (a ∧ b) ∨ (a ∧ c)", "a & (b | c)", "(a & b) | (a & c)", 3},
    {"distributive  a ∨ (b ∧ c) = (a ∨ b) ∧ (a ∨ c)", "a | (b & c)", "(a | b) & (a | c)", 3},
    {"identity  a ∨ ⊥ = a", "a | 0", "a", 1},
    {"identity  a ∧ ⊤ = a", "a & 1", "a", 1},
    {"complement  a ∨ ¬a = ⊤", "a | !a", "1", 1},
    {"complement  a ∧ ¬a = ⊥", "a & !a", "0", 1},
    {"absorption  a ∨ (a ∧ b) = a", "a | (a & b)", "a", 2},
    {"De Morgan  ¬(a ∨ b) = ¬a ∧ ¬b", "!(a | b)", "!a & !b", 2},
    {"double negation  ¬¬a = a", "!!a", "a", 1},
};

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

}  // namespace

LawReport check_laws(const TaskFamily& family, const TaskLattice& lattice, const std::vector<const Evf*>& bases, const Evf& sup,
                     const Evf& inf, std::uint64_t seed, const std::function<void(std::size_t, std::size_t)>& progress,
                     std::size_t max_instances, const TaskFamily* sparse) {
  const TaskFamily& judge = sparse ? *sparse : family;
  const auto& names = lattice.bases().names;
  const std::size_t k = bases.size();
  const std::vector<GoalSet> sets = goal_sets_to_check(lattice, seed);
  const std::size_t axioms = sizeof kAxioms / sizeof kAxioms[0];
  const std::size_t total = axioms + sets.size() + 1;
  std::size_t done = 0;
  auto tick = [&] {
    if (progress) progress(++done, total);
  };
  LawReport report;
  Rng rng(seed);
  const std::vector<std::string> vars = {"a", "b", "c"};
  for (const Axiom& ax : kAxioms) {
    LawResult law{ax.name, false, 0, "", 0, std::vector<double>(family.states(), 0.0)};
    const TaskExpr lhs = parse_expr(ax.lhs, vars), rhs = parse_expr(ax.rhs, vars);
    // every choice of base tasks when there are few, else a seeded sample of them
    std::size_t choices = 1;
    for (int i = 0; i < ax.arity; ++i) choices *= k;
    const std::size_t n = std::min(choices, max_instances);
    for (std::size_t t = 0; t < n && k > 0; ++t) {
      std::size_t code = choices <= max_instances ? t : static_cast<std::size_t>(rng.below(choices));
      std::vector<const Evf*> picked;
      std::string instance;
      for (int i = 0; i < ax.arity; ++i) {
        picked.push_back(bases[code % k]);
        instance += std::string(i ? ", " : "") + vars[static_cast<std::size_t>(i)] + " = " + names[code % k];
        code /= k;
      }
      while (picked.size() < 3) picked.push_back(picked.front());
      accumulate(law, compose(lhs, picked, sup, inf), compose(rhs, picked, sup, inf), instance);
    }
    report.laws.push_back(std::move(law));
    tick();
  }
  // the homomorphism: composing the learned EVFs vs solving the composed task exactly
  LawResult hom{"homomorphism  compose(expr) = exact EVF of the task", true, 0, "", 0, std::vector<double>(family.states(), 0.0)};
  // Theorem 4.2.1: the task's optimal Q is the EVF maximised over goals (slip breaks this one)
  LawResult recovery{"recovery  max_g Q̄(s, g, a) = Q*(s, a) of the task", true, 0, "", 0, std::vector<double>(family.states(), 0.0)};
  // what matters in the end: the composed greedy policy's expected return against the optimum,
  // in the task's own sparse rewards (exact policy evaluation, also under slip)
  LawResult acting{"acting  V* - V of the composed greedy policy, sparse rewards", true, 0, "", 0, std::vector<double>(family.states(), 0.0)};
  for (const GoalSet& h : sets) {
    const Expressibility ex = lattice.express(h);
    if (!ex.expressible) {
      tick();
      continue;
    }
    const TaskExpr& e = ex.expression->expr;
    const Task task = boolean_task(h, family.spec());
    const Evf composed = compose(e, bases, sup, inf);
    const std::string text = print_expr(e, names, Notation::Unicode);
    accumulate(hom, composed, solve_evf(family, task), text);
    Evf recovered(family.states(), 1), optimal(family.states(), 1);
    recovered.q = composed.max_over_goals();
    optimal.q = solve_q(family, task);
    accumulate(recovery, recovered, optimal, text);
    // judged in the family's own rewards, the Q* above serves again
    const Task judged = boolean_task(h, judge.spec());
    const std::vector<double> best = values_of_q(&judge == &family ? optimal.q : solve_q(judge, judged));
    const PolicyValues pv = policy_values(judge, judged, composed.greedy_policy());
    std::vector<double> gap(best.size());
    for (std::size_t st = 0; st < best.size(); ++st)
      // a policy that never stops from here: counted as the largest gap a map can show
      gap[st] = std::isfinite(pv.v[st]) ? std::max(0.0, best[st] - pv.v[st]) : 1e3;
    fold(acting, gap, text + (pv.proper ? "" : " (never stops from some states)"));
    tick();
  }
  // the learned bases and bounds themselves, against their exact EVFs
  LawResult learned{"learning error  |learned - exact| of the bases and bounds", true, 0, "", 0, std::vector<double>(family.states(), 0.0)};
  for (std::size_t i = 0; i < k; ++i) accumulate(learned, *bases[i], solve_evf(family, boolean_task(lattice.bases().sets[i], family.spec())), names[i]);
  accumulate(learned, sup, solve_evf(family, task_sup(family.goals(), family.spec())), "⊤");
  accumulate(learned, inf, solve_evf(family, task_inf(family.goals(), family.spec())), "⊥");
  tick();
  report.laws.push_back(std::move(hom));
  report.laws.push_back(std::move(recovery));
  report.laws.push_back(std::move(acting));
  report.laws.push_back(std::move(learned));
  return report;
}

}  // namespace ta
