#include "problem/task_family.hpp"

#include <cmath>
#include <map>

#include "support/rng.hpp"
#include <stdexcept>

namespace ta {

const Outcome& sample_outcome(std::span<const Outcome> outs, Rng* rng) {
  if (outs.size() == 1) return outs[0];
  if (!rng) throw std::invalid_argument("a stochastic transition needs a random generator");
  const double u = rng->uniform();
  double acc = 0.0;
  for (const Outcome& o : outs) {
    acc += o.prob;
    if (u < acc) return o;
  }
  return outs.back();  // rounding left the sum a hair below 1
}

std::vector<double> dense_internal_bonus(const GridDomain& d) {
  std::vector<double> bonus(d.state_count(), 0.0);
  for (std::size_t s = 0; s < d.state_count(); ++s) {
    for (std::size_t g = 0; g < d.goal_count(); ++g) {
      const Cell a = d.cell_of(s), b = d.map().goals[g];
      const double dr = a.row - b.row, dc = a.col - b.col;
      bonus[s] += std::exp(-(dr * dr + dc * dc) / 4.0);
    }
    bonus[s] *= 0.1 / static_cast<double>(d.goal_count());
  }
  return bonus;
}

TaskFamily::TaskFamily(const GridDomain& domain, RewardSpec spec, std::vector<double> bonus)
    : domain_(&domain), spec_(spec) {
  const std::size_t n = domain.state_count();
  if (!bonus.empty() && bonus.size() != n) throw std::invalid_argument("internal bonus needs one value per state");
  if (bonus.empty()) bonus.assign(n, 0.0);
  const double p = domain.slip();
  begin_.push_back(0);
  for (std::size_t s = 0; s < n; ++s) {
    for (int a = 0; a < static_cast<int>(kActions); ++a) {
      // merge moves that land in the same place (e.g. two blocked moves both stay)
      std::map<std::size_t, double> dest;
      if (a == kStay || p == 0.0) {
        dest[domain.move(s, a)] += 1.0;
      } else {
        dest[domain.move(s, a)] += 1.0 - p;
        for (int other = 0; other < 4; ++other)
          if (other != a) dest[domain.move(s, other)] += p / 3.0;
      }
      for (auto [to, prob] : dest)
        if (prob > 0.0) outcomes_.push_back({prob, static_cast<std::uint32_t>(to), spec.step_reward + bonus[to]});
      begin_.push_back(outcomes_.size());
    }
  }
}

}  // namespace ta
