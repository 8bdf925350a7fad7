#pragma once
// A map with its dynamics and reward family, immutable once built: the UI and the worker share
// it through shared_ptr<const World>, so a job keeps its world alive while the user edits a new one.
#include <memory>

#include "problem/domain.hpp"
#include "problem/grid_map.hpp"
#include "problem/task_family.hpp"

namespace ta::app {

struct WorldSettings {
  double slip = 0.0;
  TaskClass task_class = TaskClass::Dsp;
  double r_full = 2.0;     // r_U, a desired goal's reward
  double r_empty = -0.1;   // r_∅ (DSP; the discounted class uses 0)
  double step = -0.1;      // internal reward per step (DSP; the discounted class uses 0)
  double gamma = 0.95;     // discounted class only
  bool dense_internal = false;  // the dense internal reward of thesis 5.5.1
  bool operator==(const WorldSettings&) const = default;
};

// Checks the settings; the message says what is wrong, empty when fine.
std::string settings_problem(const WorldSettings& s);
// The reward constants of the settings on a map of that diameter, and back: the settings with
// another task's reward constants (task class, r_U, r_∅, step reward, γ), the rest kept.
RewardSpec reward_spec_of(const WorldSettings& s, int diameter);
WorldSettings with_rewards_of(WorldSettings s, const RewardSpec& spec);

class World {
 public:
  World(GridMap map, const WorldSettings& settings);
  World(const World&) = delete;
  World& operator=(const World&) = delete;
  const GridMap& map() const { return domain.map(); }
  const WorldSettings settings;
  const GridDomain domain;
  const TaskFamily family;  // refers to domain above
};

std::shared_ptr<const World> make_world(GridMap map, const WorldSettings& settings);

}  // namespace ta::app
