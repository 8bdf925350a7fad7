#pragma once
// A temporal task on a map as one decision process: the map's states times the automaton's
// (thesis 6.1's next step; the product of a reward machine and its world). STAY on a goal is the
// event: the automaton moves; success pays r_U and failure r_∅ and end the episode, as a base
// task ends; otherwise the step pays the class's step reward (dsp) or nothing (discounted) and the
// episode goes on from that cell. Values are of episodes cut at a horizon (horizon()), so one that
// never ends has a finite, very low value; every episode that ends before it is valued exactly.
#include <cstddef>
#include <functional>
#include <vector>

#include "problem/task_family.hpp"
#include "temporal/automaton.hpp"

namespace ta {

class ProductTask {
 public:
  // Throws TemporalTaskError for a dsp class whose step reward is not negative (a wandering
  // episode would cost nothing). every_sweep (optional) runs before each sweep of solve and
  // evaluate: a caller's cancellation may throw from it.
  ProductTask(const TaskFamily& family, const Automaton& automaton, std::function<void()> every_sweep = {});

  const TaskFamily& family() const { return *family_; }
  const Automaton& automaton() const { return *automaton_; }
  std::size_t index(std::size_t state, std::size_t q) const { return q * family_->states() + state; }
  std::size_t size() const { return automaton_->states * family_->states(); }
  std::size_t horizon() const { return horizon_; }

  // The optimal values ([index(s, q)]) and a greedy action for each (the exact judge).
  struct Solution {
    std::vector<double> value;
    std::vector<int> action;
  };
  Solution solve() const;
  // The expected return of acting by policy[index(s, q)] from each (s, q), and the chance of
  // ending in success.
  struct Evaluation {
    std::vector<double> value, success;
  };
  Evaluation evaluate(const std::vector<int>& policy) const;

  // One episode of policy from `start` (the automaton initial), at most step_limit steps; rng
  // samples the slips (it may be nullptr on a map that does not slip).
  struct Episode {
    std::vector<std::size_t> states, automaton;  // where it stood and in which automaton state, from the start
    bool success = false, failure = false;
    double ret = 0;
  };
  Episode play(const std::vector<int>& policy, std::size_t start, std::size_t step_limit, Rng* rng = nullptr) const;

 private:
  // One Bellman backup of action a at (s, q) over `v`; success: the same for the success chance.
  double backup(std::size_t s, std::size_t q, int a, const std::vector<double>& v, bool success) const;

  const TaskFamily* family_;
  const Automaton* automaton_;
  std::size_t horizon_;
  std::function<void()> every_sweep_;
};

}  // namespace ta
