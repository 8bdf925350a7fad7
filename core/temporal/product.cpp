#include "temporal/product.hpp"

#include <algorithm>
#include <cmath>

#include "evf/evf.hpp"

namespace ta {

ProductTask::ProductTask(const TaskFamily& family, const Automaton& automaton, std::function<void()> every_sweep)
    : family_(&family), automaton_(&automaton), every_sweep_(std::move(every_sweep)) {
  if (automaton.goals != family.goals()) throw TemporalTaskError("the automaton is of another domain's goals");
  if (family.spec().task_class == TaskClass::Dsp && !(family.spec().step_reward < 0))
    throw TemporalTaskError("a temporal task in the dsp class needs a negative step reward (an episode that wanders would cost nothing)");
  // longer than any episode that ends on purpose: every product state once, many times over
  horizon_ = 20 * size() + 1000;
}

double ProductTask::backup(std::size_t s, std::size_t q, int a, const std::vector<double>& v, bool success) const {
  const RewardSpec& spec = family_->spec();
  const GridDomain& d = family_->domain();
  if (a == kStay && d.goal_of(s) >= 0) {
    const std::size_t q2 = automaton_->step(q, static_cast<std::size_t>(d.goal_of(s)));
    if (automaton_->accepting[q2]) return success ? 1.0 : spec.r_full;
    if (automaton_->rejecting[q2]) return success ? 0.0 : spec.r_empty;
    const double step = spec.task_class == TaskClass::Dsp ? spec.step_reward : 0.0;
    return success ? v[index(s, q2)] : step + spec.gamma * v[index(s, q2)];
  }
  double total = 0;
  for (const Outcome& o : family_->outcomes(s, a)) total += o.prob * (success ? v[index(o.next, q)] : o.reward + spec.gamma * v[index(o.next, q)]);
  return total;
}

ProductTask::Solution ProductTask::solve() const {
  const std::size_t states = family_->states(), n = size();
  Solution sol{std::vector<double>(n, 0.0), std::vector<int>(n, kStay)};
  std::vector<double> next(n, 0.0);
  for (std::size_t sweep = 0; sweep < horizon_; ++sweep) {
    if (every_sweep_) every_sweep_();
    double change = 0;
    for (std::size_t q = 0; q < automaton_->states; ++q) {
      if (automaton_->terminal(q)) continue;
      for (std::size_t s = 0; s < states; ++s) {
        double best = -INFINITY;
        int arg = kStay;
        for (int a = 0; a < static_cast<int>(kActions); ++a) {
          const double b = backup(s, q, a, sol.value, false);
          if (a == 0 || b > best + kTieTolerance * std::max(1.0, std::abs(best))) best = b, arg = a;
        }
        next[index(s, q)] = best;
        sol.action[index(s, q)] = arg;
        change = std::max(change, std::abs(best - sol.value[index(s, q)]));
      }
    }
    std::swap(next, sol.value);
    if (change < 1e-13) break;
  }
  return sol;
}

ProductTask::Episode ProductTask::play(const std::vector<int>& policy, std::size_t start, std::size_t step_limit, Rng* rng) const {
  const RewardSpec& spec = family_->spec();
  const GridDomain& d = family_->domain();
  Episode e;
  std::size_t s = start, q = automaton_->initial;
  double discount = 1;
  e.states.push_back(s);
  e.automaton.push_back(q);
  for (std::size_t step = 0; step < step_limit && !e.success && !e.failure; ++step) {
    const int a = policy[index(s, q)];
    if (a == kStay && d.goal_of(s) >= 0) {
      q = automaton_->step(q, static_cast<std::size_t>(d.goal_of(s)));
      e.success = automaton_->accepting[q];
      e.failure = automaton_->rejecting[q];
      e.ret += discount * (e.success ? spec.r_full : e.failure ? spec.r_empty : spec.task_class == TaskClass::Dsp ? spec.step_reward : 0.0);
    } else {
      const Outcome& o = sample_outcome(family_->outcomes(s, a), rng);
      e.ret += discount * o.reward;
      s = o.next;
    }
    discount *= spec.gamma;
    e.states.push_back(s);
    e.automaton.push_back(q);
  }
  return e;
}

ProductTask::Evaluation ProductTask::evaluate(const std::vector<int>& policy) const {
  const std::size_t states = family_->states(), n = size();
  Evaluation e{std::vector<double>(n, 0.0), std::vector<double>(n, 0.0)};
  std::vector<double> next(n, 0.0);
  for (bool success : {false, true}) {
    std::vector<double>& v = success ? e.success : e.value;
    for (std::size_t sweep = 0; sweep < horizon_; ++sweep) {
      if (every_sweep_) every_sweep_();
      double change = 0;
      for (std::size_t q = 0; q < automaton_->states; ++q) {
        if (automaton_->terminal(q)) continue;
        for (std::size_t s = 0; s < states; ++s) {
          const double b = backup(s, q, policy[index(s, q)], v, success);
          next[index(s, q)] = b;
          change = std::max(change, std::abs(b - v[index(s, q)]));
        }
      }
      std::swap(next, v);
      if (change < 1e-13) break;
    }
  }
  return e;
}

}  // namespace ta
