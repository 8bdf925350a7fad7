#include "temporal/agents.hpp"

#include <algorithm>
#include <cmath>

namespace ta {

double moves_to_reach(double v, const RewardSpec& values) {
  const double step = values.task_class == TaskClass::Dsp ? values.step_reward : 0.0;
  if (values.gamma >= 1) return std::max(0.0, (values.r_full - v) / -step);
  const double never = step / (1 - values.gamma);  // the value of never arriving
  if (!(v > never)) return INFINITY;
  return std::max(0.0, std::log((v - never) / (values.r_full - never)) / std::log(values.gamma));
}

namespace {

// Values of the planner's (automaton state, goal) plan: w[q * goals + g], the return still to come
// at g's cell in automaton state q, and the value of aiming for goal g from state s in state q.
class Plan {
 public:
  Plan(const ProductTask& task, const Evf& sup, const RewardSpec& values) : task_(task), sup_(sup), values_(values), goals_(task.family().goals()) {
    const Automaton& a = task.automaton();
    const bool dsp = task.family().spec().task_class == TaskClass::Dsp;
    w_.assign(a.states * goals_, dsp ? -1e9 : 0.0);
    const std::size_t sweeps = dsp ? a.states * goals_ + 10 : 100'000;
    for (std::size_t sweep = 0; sweep < sweeps; ++sweep) {
      double change = 0;
      for (std::size_t q = 0; q < a.states; ++q) {
        if (a.terminal(q)) continue;
        for (std::size_t g = 0; g < goals_; ++g) {
          const double v = best(task.family().domain().goal_state(g), q).second;
          change = std::max(change, std::abs(v - w_[q * goals_ + g]));
          w_[q * goals_ + g] = v;
        }
      }
      if (change < 1e-12) break;
    }
  }

  // The goal to aim for from s in automaton state q, and its value; between equal values, one
  // whose event does not fail (in dsp a long way to success can be worth an immediate failure).
  std::pair<std::size_t, double> best(std::size_t s, std::size_t q) const {
    std::size_t arg = 0;
    double top = -INFINITY;
    for (std::size_t g = 0; g < goals_; ++g) {
      const double v = aim(s, q, g), tolerance = kTieTolerance * std::max(1.0, std::abs(top));
      const bool better = v > top + tolerance;
      const bool as_good_and_safer = v >= top - tolerance && fails(q, arg) && !fails(q, g);
      if (g == 0 || better || as_good_and_safer) top = std::max(top, v), arg = g;
    }
    return {arg, top};
  }

 private:
  double aim(std::size_t s, std::size_t q, std::size_t g) const {
    const RewardSpec& spec = task_.family().spec();
    const Automaton& a = task_.automaton();
    double reach = -INFINITY;  // V̄_SUP(s, g)
    for (int act = 0; act < static_cast<int>(kActions); ++act) reach = std::max(reach, sup_.at(s, g, act));
    const std::size_t q2 = a.step(q, g);
    const bool dsp = spec.task_class == TaskClass::Dsp;
    const double end = a.accepting[q2] ? spec.r_full : a.rejecting[q2] ? spec.r_empty : (dsp ? spec.step_reward : 0.0) + (dsp ? 1.0 : spec.gamma) * w_[q2 * goals_ + g];
    // the moves in the task's terms: their cost (dsp) or their discount (discounted)
    const double moves = moves_to_reach(reach, values_);
    return dsp ? moves * spec.step_reward + end : std::pow(spec.gamma, moves) * end;
  }

  bool fails(std::size_t q, std::size_t g) const { return task_.automaton().rejecting[task_.automaton().step(q, g)]; }

  const ProductTask& task_;
  const Evf& sup_;
  const RewardSpec& values_;
  std::size_t goals_;
  std::vector<double> w_;
};

}  // namespace

std::vector<int> planner_policy(const ProductTask& task, const Evf& sup, const RewardSpec& values) {
  const Plan plan(task, sup, values);
  const Automaton& a = task.automaton();
  std::vector<int> action(task.size(), kStay);
  for (std::size_t q = 0; q < a.states; ++q) {
    if (a.terminal(q)) continue;
    for (std::size_t s = 0; s < task.family().states(); ++s) {
      const std::size_t g = plan.best(s, q).first;
      double values[kActions];
      for (int act = 0; act < static_cast<int>(kActions); ++act) values[act] = sup.at(s, g, act);
      action[task.index(s, q)] = greedy_action(values);
    }
  }
  return action;
}

SkillChoice skill_choice(const Automaton& a, const TaskLattice& lattice) {
  // the machine's values: 1 at success, 0 at failure, discount 0.9 per transition
  std::vector<double> v(a.states, 0.0);
  for (std::size_t q = 0; q < a.states; ++q) v[q] = a.accepting[q] ? 1.0 : 0.0;
  for (std::size_t sweep = 0; sweep <= a.states; ++sweep)
    for (std::size_t q = 0; q < a.states; ++q) {
      if (a.terminal(q)) continue;
      for (std::size_t g = 0; g < a.goals; ++g)
        if (a.step(q, g) != q) v[q] = std::max(v[q], 0.9 * v[a.step(q, g)]);
    }
  SkillChoice m;
  m.aim.resize(a.states);
  m.skill.resize(a.states);
  for (std::size_t q = 0; q < a.states; ++q) {
    m.aim[q] = q;
    if (a.terminal(q)) continue;
    for (std::size_t g = 0; g < a.goals; ++g) {
      const std::size_t t = a.step(q, g);
      if (t != q && (m.aim[q] == q || v[t] > v[m.aim[q]] || (v[t] == v[m.aim[q]] && t < m.aim[q]))) m.aim[q] = t;
    }
    // the goals that take the chosen transition, as the base tasks compose them
    const Expressibility e = lattice.express(a.goals_between(q, m.aim[q]));  // not empty: aim is a successor
    if (!e.expression) throw TemporalTaskError("the skill of automaton state " + std::to_string(q) + " is not expressible with these base tasks");
    m.skill[q] = e.expression->expr;
  }
  return m;
}

SkillMachine skill_machine(const ProductTask& task, const TaskLattice& lattice, const std::function<Evf(const TaskExpr&)>& compose) {
  const Automaton& a = task.automaton();
  SkillMachine m{std::vector<int>(task.size(), kStay), skill_choice(a, lattice)};
  for (std::size_t q = 0; q < a.states; ++q) {
    if (a.terminal(q)) continue;
    // GPI over the goals the transition wants: one it does not want would be an event that, in
    // the composed task, ends it with r_∅ (better than a long way round), but here leaves the
    // automaton where it is
    const GoalSet wanted = a.goals_between(q, m.choice.aim[q]);
    const Evf skill = compose(*m.choice.skill[q]);
    for (std::size_t s = 0; s < task.family().states(); ++s) {
      double values[kActions];
      for (int act = 0; act < static_cast<int>(kActions); ++act) {
        values[act] = -INFINITY;
        for (std::size_t g : wanted.members()) values[act] = std::max(values[act], skill.at(s, g, act));
      }
      m.action[task.index(s, q)] = greedy_action(values);
    }
  }
  return m;
}

}  // namespace ta
