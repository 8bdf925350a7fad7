#include "draw_game.hpp"

#include <algorithm>
#include <cmath>

namespace ta::render {

void draw_frame(ImDrawList* dl, ImVec2 origin, float pixel, const game::Frame& f) {
  for (int y = 0; y < f.height; ++y)
    for (int x = 0; x < f.width;) {
      int end = x + 1;
      auto same = [&](int a, int b) { return f.at(a, y, 0) == f.at(b, y, 0) && f.at(a, y, 1) == f.at(b, y, 1) && f.at(a, y, 2) == f.at(b, y, 2); };
      while (end < f.width && same(x, end)) ++end;
      const Rgba c{f.at(x, y, 0), f.at(x, y, 1), f.at(x, y, 2), 255};
      dl->AddRectFilled({origin.x + static_cast<float>(x) * pixel, origin.y + static_cast<float>(y) * pixel},
                        {origin.x + static_cast<float>(end) * pixel, origin.y + static_cast<float>(y + 1) * pixel}, c.packed());
      x = end;
    }
}

Figure board_paths_figure(const std::string& title, const game::Frame& board, std::vector<Path> paths) {
  Figure f;
  f.name = "trajectories";
  f.width = 760;
  f.height = 800;
  constexpr int kCells = 10;  // the board's cells: 8.4 of the picture's 84 pixels each
  auto place = [](const Style& st, ImVec2 size) {
    const float side = std::floor(std::min(size.x - st.size(32), size.y - st.size(60)));
    return GridLayout{{std::floor((size.x - side) / 2), st.size(44)}, side / static_cast<float>(kCells), kCells, kCells};
  };
  f.grid = place;
  f.keep_aspect = false;
  f.draw = [=](ImDrawList* dl, const Style& st, ImVec2 size) {
    draw_title(dl, st, size, title);
    const GridLayout g = place(st, size);
    draw_frame(dl, g.origin, g.cell * static_cast<float>(kCells) / static_cast<float>(board.width), board);
    for (const Path& p : paths) draw_trajectory(dl, st, g, p.cells, p.color, p.stopped, p.head);
  };
  return f;
}

}  // namespace ta::render
