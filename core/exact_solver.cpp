#include "exact_solver.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace ta {

namespace {

// Solves one MDP of the family whose terminal (goal, STAY) rewards are terminal_reward[goal];
// writes Q(s, a) to out[s * stride + a].
void solve_one(const TaskFamily& f, const std::vector<double>& terminal_reward, double* out, std::size_t stride,
               const SolveOptions& opt, SolveStats* stats) {
  const std::size_t n = f.states();
  const double gamma = f.spec().gamma;
  const bool exact_stop = f.deterministic();
  // deterministic: start from -inf so sweeps are Bellman-Ford and end exactly; with slip an
  // -inf neighbour would poison every expectation, so start from 0 (value iteration converges
  // from any finite start for discounted and for shortest-path problems with proper policies)
  std::vector<double> v(n, exact_stop ? -std::numeric_limits<double>::infinity() : 0.0);
  const GridDomain& d = f.domain();

  auto q_of = [&](std::size_t s, int a) {
    if (d.is_terminal(s, a)) return terminal_reward[static_cast<std::size_t>(d.goal_of(s))];
    double sum = 0.0;
    for (const Outcome& o : f.outcomes(s, a)) sum += o.prob * (o.reward + gamma * v[o.next]);
    return sum;
  };

  int sweep = 0;
  for (;; ++sweep) {
    if (sweep >= opt.max_sweeps) {
      if (stats) stats->converged = false;
      break;
    }
    double delta = 0.0;
    bool changed = false;
    for (std::size_t s = 0; s < n; ++s) {
      double best = -std::numeric_limits<double>::infinity();
      for (int a = 0; a < static_cast<int>(kActions); ++a) best = std::max(best, q_of(s, a));
      if (best != v[s]) {
        changed = true;
        delta = std::max(delta, std::isinf(v[s]) ? std::numeric_limits<double>::infinity() : std::abs(best - v[s]));
        v[s] = best;
      }
    }
    if (!changed || (!exact_stop && delta <= opt.tolerance)) break;
  }
  for (std::size_t s = 0; s < n; ++s) {
    if (std::isinf(v[s])) throw std::runtime_error("state " + std::to_string(s) + " cannot reach any goal");
    for (int a = 0; a < static_cast<int>(kActions); ++a) out[s * stride + static_cast<std::size_t>(a)] = q_of(s, a);
  }
  if (stats) stats->sweeps = std::max(stats->sweeps, sweep + 1);
}

void check_task(const TaskFamily& f, const Task& t) {
  if (t.goal_reward.size() != f.goals())
    throw std::invalid_argument("task has " + std::to_string(t.goal_reward.size()) + " goal rewards, the map has " + std::to_string(f.goals()) + " goals");
}

}  // namespace

Evf solve_evf(const TaskFamily& f, const Task& task, const SolveOptions& opt, SolveStats* stats) {
  check_task(f, task);
  Evf evf(f.states(), f.goals());
  std::vector<double> terminal(f.goals());
  for (std::size_t g = 0; g < f.goals(); ++g) {
    // the extended reward r̄: r̄_MIN for stopping at any goal other than g (Def. 4.2.1)
    std::fill(terminal.begin(), terminal.end(), f.spec().rbar_min);
    terminal[g] = task.goal_reward[g];
    solve_one(f, terminal, &evf.q[g * kActions], f.goals() * kActions, opt, stats);
  }
  return evf;
}

std::vector<double> solve_q(const TaskFamily& f, const Task& task, const SolveOptions& opt, SolveStats* stats) {
  check_task(f, task);
  std::vector<double> q(f.states() * kActions);
  solve_one(f, task.goal_reward, q.data(), kActions, opt, stats);
  return q;
}

}  // namespace ta
