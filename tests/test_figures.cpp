// Figures render headless through OSMesa; pixels are checked against the data they show.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>

#include <bitset>
#include <fstream>
#include <map>
#include <set>

#include "evf/exact_solver.hpp"
#include "gif.hpp"
#include "evf/rollouts.hpp"
#include "view_figures.hpp"
#include "draw_game.hpp"
#include "game_task_grids.hpp"
#include "io/network_set_file.hpp"
#include "game/sprites.hpp"
#include "canonical.hpp"
#include "algebra/task_lattice.hpp"
#include "figure_data.hpp"
#include "problem/map_catalog.hpp"
#include "offscreen.hpp"

using namespace ta;
using namespace ta::render;

namespace {

OffscreenRenderer& renderer() {
  static OffscreenRenderer r(asset_dir() + "/fonts/DejaVuSans.ttf", 1.0f);
  return r;
}

std::size_t distinct_colours(const Image& img) {
  std::set<std::uint32_t> c;
  for (int y = 0; y < img.height; y += 3)
    for (int x = 0; x < img.width; x += 3) c.insert(img.at(x, y).packed());
  return c.size();
}

}  // namespace

TEST_CASE("every canonical figure renders to a PNG of its size that is not blank") {
  for (const auto& c : figures::canonical_figures()) {
    const Figure f = c.build();
    CAPTURE(f.name);
    const Image img = renderer().render(f.width, f.height, f.draw);
    const Image back = decode_png(encode_png(img));
    CHECK(back.width == f.width);
    CHECK(back.height == f.height);
    CHECK(back.rgba == img.rgba);
    CHECK(distinct_colours(img) > 20);
    CHECK_FALSE(f.caption.empty());
  }
}

TEST_CASE("the figure catalogue (docs/figures.md) and the figures built are the same names") {
  // the catalogue's table: | thesis figure | `name`, `name` | what it shows |; its second column's
  // `quoted` names (read by hand: GCC 12 warns falsely inside <regex> under the sanitizers)
  std::ifstream in(asset_dir() + "/../docs/figures.md");
  REQUIRE(in);
  std::set<std::string> listed, built;
  for (std::string line; std::getline(in, line);) {
    if (!line.starts_with("| ")) continue;
    const std::size_t first = line.find(" | "), second = first == std::string::npos ? first : line.find(" | ", first + 3);
    if (second == std::string::npos) continue;
    const std::string cell = line.substr(first + 3, second - first - 3);
    for (std::size_t open = cell.find('`'); open != std::string::npos; open = cell.find('`', open)) {
      const std::size_t close = cell.find('`', open + 1);
      if (close == std::string::npos) break;
      listed.insert(cell.substr(open + 1, close - open - 1));
      open = close + 1;
    }
  }
  for (const auto& c : figures::canonical_figures()) built.insert(c.name);
  CHECK(listed.size() >= 30);
  CHECK(listed == built);
}

TEST_CASE("evf-dsp: each goal cell shows the colour map's colour for its exact value") {
  const GridDomain d(load_shipped_map("four-rooms"));
  const TaskFamily family(d, RewardSpec::dsp(d.diameter()));
  GoalSet left(4);
  left.insert(0);
  left.insert(2);
  const Evf evf = solve_evf(family, boolean_task(left, family.spec()));
  const EvfGridData data = evf_grid(d, evf);
  std::vector<const CellGrid*> grids;
  for (const auto& p : data.panels) grids.push_back(&p.values);
  const Scale scale = scale_of(grids, ColorMap::Viridis, family.spec().rbar_min);
  const ImVec2 lo{10, 10}, hi{610, 610};
  const Image img = renderer().render(620, 620, [&](ImDrawList* dl, const Style& st, ImVec2) { draw_evf_grid(dl, st, lo, hi, data, scale); });
  const auto layouts = layout_evf_grid(renderer().style(), lo, hi, data);
  const auto v = evf.goal_values();
  int checked = 0;
  for (std::size_t p = 0; p < data.panels.size(); ++p)
    for (std::size_t g = 0; g < 4; ++g) {
      const Cell c = d.map().goals[g];
      const ImVec2 m = layouts[p].cell_centre(c.row, c.col);
      const double value = v[static_cast<std::size_t>(d.state_at(c)) * 4 + p];
      CAPTURE(p);
      CAPTURE(g);
      CHECK(img.at(static_cast<int>(m.x), static_cast<int>(m.y)) == scale.color(value));
      ++checked;
    }
  CHECK(checked == 16);
  // and a wall is drawn in the wall colour
  const ImVec2 wall = layouts[0].cell_centre(0, 0);
  CHECK(img.at(static_cast<int>(wall.x), static_cast<int>(wall.y)) == kWall);
}

