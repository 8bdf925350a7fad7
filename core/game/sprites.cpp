#include "sprites.hpp"

#include <cmath>
#include <stdexcept>

namespace ta::game {
namespace {

struct Rgb {
  float r, g, b;
};

const Rgb kFloor{24, 24, 28}, kWall{120, 120, 128}, kPlayer{250, 250, 250};
const Rgb kColours[] = {{150, 70, 200}, {230, 205, 150}, {40, 110, 235}};  // purple, beige, blue

Rgb colour_rgb(std::size_t object) { return kColours[static_cast<int>(colour_of(object))]; }

// Whether (u, v) in [0, 1)^2 of a cell lies on the object's shape: a square with a margin, a disc.
bool on_shape(Shape s, float u, float v) {
  if (s == Shape::Square) return u > 0.16f && u < 0.84f && v > 0.16f && v < 0.84f;
  const float du = u - 0.5f, dv = v - 0.5f;
  return du * du + dv * dv < 0.38f * 0.38f;
}

// The player: a diamond, drawn over whatever is under it.
bool on_player(float u, float v) { return std::abs(u - 0.5f) + std::abs(v - 0.5f) < 0.3f; }

template <class Colour>
Frame draw(int size, Colour colour_at) {
  if (size < 10 || size > 1024) throw std::invalid_argument("game images are 10 to 1024 pixels wide");
  Frame f{size, size, std::vector<std::uint8_t>(static_cast<std::size_t>(size) * static_cast<std::size_t>(size) * 3)};
  constexpr int kSamples = 3;
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      Rgb sum{0, 0, 0};
      for (int sy = 0; sy < kSamples; ++sy)
        for (int sx = 0; sx < kSamples; ++sx) {
          // the sample's position in [0, 1)^2 of the whole image
          const float px = (static_cast<float>(x) + (static_cast<float>(sx) + 0.5f) / kSamples) / static_cast<float>(size);
          const float py = (static_cast<float>(y) + (static_cast<float>(sy) + 0.5f) / kSamples) / static_cast<float>(size);
          const Rgb c = colour_at(px, py);
          sum = {sum.r + c.r, sum.g + c.g, sum.b + c.b};
        }
      std::uint8_t* out = &f.rgb[(static_cast<std::size_t>(y) * static_cast<std::size_t>(size) + static_cast<std::size_t>(x)) * 3];
      const float n = kSamples * kSamples;
      out[0] = static_cast<std::uint8_t>(std::lround(sum.r / n));
      out[1] = static_cast<std::uint8_t>(std::lround(sum.g / n));
      out[2] = static_cast<std::uint8_t>(std::lround(sum.b / n));
    }
  return f;
}

}  // namespace

Frame render_board(const Layout& layout, const ObjectMask& present, int size) {
  return draw(size, [&](float px, float py) {
    const Cell c{static_cast<int>(py * kBoardSize), static_cast<int>(px * kBoardSize)};
    const float u = px * kBoardSize - static_cast<float>(c.col), v = py * kBoardSize - static_cast<float>(c.row);
    if (is_wall(c)) return kWall;
    if (c == layout.player && on_player(u, v)) return kPlayer;
    for (std::size_t o = 0; o < kObjects; ++o)
      if (present[o] && layout.objects[o] == c && on_shape(shape_of(o), u, v)) return colour_rgb(o);
    return kFloor;
  });
}

Frame render_goal(std::size_t object, int size) {
  return draw(size, [&](float px, float py) { return on_shape(shape_of(object), px, py) ? colour_rgb(object) : kFloor; });
}

FrameCache::FrameCache(int size) : size_(size), boards_(static_cast<std::size_t>(kBoardSize * kBoardSize)) {
  ObjectMask all;
  all.fill(true);
  for (const Cell c : free_cells()) {
    Layout l = fixed_layout();
    l.player = c;
    boards_[static_cast<std::size_t>(c.row * kBoardSize + c.col)] = render_board(l, all, size);
  }
  for (std::size_t o = 0; o < kObjects; ++o) goals_[o] = render_goal(o, size);
}

const Frame& FrameCache::board(Cell player) const {
  if (is_wall(player)) throw std::out_of_range("the player stands on a free cell");
  return boards_[static_cast<std::size_t>(player.row * kBoardSize + player.col)];
}

}  // namespace ta::game
