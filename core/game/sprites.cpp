#include "game/sprites.hpp"

#include <algorithm>
#include <cmath>
#include <utility>
#include <stdexcept>

namespace ta::game {
namespace {

struct Rgb {
  float r, g, b;
};

const Rgb kFloor{24, 24, 28}, kWall{120, 120, 128}, kPlayer{250, 250, 250};
const Rgb kColours[] = {{150, 70, 200}, {230, 205, 150}, {40, 110, 235}};  // purple, beige, blue

Rgb colour_rgb(std::size_t object) { return kColours[static_cast<int>(colour_of(object))]; }

// Whether (u, v) in [0, 1)^2 of a cell lies on the object's shape: a square of side 0.8, a disc of
// radius 0.3. The square covers 0.64 of its cell and the disc 0.28: on the strided network's 42 x 42
// pictures (4.2 pixels a cell) the two blur into blobs that still differ in mass; with equal areas
// (side 0.68, radius 0.38) Square learned to 59% of starts where Blue reached all.
bool on_shape(Shape s, float u, float v) {
  if (s == Shape::Square) return u > 0.1f && u < 0.9f && v > 0.1f && v < 0.9f;
  const float du = u - 0.5f, dv = v - 0.5f;
  return du * du + dv * dv < 0.3f * 0.3f;
}

// The player: a diamond, drawn over whatever is under it.
bool on_player(float u, float v) { return std::abs(u - 0.5f) + std::abs(v - 0.5f) < 0.3f; }

// Where sample (sx, sy) of pixel (x, y) falls, in [0, 1)^2 of the whole image.
constexpr int kSamples = 3;

std::pair<float, float> sample_position(int size, int x, int y, int sx, int sy) {
  return {(static_cast<float>(x) + (static_cast<float>(sx) + 0.5f) / kSamples) / static_cast<float>(size),
          (static_cast<float>(y) + (static_cast<float>(sy) + 0.5f) / kSamples) / static_cast<float>(size)};
}

std::uint8_t byte_of(float sum) { return static_cast<std::uint8_t>(std::lround(sum / static_cast<float>(kSamples * kSamples))); }

template <class Colour>
Frame draw(int size, Colour colour_at) {
  if (size < 10 || size > 1024) throw std::invalid_argument("game images are 10 to 1024 pixels wide");
  Frame f{size, size, std::vector<std::uint8_t>(static_cast<std::size_t>(size) * static_cast<std::size_t>(size) * 3)};
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      Rgb sum{0, 0, 0};
      for (int sy = 0; sy < kSamples; ++sy)
        for (int sx = 0; sx < kSamples; ++sx) {
          const auto [px, py] = sample_position(size, x, y, sx, sy);
          const Rgb c = colour_at(px, py);
          sum = {sum.r + c.r, sum.g + c.g, sum.b + c.b};
        }
      std::uint8_t* out = &f.rgb[(static_cast<std::size_t>(y) * static_cast<std::size_t>(size) + static_cast<std::size_t>(x)) * 3];
      out[0] = byte_of(sum.r);
      out[1] = byte_of(sum.g);
      out[2] = byte_of(sum.b);
    }
  return f;
}

// A board sample's cell and its position (u, v) in the cell.
struct CellSample {
  Cell cell;
  float u, v;
};
CellSample cell_sample(float px, float py) {
  const Cell c{static_cast<int>(py * kBoardSize), static_cast<int>(px * kBoardSize)};
  return {c, px * kBoardSize - static_cast<float>(c.col), py * kBoardSize - static_cast<float>(c.row)};
}

// The colour of a free cell's sample: the player (drawn over anything), else the object, else floor.
Rgb content_colour(bool player, int object, float u, float v) {
  if (player && on_player(u, v)) return kPlayer;
  if (object >= 0 && on_shape(shape_of(static_cast<std::size_t>(object)), u, v)) return colour_rgb(static_cast<std::size_t>(object));
  return kFloor;
}

}  // namespace

