#pragma once
// A family of goal-reaching tasks on one domain: the shared dynamics and internal rewards as
// explicit outcome lists, which is all the exact solver and the environment need.
#include <cstdint>
#include <span>
#include <vector>

#include "problem/domain.hpp"
#include "problem/task.hpp"

namespace ta {

struct Outcome {
  double prob;
  std::uint32_t next;
  double reward;  // internal reward for this transition
};

class Rng;
// Draws one outcome by its probability; deterministic pairs (one outcome) need no generator.
const Outcome& sample_outcome(std::span<const Outcome> outcomes, Rng* rng);

// The dense internal reward of thesis 5.5.1 (after Peng et al. 2019): on entering s',
// 0.1 / |G| * sum over goals of exp(-|s' - g|^2 / 4), |.| the Euclidean distance in cells.
std::vector<double> dense_internal_bonus(const GridDomain& domain);

class TaskFamily {
 public:
  // internal_bonus (optional, one per state) is added to the step reward on entering that state:
  // the dense-reward relaxation of thesis 5.5.1.
  TaskFamily(const GridDomain& domain, RewardSpec spec, std::vector<double> internal_bonus = {});

  const GridDomain& domain() const { return *domain_; }
  const RewardSpec& spec() const { return spec_; }
  std::size_t states() const { return domain_->state_count(); }
  std::size_t goals() const { return domain_->goal_count(); }
  bool deterministic() const { return domain_->slip() == 0.0; }
  // STAY on a goal where this task's episodes end.
  bool ends_episode(const Task& task, std::size_t s, int a) const {
    return domain_->is_terminal(s, a) && task.stops_at(static_cast<std::size_t>(domain_->goal_of(s)));
  }

  // The outcomes of a non-terminal (state, action).
  std::span<const Outcome> outcomes(std::size_t s, int a) const {
    const auto i = s * kActions + static_cast<std::size_t>(a);
    return {outcomes_.data() + begin_[i], begin_[i + 1] - begin_[i]};
  }

 private:
  const GridDomain* domain_;
  RewardSpec spec_;
  std::vector<Outcome> outcomes_;
  std::vector<std::size_t> begin_;
};

}  // namespace ta
