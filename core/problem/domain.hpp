#pragma once
// The gridworld dynamics shared by every task of a map (thesis Assumption 3.3.1): states are the
// free cells in row-major order, actions UP RIGHT DOWN LEFT STAY, walls block, STAY on a goal ends
// the episode. With slip p a move is replaced by one of the other three moves (p/3 each).
#include <array>
#include <cstddef>
#include <vector>

#include "problem/grid_map.hpp"

namespace ta {

// The slip probabilities accepted everywhere (CLI, app, maps): [0, kMaxSlip]. At 1 no move could
// be chosen at all; 0.99 still lets every goal be reached.
inline constexpr double kMaxSlip = 0.99;
// "" for an accepted slip probability, else why not (NaN included).
std::string slip_problem(double slip);

enum Action : int { kUp = 0, kRight = 1, kDown = 2, kLeft = 3, kStay = 4 };
inline constexpr std::size_t kActions = 5;
const char* action_name(int action);

class GridDomain {
 public:
  explicit GridDomain(GridMap map, double slip = 0.0);  // throws std::invalid_argument for slip_problem

  const GridMap& map() const { return map_; }
  double slip() const { return slip_; }
  std::size_t state_count() const { return cells_.size(); }
  std::size_t goal_count() const { return goal_states_.size(); }

  Cell cell_of(std::size_t state) const { return cells_[state]; }
  // State index of a cell, or -1 for walls and cells outside the grid.
  int state_at(Cell cell) const;
  // The free cell nearest a cell (Manhattan distance, first in row-major order on ties).
  std::size_t nearest_state(Cell cell) const;
  // One start near each corner of the map, without repeats: the default starts of trajectory views.
  std::vector<std::size_t> corner_starts() const;
  std::size_t goal_state(std::size_t goal) const { return goal_states_[goal]; }
  // Goal index of a state, or -1 when the state is not a goal.
  int goal_of(std::size_t state) const { return goal_of_state_[state]; }
  bool is_terminal(std::size_t state, int action) const { return action == kStay && goal_of_state_[state] >= 0; }

  // Where the intended action leads, ignoring slip (STAY and blocked moves stay in place).
  std::size_t move(std::size_t state, int action) const { return next_[state * kActions + static_cast<std::size_t>(action)]; }

  // Shortest number of moves from a state to a goal (moves are symmetric), or -1 when out of reach.
  int distance_to_goal(std::size_t from, std::size_t goal) const { return goal_dist_[goal * cells_.size() + from]; }
  // The true diameter: the longest shortest path between two mutually reachable states.
  int diameter() const { return diameter_; }

 private:
  GridMap map_;
  double slip_;
  std::vector<Cell> cells_;
  std::vector<int> state_of_cell_;
  std::vector<std::size_t> goal_states_;
  std::vector<int> goal_of_state_;
  std::vector<std::size_t> next_;
  std::vector<int> goal_dist_;  // |G| x |S|: no all-pairs table (a 198 x 198 room's needed 6 GB)
  int diameter_ = 0;
};

}  // namespace ta