TEST_CASE("policy arrows and STAY dots are where the policy says") {
  const GridDomain d(load_shipped_map("four-rooms"));
  const TaskFamily family(d, RewardSpec::dsp(d.diameter()));
  GoalSet a(4);
  a.insert(0);
  const PolicyData p = policy_of(d, solve_evf(family, boolean_task(a, family.spec())));
  const Scale scale = scale_of({&p.values}, ColorMap::Viridis);
  const Image img = renderer().render(540, 540, [&](ImDrawList* dl, const Style& st, ImVec2) {
    const GridLayout g = layout_grid({10, 10}, {530, 530}, p.values.rows, p.values.cols);
    draw_grid(dl, st, g, p.values, scale, false);
    draw_policy(dl, st, g, p.action);
  });
  const GridLayout g = layout_grid({10, 10}, {530, 530}, p.values.rows, p.values.cols);
  int arrows = 0;
  for (int r = 0; r < p.values.rows; ++r)
    for (int c = 0; c < p.values.cols; ++c) {
      const int act = p.action[static_cast<std::size_t>(r * p.values.cols + c)];
      if (act < 0) continue;
      const ImVec2 m = g.cell_centre(r, c);
      const float dx[] = {0, 1, 0, -1, 0}, dy[] = {-1, 0, 1, 0, 0};
      // ink just short of the arrow's tip (or at the dot), the cell's own colour on the far side
      const Rgba near = img.at(static_cast<int>(m.x + dx[act] * g.cell * 0.2f), static_cast<int>(m.y + dy[act] * g.cell * 0.2f));
      CHECK(near == kInk);
      if (act != kStay) {
        const Rgba far = img.at(static_cast<int>(m.x - dy[act] * g.cell * 0.3f), static_cast<int>(m.y + dx[act] * g.cell * 0.3f));
        CHECK(far == scale.color(p.values.at(r, c)));
      }
      ++arrows;
    }
  CHECK(arrows == 104);
  const Cell goal = d.map().goals[0];
  CHECK(p.action[static_cast<std::size_t>(goal.row * p.values.cols + goal.col)] == kStay);
}

TEST_CASE("on lettered goals the policy mark keeps clear of the letter") {
  const GridDomain d(load_shipped_map("four-rooms"));
  const TaskFamily family(d, RewardSpec::dsp(d.diameter()));
  GoalSet a(4);
  a.insert(0);
  a.insert(2);
  const PolicyData p = policy_of(d, solve_evf(family, boolean_task(a, family.spec())));
  const Scale scale = scale_of({&p.values}, ColorMap::Viridis);
  const GridLayout g = layout_grid({10, 10}, {530, 530}, p.values.rows, p.values.cols);
  const auto draw = [&](bool policy) {
    return renderer().render(540, 540, [&](ImDrawList* dl, const Style& st, ImVec2) {
      draw_grid(dl, st, g, p.values, scale, true);
      if (policy) draw_policy(dl, st, g, p.action, p.values);
    });
  };
  const Image letters = draw(false), both = draw(true);
  for (const Cell c : d.map().goals) {
    CAPTURE(c.row);
    CAPTURE(c.col);
    const ImVec2 o = g.cell_min(c.row, c.col);
    // the letter's box (the middle of the cell, where the STAY dot used to go) is untouched...
    int differ = 0, ink = 0;
    for (int y = static_cast<int>(o.y + g.cell * 0.15f); y < static_cast<int>(o.y + g.cell * 0.75f); ++y)
      for (int x = static_cast<int>(o.x + g.cell * 0.25f); x < static_cast<int>(o.x + g.cell * 0.7f); ++x) {
        differ += !(letters.at(x, y) == both.at(x, y));
        ink += !(letters.at(x, y) == letters.at(static_cast<int>(o.x + g.cell * 0.5f), static_cast<int>(o.y + g.cell * 0.9f)));
      }
    CHECK(differ == 0);
    CHECK(ink > 10);  // there is a letter there to keep clear of
    // ...and the mark is still drawn, in the corner
    const Image& img = both;
    int corner = 0;
    for (int y = static_cast<int>(o.y + g.cell * 0.76f); y < static_cast<int>(o.y + g.cell * 0.92f); ++y)
      for (int x = static_cast<int>(o.x + g.cell * 0.72f); x < static_cast<int>(o.x + g.cell * 0.88f); ++x) corner += img.at(x, y) == kInk;
    CHECK(corner > 3);
  }
}

