#pragma once
// One syntax tree, three interpretations. `evaluate` walks a TaskExpr over any Boolean algebra
// that provides top, bottom, base(i), join, meet and complement; the goal-set, task-reward and
// EVF algebras below and in evf_algebra.hpp are three such algebras, so the homomorphisms of
// thesis Theorems 5.2.1-5.2.3 and Proposition 3.5.1 read as "evaluate commutes with F".
#include <algorithm>
#include <concepts>
#include <stdexcept>
#include <vector>

#include "support/goal_set.hpp"
#include "problem/task.hpp"
#include "algebra/task_expr.hpp"

namespace ta {

template <class A>
concept BooleanAlgebra = requires(const A& alg, const typename A::Value& x) {
  { alg.top() } -> std::convertible_to<typename A::Value>;
  { alg.bottom() } -> std::convertible_to<typename A::Value>;
  { alg.base(0) } -> std::convertible_to<typename A::Value>;
  { alg.join(x, x) } -> std::convertible_to<typename A::Value>;
  { alg.meet(x, x) } -> std::convertible_to<typename A::Value>;
  { alg.complement(x) } -> std::convertible_to<typename A::Value>;
};

template <BooleanAlgebra A>
typename A::Value evaluate(const TaskExpr& e, const A& alg) {
  // a chain a | b | c ... is left-deep: its left spine is walked in a loop, so only nesting
  // (parentheses, negation; the parser bounds it) recurses
  std::vector<const TaskExpr*> spine;
  const TaskExpr* first = &e;
  while (is_binary(first->op)) {
    spine.push_back(first);
    first = first->lhs.get();
  }
  typename A::Value v = [&]() -> typename A::Value {
    switch (first->op) {
      case Op::Top: return alg.top();
      case Op::Bottom: return alg.bottom();
      case Op::Base: return alg.base(first->base);
      case Op::Not: return alg.complement(evaluate(*first->lhs, alg));
      default: throw std::logic_error("bad expression node");
    }
  }();
  for (auto it = spine.rbegin(); it != spine.rend(); ++it) {
    auto b = evaluate(*(*it)->rhs, alg);
    switch ((*it)->op) {
      case Op::And: v = alg.meet(v, b); break;
      case Op::Or: v = alg.join(v, b); break;
      default:  // exclusive disjunction as the thesis defines it: (a ∨ b) ∧ ¬(a ∧ b)
        v = alg.meet(alg.join(v, b), alg.complement(alg.meet(v, b)));
    }
  }
  return v;
}

// P(G): the power-set algebra on the goals.
struct GoalSetAlgebra {
  using Value = GoalSet;
  std::size_t goal_count;
  const std::vector<GoalSet>* bases;

  Value top() const { return GoalSet(goal_count, true); }
  Value bottom() const { return GoalSet(goal_count, false); }
  Value base(int i) const { return bases->at(static_cast<std::size_t>(i)); }
  Value join(const Value& a, const Value& b) const { return a | b; }
  Value meet(const Value& a, const Value& b) const { return a & b; }
  Value complement(const Value& a) const { return a.complement(); }
};

// The task algebra of thesis section 3.4: sup, inf and r_SUP + r_INF - r on goal rewards
// (internal rewards are shared by every task, so they are fixed points of all three).
struct TaskRewardAlgebra {
  using Value = Task;
  std::size_t goal_count;
  RewardSpec spec;
  const std::vector<Task>* bases;

  Value top() const { return task_sup(goal_count, spec); }
  Value bottom() const { return task_inf(goal_count, spec); }
  Value base(int i) const { return bases->at(static_cast<std::size_t>(i)); }
  Value join(const Value& a, const Value& b) const { return zip(a, b, [](double x, double y) { return std::max(x, y); }); }
  Value meet(const Value& a, const Value& b) const { return zip(a, b, [](double x, double y) { return std::min(x, y); }); }
  Value complement(const Value& a) const {
    Task r = a;
    for (double& x : r.goal_reward) x = (spec.r_full + spec.r_empty) - x;
    return r;
  }

 private:
  template <class F>
  static Task zip(const Task& a, const Task& b, F f) {
    Task r = a;
    for (std::size_t g = 0; g < r.goal_reward.size(); ++g) r.goal_reward[g] = f(a.goal_reward[g], b.goal_reward[g]);
    return r;
  }
};

}  // namespace ta
