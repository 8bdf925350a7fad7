#include "dqn_eval.hpp"

#include <cmath>

#include "rollouts.hpp"

namespace ta::dqn {

Evf network_evf(nn::Network<float>& net, const GameInputs& inputs) {
  const std::size_t states = inputs.boards(), goals = game::kObjects;
  const int actions = net.outputs();
  Evf out(states, goals, 0.0);
  // one batch per goal: every board against that goal's image
  nn::Tensor<float> batch = inputs.batch(static_cast<int>(states));
  for (std::size_t g = 0; g < goals; ++g) {
    for (std::size_t s = 0; s < states; ++s) inputs.write(batch, static_cast<int>(s), s, g);
    const nn::Tensor<float>& q = net.forward(batch);
    for (std::size_t s = 0; s < states; ++s)
      for (std::size_t a = 0; a < kActions; ++a)
        out.q[(s * goals + g) * kActions + a] = a < static_cast<std::size_t>(actions) ? q.data[s * static_cast<std::size_t>(actions) + a] : -1e9;
  }
  return out;
}

PolicyScore score_policy(const game::GameOracle& oracle, const GoalSet& task, const std::vector<int>& policy) {
  const std::vector<double> best = oracle.optimal_values(task);
  const StartReturns r = returns_from_every_start(oracle.family(), oracle.grid_task(task), policy, best, 50);
  PolicyScore out;
  out.starts = r.returns.size();
  for (std::size_t s = 0; s < out.starts; ++s) {
    const double gap = best[s] - r.returns[s];
    out.optimal_starts += std::abs(gap) <= 1e-6;
    out.mean_return_gap += gap / static_cast<double>(out.starts);
  }
  return out;
}

std::vector<double> evf_errors(const Evf& learned, const Evf& exact) {
  std::vector<double> worst(exact.goals, 0.0);
  for (std::size_t s = 0; s < exact.states; ++s)
    for (std::size_t g = 0; g < exact.goals; ++g)
      for (std::size_t a = 0; a < kActions; ++a) {
        const std::size_t i = (s * exact.goals + g) * kActions + a;
        worst[g] = std::max(worst[g], std::abs(learned.q[i] - exact.q[i]));
      }
  return worst;
}

}  // namespace ta::dqn