TEST_CASE("colour bar: labels stand clear of the ticks, and a flat range has one label") {
  const auto ink_in = [](const Image& img, int x0, int x1, int y0, int y1) {
    int n = 0;
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) n += img.at(x, y).r < 128;
    return n;
  };
  Scale s;
  s.lo = -2;
  s.hi = 2;
  const ImVec2 lo{10, 10}, hi{110, 310};
  const Image ranged = renderer().render(120, 320, [&](ImDrawList* dl, const Style& st, ImVec2) { draw_colorbar(dl, st, lo, hi, s, "v"); });
  s.lo = s.hi = 2;
  const Image flat = renderer().render(120, 320, [&](ImDrawList* dl, const Style& st, ImVec2) { draw_colorbar(dl, st, lo, hi, s, "v"); });
  // between the end of the tick marks (bar 16 + tick 5) and the labels (5 further): no ink
  CHECK(ink_in(ranged, 10 + 16 + 5 + 1, 10 + 16 + 5 + 4, 30, 300) == 0);
  // five labels on a range, one on a flat one: the top and bottom label rows are empty then
  CHECK(ink_in(ranged, 32, 110, 24, 44) > 10);
  CHECK(ink_in(flat, 32, 110, 24, 44) == 0);
  CHECK(ink_in(flat, 32, 110, 280, 305) == 0);
  CHECK(ink_in(flat, 32, 110, 150, 180) > 10);
}

TEST_CASE("colour maps: ends and middle") {
  CHECK(sample(ColorMap::Viridis, 0.0) == Rgba{68, 1, 84, 255});
  CHECK(sample(ColorMap::Viridis, 1.0) == Rgba{253, 231, 37, 255});
  CHECK(sample(ColorMap::Diverging, 0.5) == Rgba{247, 247, 247, 255});
  CHECK(sample(ColorMap::YlOrRd, 2.0) == Rgba{128, 0, 38, 255});
  Scale s;
  s.lo = 0;
  s.hi = 2;
  s.has_clip = true;
  s.clip = -42;
  CHECK(s.color(-42) == kClipped);
  CHECK(s.color(1.0) == sample(ColorMap::Viridis, 0.5));
}

TEST_CASE("the trajectories animation: one GIF frame per state of the longest path, the first the paths' starts") {
  const GridDomain d(load_shipped_map("four-rooms"));
  const TaskFamily family(d, RewardSpec::dsp(d.diameter()));
  GoalSet ad(4);
  ad.insert(0);
  ad.insert(3);
  const Task task = boolean_task(ad, family.spec());
  const Evf evf = solve_evf(family, task);
  const PolicyData p = policy_of(d, evf);
  const Scale scale = scale_of({&p.values}, ColorMap::Viridis);
  std::vector<Path> paths;
  std::size_t longest = 0;
  for (std::size_t s : d.corner_starts()) {
    const Trajectory t = rollout(family, task, evf.greedy_policy(), s, 400);
    Path path{{}, t.terminated, path_color(paths.size())};
    for (std::size_t x : t.states) path.cells.push_back(d.cell_of(x));
    longest = std::max(longest, path.cells.size());
    paths.push_back(std::move(path));
  }
  REQUIRE(longest > 5);
  const std::vector<Figure> frames = trajectory_frames(p, paths, "a ∨ d", scale);
  CHECK(frames.size() == longest);
  std::vector<Image> images;
  for (const Figure& f : frames) images.push_back(renderer().render(f.width, f.height, f.draw));
  const std::vector<Image> decoded = decode_gif(encode_gif(images, 20));
  REQUIRE(decoded.size() == longest);
  // the first frame is the view with every path at its start: against the picture drawn
  // directly, only the quantisation to 256 colours differs, and little
  const Image& first = images.front();
  const GridLayout g = frames[0].grid(renderer().style(), {static_cast<float>(frames[0].width), static_cast<float>(frames[0].height)});
  std::size_t close = 0, total = 0;
  for (int y = 0; y < first.height; ++y)
    for (int x = 0; x < first.width; ++x) {
      const Rgba a = first.at(x, y), b = decoded[0].at(x, y);
      close += std::abs(a.r - b.r) <= 12 && std::abs(a.g - b.g) <= 12 && std::abs(a.b - b.b) <= 12;
      ++total;
    }
  CHECK(static_cast<double>(close) / static_cast<double>(total) >= 0.99);
  // halfway along a later step of each path (away from the line's ends, where it is blended):
  // the cell's value colour in frame 0, a path's colour in the last (paths to one goal share cells)
  int steps_checked = 0;
  for (const Path& path : paths) {
    const std::size_t k = path.cells.size() / 2;
    if (k + 1 >= path.cells.size() || path.cells[k] == path.cells[k + 1]) continue;
    const ImVec2 a = g.cell_centre(path.cells[k].row, path.cells[k].col), b = g.cell_centre(path.cells[k + 1].row, path.cells[k + 1].col);
    const int x = static_cast<int>((a.x + b.x) / 2), y = static_cast<int>((a.y + b.y) / 2);
    CAPTURE(path.cells[k].row);
    CAPTURE(path.cells[k].col);
    const Rgba last = images.back().at(x, y);
    CHECK(std::any_of(paths.begin(), paths.end(), [&](const Path& q) { return q.color == last; }));
    CHECK_FALSE(std::any_of(paths.begin(), paths.end(), [&](const Path& q) { return q.color == images.front().at(x, y); }));
    ++steps_checked;
  }
  CHECK(steps_checked >= 2);
}

