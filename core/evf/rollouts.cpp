#include "evf/rollouts.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "problem/grid_env.hpp"

namespace ta {

namespace {

// The episode loop: a deterministic policy from `start` until the task ends it or the limit;
// the path is recorded when `path` is given.
EpisodeOutcome follow(const TaskFamily& f, const Task& task, const std::vector<int>& policy, std::size_t s, int step_limit, Rng* rng,
                      Trajectory* path) {
  double ret = 0.0, discount = 1.0;
  for (int step = 0; step < step_limit; ++step) {
    const int a = policy[s];
    const Transition t = take_step(f, task, s, a, rng);
    ret += discount * t.reward;
    if (path) path->actions.push_back(a);
    if (t.terminated) {
      if (path) path->goal = f.domain().goal_of(s);
      return {ret, true};
    }
    discount *= f.spec().gamma;
    s = t.next;
    if (path) path->states.push_back(s);
  }
  return {ret, false};
}

}  // namespace

Trajectory rollout(const TaskFamily& f, const Task& task, const std::vector<int>& policy, std::size_t start, int step_limit, Rng* rng) {
  if (policy.size() != f.states()) throw std::invalid_argument("policy has the wrong number of states");
  Trajectory t;
  t.states.push_back(start);
  const EpisodeOutcome e = follow(f, task, policy, start, step_limit, rng, &t);
  t.ret = e.ret;
  t.terminated = e.terminated;
  return t;
}

EpisodeOutcome run_episode(const TaskFamily& f, const Task& task, const std::vector<int>& policy, std::size_t s, int step_limit, Rng& rng) {
  return follow(f, task, policy, s, step_limit, &rng, nullptr);
}

ReturnSummary summarise_returns(std::vector<double> r) {
  if (r.empty()) throw std::invalid_argument("at least one return is needed");
  ReturnSummary out;
  const std::size_t n = r.size();
  out.episodes = n;
  for (double x : r) out.mean += x / static_cast<double>(n);
  std::sort(r.begin(), r.end());
  // quartiles by linear interpolation between order statistics (numpy's default)
  auto quantile = [&](double p) {
    const double pos = p * static_cast<double>(n - 1);
    const auto lo = static_cast<std::size_t>(pos);
    const double frac = pos - static_cast<double>(lo);
    return lo + 1 < n ? r[lo] + frac * (r[lo + 1] - r[lo]) : r[lo];
  };
  out.q1 = quantile(0.25);
  out.median = quantile(0.5);
  out.q3 = quantile(0.75);
  out.min = r.front();
  out.max = r.back();
  const double iqr = out.q3 - out.q1;
  out.whisker_low = *std::lower_bound(r.begin(), r.end(), out.q1 - 1.5 * iqr);
  out.whisker_high = *(std::upper_bound(r.begin(), r.end(), out.q3 + 1.5 * iqr) - 1);
  return out;
}

ReturnSummary summarise_random_starts(const TaskFamily& f, const Task& task, const std::vector<int>& policy, std::size_t episodes,
                                      int step_limit, Rng& rng) {
  if (episodes == 0) throw std::invalid_argument("at least one episode is needed");
  std::vector<double> r(episodes);
  std::size_t failures = 0;
  for (std::size_t i = 0; i < episodes; ++i) {
    const auto e = run_episode(f, task, policy, static_cast<std::size_t>(rng.below(f.states())), step_limit, rng);
    r[i] = e.ret;
    failures += !e.terminated;
  }
  ReturnSummary out = summarise_returns(std::move(r));
  out.failures = failures;
  return out;
}

StartReturns returns_from_every_start(const TaskFamily& f, const Task& task, const std::vector<int>& policy,
                                          const std::vector<double>& optimal, int step_limit) {
  if (!f.deterministic()) throw std::invalid_argument("evaluation from every start needs deterministic dynamics");
  if (step_limit <= 0) step_limit = static_cast<int>(4 * f.states() + 10);
  StartReturns e;
  e.optimal = optimal;
  for (std::size_t s = 0; s < f.states(); ++s) {
    const Trajectory t = rollout(f, task, policy, s, step_limit);
    const double r = t.ret;
    e.returns.push_back(r);
    e.failures += !t.terminated;
    // never stopping is optimal only when nothing can be earned (discounted, V* = 0); in DSP it is
    // an improper policy, worth -inf
    const bool proper = t.terminated || f.spec().gamma < 1.0;
    if (proper && is_optimal_return(r, optimal[s])) ++e.optimal_starts;
    e.mean_return += r / static_cast<double>(f.states());
    e.optimal_mean_return += optimal[s] / static_cast<double>(f.states());
  }
  return e;
}

}  // namespace ta
