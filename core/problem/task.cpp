#include "problem/task.hpp"

#include <algorithm>
#include <cmath>

namespace ta {

const char* class_name(TaskClass c) { return c == TaskClass::Dsp ? "dsp" : "discounted"; }

std::optional<TaskClass> parse_class(const std::string& s) {
  if (s == "dsp") return TaskClass::Dsp;
  if (s == "discounted") return TaskClass::Discounted;
  return std::nullopt;
}

double RewardSpec::r_min() const { return std::min(step_reward, r_empty); }
double RewardSpec::r_max() const { return std::max(step_reward, r_full); }

RewardSpec RewardSpec::dsp(int d, double step, double r_empty, double r_full) {
  RewardSpec s{TaskClass::Dsp, step, r_empty, r_full, 1.0, 0.0, d};
  s.rbar_min = std::min(s.r_min(), (s.r_min() - s.r_max()) * d);
  return s;
}

RewardSpec RewardSpec::discounted(double gamma, double r_full) {
  return RewardSpec{TaskClass::Discounted, 0.0, 0.0, r_full, gamma, 0.0, 0};
}

RewardSpec RewardSpec::for_class(TaskClass c, int d) {
  return c == TaskClass::Dsp ? dsp(d) : discounted();
}

Task boolean_task(const GoalSet& desired, const RewardSpec& spec) {
  Task t{std::vector<double>(desired.universe(), spec.r_empty)};
  for (std::size_t g = 0; g < desired.universe(); ++g)
    if (desired.contains(g)) t.goal_reward[g] = spec.r_full;
  return t;
}

Task dense_task(const std::vector<double>& levels, const RewardSpec& spec) {
  Task t{std::vector<double>(levels.size())};
  for (std::size_t g = 0; g < levels.size(); ++g) t.goal_reward[g] = spec.r_empty + levels[g] * (spec.r_full - spec.r_empty);
  return t;
}

Task task_sup(std::size_t goals, const RewardSpec& spec) { return Task{std::vector<double>(goals, spec.r_full)}; }
Task task_inf(std::size_t goals, const RewardSpec& spec) { return Task{std::vector<double>(goals, spec.r_empty)}; }

std::optional<GoalSet> desired_goals(const Task& task, const RewardSpec& spec) {
  GoalSet set(task.goal_reward.size());
  // rewards made by the algebra (r_U + r_∅ - r) may be off by rounding
  const double tol = 1e-9 * std::max(1.0, std::abs(spec.r_full) + std::abs(spec.r_empty));
  for (std::size_t g = 0; g < task.goal_reward.size(); ++g) {
    if (std::abs(task.goal_reward[g] - spec.r_full) <= tol) set.insert(g);
    else if (std::abs(task.goal_reward[g] - spec.r_empty) > tol) return std::nullopt;
  }
  return set;
}

}  // namespace ta
