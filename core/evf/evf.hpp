#pragma once
// An extended value function Q̄(s, g, a) (thesis Def. 4.2.3) as a dense float64 tensor.
// Layout: q[(s * goals + g) * 5 + a], states in the domain's row-major order of free cells,
// goals in the map's goal order, actions UP RIGHT DOWN LEFT STAY.
#include <cstddef>
#include <vector>

#include "problem/domain.hpp"

namespace ta {

// Greedy tie-break, used for every policy: the lowest action index whose value is within
// kTieTolerance * max(1, |best|) of the best, so rounding noise never flips a choice.
inline constexpr double kTieTolerance = 1e-9;
int greedy_action(const double* values_of_5_actions);

struct Evf {
  std::size_t states = 0;
  std::size_t goals = 0;
  std::vector<double> q;

  Evf() = default;
  Evf(std::size_t s, std::size_t g, double fill = 0.0) : states(s), goals(g), q(s * g * kActions, fill) {}

  std::size_t index(std::size_t s, std::size_t g, int a) const { return (s * goals + g) * kActions + static_cast<std::size_t>(a); }
  double& at(std::size_t s, std::size_t g, int a) { return q[index(s, g, a)]; }
  double at(std::size_t s, std::size_t g, int a) const { return q[index(s, g, a)]; }
  std::size_t size() const { return q.size(); }

  // Q(s, a) = max_g Q̄(s, g, a) (Theorem 4.2.1), layout [s * 5 + a].
  std::vector<double> max_over_goals() const;
  // V(s) = max_a max_g Q̄(s, g, a).
  std::vector<double> values() const;
  // V̄(s, g) = max_a Q̄(s, g, a), layout [s * goals + g].
  std::vector<double> goal_values() const;
  // π(s) = argmax_a max_g Q̄(s, g, a) with the documented tie-break.
  std::vector<int> greedy_policy() const;
};

// Greedy policy and values of a standard Q table, layout [s * 5 + a].
std::vector<int> greedy_policy_of_q(const std::vector<double>& q);
std::vector<double> values_of_q(const std::vector<double>& q);

double max_abs_difference(const std::vector<double>& a, const std::vector<double>& b);

}  // namespace ta
