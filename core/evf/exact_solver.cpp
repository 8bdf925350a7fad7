#include "evf/exact_solver.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace ta {

namespace {

// Solves one MDP of the family whose terminal (goal, STAY) rewards are terminal_reward[goal];
// writes Q(s, a) to out[s * stride + a].
void solve_one(const TaskFamily& f, const Task& task, const std::vector<double>& terminal_reward, double* out, std::size_t stride,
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
    if (f.ends_episode(task, s, a)) return terminal_reward[static_cast<std::size_t>(d.goal_of(s))];
    double sum = 0.0;
    for (const Outcome& o : f.outcomes(s, a)) sum += o.prob * (o.reward + gamma * v[o.next]);
    return sum;
  };

  int sweep = 0;
  for (;; ++sweep) {
    if (sweep >= opt.max_sweeps) {  // an answer that has not converged is not an answer
      if (stats) stats->converged = false;
      throw std::runtime_error("the exact solver did not converge in " + std::to_string(opt.max_sweeps) +
                               " sweeps (rewards that make some return unbounded, or a map too large)");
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
    if (std::isinf(v[s])) throw std::runtime_error("state " + std::to_string(s) + " cannot reach any goal where the task's episodes end");
    for (int a = 0; a < static_cast<int>(kActions); ++a) out[s * stride + static_cast<std::size_t>(a)] = q_of(s, a);
  }
  if (stats) stats->sweeps = std::max(stats->sweeps, sweep + 1);
}

void check_task(const TaskFamily& f, const Task& t) {
  if (!t.stops.empty() && t.stops.size() != f.goals()) throw std::invalid_argument("the task's absorbing set has the wrong size");
  if (t.goal_reward.size() != f.goals())
    throw std::invalid_argument("task has " + std::to_string(t.goal_reward.size()) + " goal rewards, the map has " + std::to_string(f.goals()) + " goals");
}

}  // namespace

PolicyValues policy_values(const TaskFamily& f, const Task& task, const std::vector<int>& policy, const SolveOptions& opt) {
  check_task(f, task);
  if (policy.size() != f.states()) throw std::invalid_argument("policy has the wrong number of states");
  const std::size_t n = f.states();
  const double gamma = f.spec().gamma;
  const GridDomain& d = f.domain();
  // which states reach a stop with positive probability under π; the others never end
  std::vector<bool> ends(n, false);
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t s = 0; s < n; ++s) {
      if (ends[s]) continue;
      bool e = f.ends_episode(task, s, policy[s]);
      if (!e)
        for (const Outcome& o : f.outcomes(s, policy[s])) e = e || ends[o.next];
      if (e) ends[s] = changed = true;
    }
  }
  // undiscounted, a chance of never ending is already worth -inf: only states that stop with
  // probability 1 keep a finite value
  if (gamma >= 1.0)
    for (bool changed = true; changed;) {
      changed = false;
      for (std::size_t s = 0; s < n; ++s) {
        if (!ends[s] || f.ends_episode(task, s, policy[s])) continue;
        for (const Outcome& o : f.outcomes(s, policy[s]))
          if (!ends[o.next]) {
            ends[s] = false;
            changed = true;
            break;
          }
      }
    }
  PolicyValues out{std::vector<double>(n, 0.0), true};
  std::vector<double>& v = out.v;
  for (int sweep = 0; sweep < opt.max_sweeps; ++sweep) {
    double delta = 0;
    for (std::size_t s = 0; s < n; ++s) {
      if (!ends[s]) continue;
      const int a = policy[s];
      double x;
      if (f.ends_episode(task, s, a)) {
        x = task.goal_reward[static_cast<std::size_t>(d.goal_of(s))];
      } else {
        x = 0;
        for (const Outcome& o : f.outcomes(s, a)) x += o.prob * (o.reward + gamma * (ends[o.next] ? v[o.next] : 0.0));
      }
      delta = std::max(delta, std::abs(x - v[s]));
      v[s] = x;
    }
    if (delta <= opt.tolerance) break;
    if (sweep + 1 == opt.max_sweeps) out.proper = false;
  }
  for (std::size_t s = 0; s < n; ++s)
    if (!ends[s]) {
      out.proper = false;
      // never ending: nothing to earn when discounted (internal rewards of this class are 0), -inf in DSP
      v[s] = gamma < 1.0 ? 0.0 : -std::numeric_limits<double>::infinity();
    }
  return out;
}

Evf solve_evf(const TaskFamily& f, const Task& task, const SolveOptions& opt, SolveStats* stats) {
  check_task(f, task);
  Evf evf(f.states(), f.goals());
  std::vector<double> terminal(f.goals());
  for (std::size_t g = 0; g < f.goals(); ++g) {
    // the extended reward r̄: r̄_MIN for stopping at any goal other than g (Def. 4.2.1)
    std::fill(terminal.begin(), terminal.end(), f.spec().rbar_min);
    terminal[g] = task.goal_reward[g];
    solve_one(f, task, terminal, &evf.q[g * kActions], f.goals() * kActions, opt, stats);
  }
  return evf;
}

std::vector<double> solve_q(const TaskFamily& f, const Task& task, const SolveOptions& opt, SolveStats* stats) {
  check_task(f, task);
  std::vector<double> q(f.states() * kActions);
  solve_one(f, task, task.goal_reward, q.data(), kActions, opt, stats);
  return q;
}

}  // namespace ta
