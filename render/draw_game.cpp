#include "draw_game.hpp"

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

}  // namespace ta::render
