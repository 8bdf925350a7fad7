#include "world.hpp"

#include <cmath>
#include <stdexcept>

namespace ta::app {

RewardSpec reward_spec_of(const WorldSettings& s, int diameter) {
  if (s.task_class == TaskClass::Discounted) return RewardSpec::discounted(s.gamma, s.r_full);
  return RewardSpec::dsp(diameter, s.step, s.r_empty, s.r_full);
}

WorldSettings with_rewards_of(WorldSettings s, const RewardSpec& spec) {
  s.task_class = spec.task_class;
  s.r_full = spec.r_full;
  s.r_empty = spec.r_empty;
  s.step = spec.step_reward;
  if (spec.task_class == TaskClass::Discounted) s.gamma = spec.gamma;
  return s;
}

std::string settings_problem(const WorldSettings& s) {
  if (const std::string why = slip_problem(s.slip); !why.empty()) return why;
  if (!std::isfinite(s.r_full) || !std::isfinite(s.r_empty) || !std::isfinite(s.step)) return "rewards must be finite";
  if (s.task_class == TaskClass::Dsp) {
    if (!(s.r_full > s.r_empty)) return "r_U must be larger than r_∅";
    if (!(s.step < 0)) return "the step reward must be negative (DSP tasks must end)";
  } else {
    if (!(s.gamma > 0 && s.gamma < 1)) return "γ must be in (0, 1)";
    if (!(s.r_full > 0)) return "r_U must be positive (r_∅ is 0 in the discounted class)";
  }
  return "";
}

World::World(GridMap map, const WorldSettings& s)
    : settings(s), domain(std::move(map), s.slip),
      family(domain, reward_spec_of(s, domain.diameter()), s.dense_internal ? dense_internal_bonus(domain) : std::vector<double>{}) {
  const std::string problem = settings_problem(s);
  if (!problem.empty()) throw std::invalid_argument(problem);
}

std::shared_ptr<const World> make_world(GridMap map, const WorldSettings& settings) {
  return std::make_shared<const World>(std::move(map), settings);
}

}  // namespace ta::app
