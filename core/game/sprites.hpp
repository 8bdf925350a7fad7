#pragma once
// The game's pictures, drawn by the project (flat sprites of its own): the board with walls,
// floor, the objects left and the player, and each object's goal image (the object filling the
// screen, which is also the terminal observation after collecting it). RGB bytes, row-major.
#include <array>
#include <cstdint>
#include <vector>

#include "game/board.hpp"

namespace ta::game {

struct Frame {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  // height * width * 3
  std::uint8_t at(int x, int y, int channel) const { return rgb[(static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) * 3 + static_cast<std::size_t>(channel)]; }
  bool operator==(const Frame&) const = default;
};

using ObjectMask = std::array<bool, kObjects>;  // which objects are still on the board

// size x size pixels (84 in the thesis); each pixel is the mean of 3 x 3 samples.
Frame render_board(const Layout& layout, const ObjectMask& present, int size);
Frame render_goal(std::size_t object, int size);

// Draws any layout's board as render_board does, bit for bit, in a few microseconds: a pixel is
// the mean of 3 x 3 samples and a sample's colour depends only on its cell's content, so a board
// is the empty board's sample sums plus, for each occupied cell, its content's sums less the
// floor's on the pixels the cell touches (exact: the sums are whole numbers).
class BoardPainter {
 public:
  explicit BoardPainter(int size);
  int size() const { return size_; }
  // The board as CHW floats in [0, 1] (byte / 255, as chw_of(render_board(...))), or as
  // render_board's frame.
  void paint(const Layout& layout, const ObjectMask& present, float* chw) const;
  void paint(const Layout& layout, const ObjectMask& present, Frame& frame) const;

 private:
  struct Patch {
    int pixel;
    std::array<float, 3> sum;
  };
  // write(pixel, channel, byte) for every pixel the layout's contents change from the empty board
  template <class Write>
  void paint_changes(const Layout& layout, const ObjectMask& present, Write write) const;
  int size_;
  std::vector<std::array<float, 3>> empty_;       // per pixel: walls and floor
  std::vector<std::vector<std::vector<Patch>>> patches_;  // per cell, per content
  std::vector<float> empty_chw_;                  // the empty board, painted
  std::vector<std::uint8_t> empty_rgb_;
};

// The fixed layout's observations, one per free cell of the player, and the six goal images,
// each drawn once.
class FrameCache {
 public:
  explicit FrameCache(int size);
  int size() const { return size_; }
  const Frame& board(Cell player) const;
  const Frame& goal(std::size_t object) const { return goals_[object]; }

 private:
  int size_;
  std::vector<Frame> boards_;  // by the player's cell, row-major over the whole board
  std::array<Frame, kObjects> goals_;
};

}  // namespace ta::game
