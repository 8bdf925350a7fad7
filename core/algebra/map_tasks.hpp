#pragma once
// The named tasks of a map as tasks of a family, and any expression over them as a task
// (the task-reward interpretation of the expression language).
#include <string>
#include <vector>

#include "algebra/algebra.hpp"
#include "problem/grid_map.hpp"
#include "problem/task.hpp"

namespace ta {

struct MapTasks {
  std::vector<std::string> names;
  std::vector<Task> tasks;

  MapTasks(const GridMap& map, const RewardSpec& spec) : spec_(spec), goals_(map.goals.size()) {
    for (const auto& t : map.tasks) {
      names.push_back(t.name);
      tasks.push_back(dense_task(t.levels, spec));
    }
  }
  TaskExpr parse(const std::string& text) const { return parse_expr(text, names); }
  Task task_of(const TaskExpr& e) const { return evaluate(e, TaskRewardAlgebra{goals_, spec_, &tasks}); }

 private:
  RewardSpec spec_;
  std::size_t goals_;
};

}  // namespace ta