Frame render_board(const Layout& layout, const ObjectMask& present, int size) {
  return draw(size, [&](float px, float py) {
    const CellSample s = cell_sample(px, py);
    if (is_wall(s.cell)) return kWall;
    int object = -1;
    for (std::size_t o = 0; o < kObjects; ++o)
      if (present[o] && layout.objects[o] == s.cell) object = static_cast<int>(o);
    return content_colour(s.cell == layout.player, object, s.u, s.v);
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

namespace ta::game {

namespace {

// The contents of a free cell: 0 floor, 1-6 object k - 1, 7 the player, 8-13 the player on object k - 8.
constexpr int kContents = 14;
int kind_object(int k) { return k >= 1 && k <= 6 ? k - 1 : k >= 8 ? k - 8 : -1; }
std::array<float, 3> add(std::array<float, 3> a, const Rgb& c) { return {a[0] + c.r, a[1] + c.g, a[2] + c.b}; }
std::array<float, 3> add(std::array<float, 3> a, const std::array<float, 3>& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
std::array<float, 3> minus(std::array<float, 3> a, const std::array<float, 3>& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }

}  // namespace

BoardPainter::BoardPainter(int size) : size_(size), empty_(static_cast<std::size_t>(size) * static_cast<std::size_t>(size)),
                                       patches_(static_cast<std::size_t>(kBoardSize * kBoardSize)) {
  if (size < 10 || size > 1024) throw std::invalid_argument("game images are 10 to 1024 pixels wide");
  for (auto& kinds : patches_) kinds.resize(static_cast<std::size_t>(kContents));
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const int pixel = y * size + x;
      // per cell this pixel's samples fall in: the sums of every content's colours
      std::vector<std::pair<int, std::array<std::array<float, 3>, kContents>>> touched;
      for (int sy = 0; sy < kSamples; ++sy)
        for (int sx = 0; sx < kSamples; ++sx) {
          const auto [px, py] = sample_position(size, x, y, sx, sy);
          const CellSample s = cell_sample(px, py);
          if (is_wall(s.cell)) {
            empty_[static_cast<std::size_t>(pixel)] = add(empty_[static_cast<std::size_t>(pixel)], kWall);
            continue;
          }
          const int cell = s.cell.row * kBoardSize + s.cell.col;
          auto it = std::find_if(touched.begin(), touched.end(), [&](const auto& t) { return t.first == cell; });
          if (it == touched.end()) {
            touched.push_back({cell, {}});
            it = touched.end() - 1;
          }
          for (int k = 0; k < kContents; ++k) {
            const Rgb c = content_colour(k >= 7, kind_object(k), s.u, s.v);
            it->second[static_cast<std::size_t>(k)] = add(it->second[static_cast<std::size_t>(k)], c);
          }
        }
      for (auto& [cell, sums] : touched) {
        empty_[static_cast<std::size_t>(pixel)] = add(empty_[static_cast<std::size_t>(pixel)], sums[0]);
        for (int k = 1; k < kContents; ++k)
          patches_[static_cast<std::size_t>(cell)][static_cast<std::size_t>(k)].push_back({pixel, minus(sums[static_cast<std::size_t>(k)], sums[0])});
      }
    }
  const std::size_t plane = empty_.size();
  empty_chw_.resize(3 * plane);
  empty_rgb_.resize(3 * plane);
  for (std::size_t i = 0; i < plane; ++i)
    for (std::size_t ch = 0; ch < 3; ++ch) {
      const std::uint8_t byte = byte_of(empty_[i][ch]);
      empty_chw_[ch * plane + i] = static_cast<float>(byte) / 255.0f;
      empty_rgb_[i * 3 + ch] = byte;
    }
}

template <class Write>
void BoardPainter::paint_changes(const Layout& layout, const ObjectMask& present, Write write) const {
  // at most one content a cell: the objects not under the player, then the player (on its object)
  std::array<const std::vector<Patch>*, kObjects + 1> placed{};
  std::size_t count = 0;
  auto place = [&](Cell c, int kind) { placed[count++] = &patches_[static_cast<std::size_t>(c.row * kBoardSize + c.col)][static_cast<std::size_t>(kind)]; };
  int under_player = -1;
  for (std::size_t o = 0; o < kObjects; ++o) {
    if (!present[o]) continue;
    if (layout.objects[o] == layout.player) under_player = static_cast<int>(o);
    else place(layout.objects[o], 1 + static_cast<int>(o));
  }
  place(layout.player, under_player < 0 ? 7 : 8 + under_player);
  // a pixel on a cell border can take samples from two placed cells: its sum is the empty
  // board's plus each of theirs (whole numbers, so the order of the additions is immaterial);
  // only the changed pixels' entries of the scratch sums are set, then added to, then read
  thread_local std::vector<std::array<float, 3>> sums;
  sums.resize(std::max(sums.size(), empty_.size()));
  for (std::size_t k = 0; k < count; ++k)
    for (const Patch& p : *placed[k]) sums[static_cast<std::size_t>(p.pixel)] = empty_[static_cast<std::size_t>(p.pixel)];
  for (std::size_t k = 0; k < count; ++k)
    for (const Patch& p : *placed[k]) sums[static_cast<std::size_t>(p.pixel)] = add(sums[static_cast<std::size_t>(p.pixel)], p.sum);
  for (std::size_t k = 0; k < count; ++k)
    for (const Patch& p : *placed[k])
      for (std::size_t ch = 0; ch < 3; ++ch) write(static_cast<std::size_t>(p.pixel), ch, byte_of(sums[static_cast<std::size_t>(p.pixel)][ch]));
}

void BoardPainter::paint(const Layout& layout, const ObjectMask& present, float* chw) const {
  // the empty board's pixels, then only those the placed contents change (a board of 40 x 40
  // pixels changes about 150 of its 1,600)
  std::copy(empty_chw_.begin(), empty_chw_.end(), chw);
  const std::size_t plane = empty_.size();
  paint_changes(layout, present, [&](std::size_t pixel, std::size_t ch, std::uint8_t byte) { chw[ch * plane + pixel] = static_cast<float>(byte) / 255.0f; });
}

void BoardPainter::paint(const Layout& layout, const ObjectMask& present, Frame& frame) const {
  frame.width = frame.height = size_;
  frame.rgb = empty_rgb_;
  paint_changes(layout, present, [&](std::size_t pixel, std::size_t ch, std::uint8_t byte) { frame.rgb[pixel * 3 + ch] = byte; });
}

}  // namespace ta::game
