#pragma once
// Base tasks, the Boolean table and the lattice of the tasks they generate (thesis 3.5, 5.3).
// A goal's code has bit j set when base task j contains it. Goals with equal codes are never
// separated by composition, so the generated tasks are exactly the unions of code classes.
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "support/goal_set.hpp"
#include "problem/grid_map.hpp"
#include "algebra/minimise.hpp"

namespace ta {

inline constexpr std::size_t kMaxBaseTasks = 31;  // a goal's code is one bit per base task in 32 bits

struct BaseTasks {
  std::vector<std::string> names;
  std::vector<GoalSet> sets;
};

// ceil(log2 |G|) generators from the well order of the goals (goal index = its code, most
// significant bit first): base task j holds the goals whose index has bit (k-1-j) set.
BaseTasks generators_from_well_order(std::size_t goal_count, const std::string& prefix = "B");

// The map's named Boolean tasks, in file order (dense tasks are left out).
BaseTasks named_boolean_tasks(const GridMap& map);

struct Expressibility {
  bool expressible = false;
  std::optional<MinimalExpr> expression;
  // goal pairs (one desired, one not) that no base task separates
  std::vector<std::pair<std::size_t, std::size_t>> inseparable;
};

struct GeneratedTask {
  GoalSet goals;
  MinimalExpr expression;
};

class TaskLattice {
 public:
  TaskLattice(std::size_t goal_count, BaseTasks bases);

  const BaseTasks& bases() const { return bases_; }
  std::size_t goal_count() const { return goal_count_; }
  int k() const { return static_cast<int>(bases_.sets.size()); }
  std::uint32_t code(std::size_t goal) const { return codes_[goal]; }
  // Distinct codes, largest first, and the goals of each.
  const std::vector<std::uint32_t>& classes() const { return classes_; }
  const std::vector<GoalSet>& class_goals() const { return class_goals_; }
  bool separates_all_goals() const { return classes_.size() == goal_count_; }
  // log2 of the number of generated tasks (= number of classes).
  std::size_t log2_task_count() const { return classes_.size(); }

  Expressibility express(const GoalSet& desired) const;
  // Every generated task in order of its class mask (bit i = class i), bottom first.
  // Refuses more than 2^max_log2 tasks.
  std::vector<GeneratedTask> enumerate(std::size_t max_log2 = 16) const;
  // Cover relation of the generated lattice: pairs (lower, upper) of enumerate() indices where
  // upper adds exactly one class (the Hasse diagram's edges).
  std::vector<std::pair<std::size_t, std::size_t>> covers(const std::vector<GeneratedTask>& tasks) const;

 private:
  std::size_t goal_count_;
  BaseTasks bases_;
  std::vector<std::uint32_t> codes_;
  std::vector<std::uint32_t> classes_;
  std::vector<GoalSet> class_goals_;
};

// The generators a map offers: its named Boolean tasks when they separate every goal, else the
// Boolean-table ones from the well order of the goals.
struct MapGenerators {
  TaskLattice lattice;
  bool from_map;
};
MapGenerators map_generators(const GridMap& map);

// The goal sets a check covers: every one when |G| <= exhaustive_goals or when `sample` reaches
// 2^|G|, else a seeded sample of `sample` distinct sets plus the bounds and the generators (which
// come first).
std::vector<GoalSet> goal_sets_to_check(const TaskLattice& lattice, std::uint64_t seed, std::size_t sample = 256,
                                        std::size_t exhaustive_goals = 10);

}  // namespace ta
