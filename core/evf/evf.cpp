#include "evf/evf.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace ta {

int greedy_action(const double* v) {
  double best = v[0];
  for (std::size_t a = 1; a < kActions; ++a) best = std::max(best, v[a]);
  const double slack = kTieTolerance * std::max(1.0, std::abs(best));
  for (std::size_t a = 0; a < kActions; ++a)
    if (v[a] >= best - slack) return static_cast<int>(a);
  return 0;
}

std::vector<double> Evf::max_over_goals() const {
  std::vector<double> out(states * kActions, -std::numeric_limits<double>::infinity());
  for (std::size_t s = 0; s < states; ++s)
    for (std::size_t g = 0; g < goals; ++g)
      for (std::size_t a = 0; a < kActions; ++a)
        out[s * kActions + a] = std::max(out[s * kActions + a], q[(s * goals + g) * kActions + a]);
  return out;
}

std::vector<double> Evf::values() const { return values_of_q(max_over_goals()); }

std::vector<double> Evf::goal_values() const {
  std::vector<double> out(states * goals);
  for (std::size_t i = 0; i < states * goals; ++i)
    out[i] = *std::max_element(q.begin() + static_cast<std::ptrdiff_t>(i * kActions),
                               q.begin() + static_cast<std::ptrdiff_t>((i + 1) * kActions));
  return out;
}

std::vector<int> Evf::greedy_policy() const { return greedy_policy_of_q(max_over_goals()); }

std::vector<int> greedy_policy_of_q(const std::vector<double>& q) {
  std::vector<int> pi(q.size() / kActions);
  for (std::size_t s = 0; s < pi.size(); ++s) pi[s] = greedy_action(&q[s * kActions]);
  return pi;
}

std::vector<double> values_of_q(const std::vector<double>& q) {
  std::vector<double> v(q.size() / kActions);
  for (std::size_t s = 0; s < v.size(); ++s)
    v[s] = *std::max_element(q.begin() + static_cast<std::ptrdiff_t>(s * kActions),
                             q.begin() + static_cast<std::ptrdiff_t>((s + 1) * kActions));
  return v;
}

double max_abs_difference(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) throw std::invalid_argument("tensors of different sizes");
  double m = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double d = std::abs(a[i] - b[i]);
    if (std::isnan(d)) return std::numeric_limits<double>::infinity();
    m = std::max(m, d);
  }
  return m;
}

}  // namespace ta
