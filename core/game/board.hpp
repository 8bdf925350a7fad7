#pragma once
// The game's 10 x 10 board (outer walls and an inner wall piece, 58 free cells; thesis 4.4.2) and
// where the player and the six objects stand: the thesis's fixed layout, or a random one.
#include <array>
#include <cstdint>
#include <vector>

#include "problem/grid_map.hpp"
#include "game/objects.hpp"
#include "support/rng.hpp"

namespace ta::game {

inline constexpr int kBoardSize = 10;

bool is_wall(Cell c);
const std::vector<Cell>& free_cells();  // row-major, 58 of them

struct Layout {
  Cell player;
  std::array<Cell, kObjects> objects;  // by object index
  bool operator==(const Layout&) const = default;
};

// Player (3,4); beige square (1,1), blue square (8,1), purple square (6,3), beige circle (1,7),
// blue circle (1,8), purple circle (7,7).
const Layout& fixed_layout();
// The player and the six objects on seven distinct free cells, uniformly.
Layout random_layout(Rng& rng);

// The board as a map in the project's map format, the objects as goals lettered a-f by object
// index: the oracle's grid (row-major goal order; goal_of_object maps between the two orders).
GridMap board_map(const Layout& layout);

}  // namespace ta::game
