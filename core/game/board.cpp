#include "game/board.hpp"

#include <algorithm>

namespace ta::game {
namespace {

const char* const kBoard[kBoardSize] = {
    "##########", "#        #", "#        #", "#    #   #", "#   ##   #", "#  ##    #", "#   #    #", "#        #", "#        #", "##########",
};

}  // namespace

bool is_wall(Cell c) {
  if (c.row < 0 || c.col < 0 || c.row >= kBoardSize || c.col >= kBoardSize) return true;
  return kBoard[c.row][c.col] == '#';
}

const std::vector<Cell>& free_cells() {
  static const std::vector<Cell> cells = [] {
    std::vector<Cell> out;
    for (int r = 0; r < kBoardSize; ++r)
      for (int c = 0; c < kBoardSize; ++c)
        if (!is_wall({r, c})) out.push_back({r, c});
    return out;
  }();
  return cells;
}

const Layout& fixed_layout() {
  // object order: purple-square, purple-circle, beige-square, beige-circle, blue-square, blue-circle
  static const Layout l{{3, 4}, {Cell{6, 3}, Cell{7, 7}, Cell{1, 1}, Cell{1, 7}, Cell{8, 1}, Cell{1, 8}}};
  return l;
}

Layout random_layout(Rng& rng) {
  std::vector<Cell> cells = free_cells();
  // a partial Fisher-Yates shuffle: the first seven cells are a uniform draw without repeats
  for (std::size_t i = 0; i < kObjects + 1; ++i) std::swap(cells[i], cells[i + static_cast<std::size_t>(rng.below(cells.size() - i))]);
  Layout l;
  l.player = cells[0];
  for (std::size_t o = 0; o < kObjects; ++o) l.objects[o] = cells[o + 1];
  return l;
}

GridMap board_map(const Layout& layout) {
  std::string text = "name object-game\n";
  for (int r = 0; r < kBoardSize; ++r) {
    std::string row = kBoard[r];
    std::replace(row.begin(), row.end(), ' ', '.');
    for (std::size_t o = 0; o < kObjects; ++o)
      if (layout.objects[o].row == r) row[static_cast<std::size_t>(layout.objects[o].col)] = static_cast<char>('a' + o);
    text += row + "\n";
  }
  return parse_map(text, "object-game");
}

}  // namespace ta::game