TEST_CASE("a GIF that is not one is refused with a message") {
  CHECK_THROWS_AS(decode_gif({'G', 'I', 'F', '8', '9', 'a', 0, 0}), GifError);
  CHECK_THROWS_AS(decode_gif({}), GifError);
  CHECK_THROWS_AS(encode_gif({}, 10), GifError);
}

TEST_CASE("the game's views: the difference row is the networks' values less the exact ones; episodes drawn on the board's own picture") {
  dqn::NetworkSet set = io::load_network_set(game::Setting::Dsp, io::shipped_network_paths(game::Setting::Dsp));
  const figures::GameTaskGrids v = figures::game_task_grids(set, set.parse("Blue ^ Square"), game::fixed_layout());
  REQUIRE(v.evf.panels.size() == 14);
  REQUIRE(v.difference.panels.size() == 7);
  int checked = 0;
  for (std::size_t o = 0; o < 7; ++o)
    for (std::size_t i = 0; i < v.difference.panels[o].values.value.size(); ++i) {
      const double net = v.evf.panels[o].values.value[i], exact = v.evf.panels[7 + o].values.value[i];
      if (std::isnan(net)) continue;
      CHECK(v.difference.panels[o].values.value[i] == doctest::Approx(net - exact).epsilon(1e-12));
      ++checked;
    }
  CHECK(checked == 7 * 58);
  // the trajectories view: the picture the agent sees, a wall cell in its own colour, the path over it
  game::ObjectMask all;
  all.fill(true);
  const game::Frame board = game::render_board(game::fixed_layout(), all, 84);
  const std::vector<Path> paths = figures::game_paths(set, set.parse("Blue"), game::fixed_layout(), {{4, 1}});
  const Figure f = board_paths_figure("episodes", board, paths);
  const Image img = renderer().render(f.width, f.height, f.draw);
  const GridLayout g = f.grid(renderer().style(), {static_cast<float>(f.width), static_cast<float>(f.height)});
  const ImVec2 wall = g.cell_centre(0, 0);
  CHECK(img.at(static_cast<int>(wall.x), static_cast<int>(wall.y)) == Rgba{board.at(4, 4, 0), board.at(4, 4, 1), board.at(4, 4, 2), 255});
  REQUIRE(paths.size() == 1);
  CHECK(paths[0].stopped);  // Blue from (4, 1): the shipped network collects a blue object
}

TEST_CASE("the Boolean table and the Hasse diagrams write bits in the thesis's well order (Fig. 3.6: L = 0101, T = 0011), rows from 0000 up") {
  const GridMap m = load_shipped_map("four-rooms");
  const GridDomain d(m);
  const TaskLattice lattice(4, named_boolean_tasks(m));
  const render::LatticeData data = render::lattice_table(d, lattice, RewardSpec::dsp(d.diameter()));
  CHECK(data.goal_labels == std::vector<std::string>{"d", "c", "b", "a"});
  auto bits = [](const std::vector<bool>& b) {
    std::string s;
    for (bool x : b) s += x ? '1' : '0';
    return s;
  };
  std::map<std::string, std::string> of;
  for (const auto& n : data.nodes) of[n.expression] = bits(n.bits);
  CHECK(of["L"] == "0101");
  CHECK(of["T"] == "0011");
  CHECK(of["T ∧ L"] == "0001");  // goal a, top left: the thesis's label 3
  REQUIRE(data.nodes.size() == 16);
  for (std::size_t i = 0; i < 16; ++i) {
    CAPTURE(i);
    CHECK(bits(data.nodes[i].bits) == std::bitset<4>(i).to_string());  // the thesis's row order
  }
  // the edges still join a task to the tasks that cover it (one goal more)
  for (const auto& [lo, hi] : data.edges) CHECK(data.nodes[hi].goals.count() == data.nodes[lo].goals.count() + 1);
  CHECK(data.edges.size() == 32);
}
