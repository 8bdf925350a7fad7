#pragma once
// Tasks of one family differ only in their rewards on the absorbing set G (thesis Assumption 3.3.1),
// so a task is its vector of goal rewards; the shared internal rewards and constants live in
// RewardSpec (the authors' code: DSP -0.1 / -0.1 / 2, gamma 1; discounted 0 / 0 / 2, gamma 0.95).
#include <optional>
#include <string>
#include <vector>

#include "support/goal_set.hpp"

namespace ta {

enum class TaskClass { Dsp, Discounted };
const char* class_name(TaskClass c);
std::optional<TaskClass> parse_class(const std::string& s);

struct RewardSpec {
  TaskClass task_class = TaskClass::Dsp;
  double step_reward = -0.1;  // internal reward r_{s,a} for every non-terminal transition
  double r_empty = -0.1;      // goal reward of an undesired goal (r_∅)
  double r_full = 2.0;        // goal reward of a desired goal (r_U)
  double gamma = 1.0;
  double rbar_min = -46.2;    // extended reward for terminating at a goal other than g (Def. 4.2.1)
  int diameter = 0;           // the diameter D that set rbar_min (DSP only)

  double r_min() const;
  double r_max() const;
  // r̄_MIN = min(r_MIN, (r_MIN - r_MAX) * D) for the map's true diameter D (thesis 4.2.2).
  static RewardSpec dsp(int diameter, double step = -0.1, double r_empty = -0.1, double r_full = 2.0);
  // r̄_MIN = r_MIN = 0 (thesis 4.2.3).
  static RewardSpec discounted(double gamma = 0.95, double r_full = 2.0);
  static RewardSpec for_class(TaskClass c, int diameter);
};

struct Task {
  std::vector<double> goal_reward;  // goal index -> r(g, STAY)
  // Which goals end an episode. Empty: all of them, the shared absorbing set of Assumption
  // 3.3.1. The "different absorbing set" relaxation of thesis 5.5.1 lets only desired goals stop.
  std::vector<bool> stops = {};
  bool stops_at(std::size_t goal) const { return stops.empty() || stops[goal]; }
  bool operator==(const Task&) const = default;
};

// The isomorphism F: P(G) -> M of thesis section 3.5.
Task boolean_task(const GoalSet& desired, const RewardSpec& spec);
// Dense goal rewards from levels in [0, 1]: r = r_∅ + level (r_U - r_∅).
Task dense_task(const std::vector<double>& levels, const RewardSpec& spec);
Task task_sup(std::size_t goals, const RewardSpec& spec);
Task task_inf(std::size_t goals, const RewardSpec& spec);
// The goal set of a Boolean task; nullopt when some goal reward is neither r_∅ nor r_U (to 1e-9).
std::optional<GoalSet> desired_goals(const Task& task, const RewardSpec& spec);

}  // namespace ta
