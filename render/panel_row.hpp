#pragma once
// A row of grid panels under one title, sharing one colour scale and one colour bar: the layout
// of every single-grid view (value, policy, rewards, trajectories) and of the thesis's rows.
#include <string>
#include <vector>

#include "draw.hpp"

namespace ta::render {

struct Path {
  std::vector<Cell> cells;
  bool stopped = false;  // reached an absorbing goal: drawn with a stop mark
  Rgba color;
  bool head = false;     // an animation's frame: the agent stands at the end now
};
// One panel of a row: a grid with its title, optionally with policy arrows and paths.
struct Panel {
  std::string title;
  CellGrid grid;
  std::vector<int> arrows;
  std::vector<Path> paths = {};
  std::vector<Cell> marked = {};  // cells framed in red (say why in the title)
};
// Where panel i of a row of n lies (draw_panel_row's layout), for clicks on its cells.
GridLayout panel_row_grid(const Style& st, ImVec2 size, std::size_t panels, std::size_t i, int rows, int cols, ImVec2 origin = {0, 0});
// Panels side by side under a title, sharing one scale and one colour bar.
void draw_panel_row(ImDrawList* dl, const Style& st, ImVec2 size, const std::string& title, const std::vector<Panel>& panels,
                    const Scale& scale, const std::string& bar_label, ImVec2 origin = {0, 0});

}  // namespace ta::render
