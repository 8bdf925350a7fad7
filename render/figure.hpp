#pragma once
// A figure: a name, a caption, a natural size and a draw call, plus what a window needs to map
// clicks back to the data (grid cells, lattice nodes, table rows). The app, `render` and
// `figures` all draw the same Figure: the window scales it to fit, a PNG draws it at its size.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "draw.hpp"

namespace ta::render {

struct Figure {
  std::string name;
  std::string caption;
  int width = 800, height = 600;        // natural size, at scale 1 (the exported PNG's)
  float min_width = 0, min_height = 0;  // the smallest readable layout at scale 1: smaller views scroll
  bool keep_aspect = false;             // drawn at its natural proportions (the thesis figures)
  bool reflows = false;                 // a row of panels, which wraps to fill any shape: no proportions to keep
  DrawFn draw;
  // single-grid figures: where the grid lies in figure coordinates, for clicks on cells
  std::function<GridLayout(const Style&, ImVec2 size)> grid;
  // lattice figures: node positions (Hasse) or the task row at a height (Boolean table)
  std::function<HasseLayout(const Style&, ImVec2 size)> hasse;
  std::function<int(const Style&, ImVec2 size, float y)> table_row;
  std::vector<std::string> node_expressions;  // per lattice node or table row: its expression
  std::optional<Scale> colors;                // value figures: the colour scale drawn
};

}  // namespace ta::render
