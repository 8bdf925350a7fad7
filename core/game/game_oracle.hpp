#pragma once
// Ground truth for the game. dsp and discounted on the fixed layout are a grid map whose six
// goals are the objects, PICKUP playing STAY (PICKUP on an object ends the episode; elsewhere it
// is a step in place): the exact solver gives every task's EVF and optimal values. relaxed is
// solved per layout by shortest paths (other objects are collected on the way at no cost).
#include <memory>
#include <vector>

#include "problem/domain.hpp"
#include "evf/evf.hpp"
#include "game/game_env.hpp"
#include "problem/task_family.hpp"

namespace ta::game {

// A setting's rewards as the grid solver's spec (dsp and relaxed: r̄_MIN from the board's
// diameter; discounted: γ = 0.9, goal rewards 2 / 0).
RewardSpec reward_spec_of(Setting s);

class GameOracle {
 public:
  explicit GameOracle(Setting setting);  // dsp or discounted
  // The same board under other rewards (a learner's γ and wrong-goal reward): the exact values
  // a network trained with them should reach.
  GameOracle(Setting setting, const RewardSpec& rewards);
  GameOracle(const GameOracle&) = delete;
  GameOracle& operator=(const GameOracle&) = delete;

  Setting setting() const { return setting_; }
  const GridDomain& domain() const { return domain_; }
  const TaskFamily& family() const { return *family_; }
  std::size_t state_of(Cell player) const;  // the grid state of a player cell
  // The grid's goal index of an object (the grid orders goals row-major).
  std::size_t goal_of_object(std::size_t object) const { return goal_of_object_[object]; }

  // The exact EVF of a task with its goals in object order: Q̄(s, o, a), a in the game's actions.
  Evf evf(const GoalSet& desired) const;
  // V*(s) of the task from every grid state (the optimal return from that start).
  std::vector<double> optimal_values(const GoalSet& desired) const;
  // The task in the grid's goal order.
  Task grid_task(const GoalSet& desired) const;
  // Objects as the grid's goals, and an EVF with goals in object order in the grid's order.
  GoalSet grid_goals(const GoalSet& objects) const;
  Evf in_grid_order(const Evf& object_order) const;

 private:
  Setting setting_;
  GridDomain domain_;
  std::unique_ptr<TaskFamily> family_;
  std::vector<std::size_t> goal_of_object_;
};

// The relaxed game's optimal return for a layout: the shortest path to the nearest desired
// object (r_U on arrival, the step reward before), or nullopt when none is reachable within
// the step limit.
std::optional<double> relaxed_optimal_return(const Layout& layout, const GoalSet& desired, int step_limit = 50);
// The relaxed game's exact EVF on one layout under `values` (its step reward, γ and r̄_MIN; the goal
// rewards r_U): Q̄(p, g, a) at index (p * 6 + g) * 4 + a for every board cell p (row-major,
// kBoardSize² of them) as the player's, with the other objects where `layout` has them. Entering a
// present desired object ends the episode (r_U at g, r̄_MIN elsewhere); undesired ones are
// collected at a step's cost. Cells that are walls or hold a present desired object are NaN; with
// γ = 1 a cell from which no object can be reached is -inf.
std::vector<double> relaxed_evf(const Layout& layout, const ObjectMask& present, const GoalSet& desired, const RewardSpec& values);

// Moves from a cell to every cell of the board (BFS; -1 for walls and unreachable cells).
std::vector<int> board_distances(Cell from);

}  // namespace ta::game
