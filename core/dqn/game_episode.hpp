#pragma once
// The plain data the game's figures draw from (render/ reads it; nothing here learns or plays).
#include <cstddef>
#include <vector>

#include "problem/grid_map.hpp"
#include "game/sprites.hpp"

namespace ta::dqn {

// One greedy episode: the player's cells from the start (the last where it ended) and, per
// step, the objects still on the board; collected: the object that ended it, or -1.
struct GameEpisode {
  std::vector<Cell> cells;
  std::vector<game::ObjectMask> present;  // per cell above
  int collected = -1;
};

// V̄(p, g) = max_a Q̄(p, g, a) of a relaxed view's table, per cell (row-major, NaN where none).
std::vector<double> relaxed_goal_values(const std::vector<double>& q, std::size_t goal);

}  // namespace ta::dqn
