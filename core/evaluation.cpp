#include "evaluation.hpp"

#include <cmath>
#include <stdexcept>

namespace ta {

Trajectory rollout(const TaskFamily& f, const Task& task, const std::vector<int>& policy, std::size_t start,
                   int step_limit, Rng* rng) {
  if (policy.size() != f.states()) throw std::invalid_argument("policy has the wrong number of states");
  const GridDomain& d = f.domain();
  Trajectory t;
  std::size_t s = start;
  double discount = 1.0;
  t.states.push_back(s);
  for (int step = 0; step < step_limit; ++step) {
    const int a = policy[s];
    t.actions.push_back(a);
    if (d.is_terminal(s, a)) {
      t.goal = d.goal_of(s);
      t.ret += discount * task.goal_reward[static_cast<std::size_t>(t.goal)];
      t.terminated = true;
      return t;
    }
    const auto outs = f.outcomes(s, a);
    const Outcome* pick = &outs[0];
    if (outs.size() > 1) {
      if (!rng) throw std::invalid_argument("a stochastic rollout needs a random generator");
      double u = rng->uniform(), acc = 0.0;
      for (const Outcome& o : outs) {
        acc += o.prob;
        pick = &o;
        if (u < acc) break;
      }
    }
    t.ret += discount * pick->reward;
    discount *= f.spec().gamma;
    s = pick->next;
    t.states.push_back(s);
  }
  return t;
}

StartEvaluation evaluate_from_every_start(const TaskFamily& f, const Task& task, const std::vector<int>& policy,
                                          const std::vector<double>& optimal, int step_limit) {
  if (!f.deterministic()) throw std::invalid_argument("evaluation from every start needs deterministic dynamics");
  if (step_limit <= 0) step_limit = static_cast<int>(4 * f.states() + 10);
  StartEvaluation e;
  e.optimal = optimal;
  for (std::size_t s = 0; s < f.states(); ++s) {
    const Trajectory t = rollout(f, task, policy, s, step_limit);
    const double r = t.ret;
    e.returns.push_back(r);
    e.failures += !t.terminated;
    // never stopping is optimal only when nothing can be earned (discounted, V* = 0); in DSP it is
    // an improper policy, worth -inf
    const bool proper = t.terminated || f.spec().gamma < 1.0;
    if (proper && r >= optimal[s] - kReturnTolerance * std::max(1.0, std::abs(optimal[s]))) ++e.optimal_starts;
    e.mean_return += r / static_cast<double>(f.states());
    e.optimal_mean_return += optimal[s] / static_cast<double>(f.states());
  }
  return e;
}

}  // namespace ta
