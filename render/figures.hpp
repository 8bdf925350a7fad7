#pragma once
// The canonical figures (Four Rooms with T and L, the xy-plane), each a name, a caption naming the
// thesis figure it reproduces, a fixed size and a draw call. Their data come from the exact solver.
#include <functional>
#include <string>
#include <vector>

#include "draw.hpp"
#include "experiments.hpp"

namespace ta::render {

struct Figure {
  std::string name;
  std::string caption;
  int width = 0, height = 0;  // at scale 1
  std::function<void(ImDrawList*, const Style&, ImVec2 size)> draw;
};

std::vector<Figure> canonical_figures();

// The experiment plots of thesis Figs. 4.5 and 5.18 from their results.
PlotData samples_plot(const SampleCounts& counts);
PlotData forty_goals_plot(const FortyGoalSamples& samples);

// One panel of a row: a grid with its title, optionally with policy arrows.
struct Path {
  std::vector<Cell> cells;
  bool stopped = false;
  Rgba color;
};
struct Panel {
  std::string title;
  CellGrid grid;
  std::vector<int> arrows;
  std::vector<Path> paths = {};
};
// Where panel i of a row of n lies (draw_panel_row's layout), for clicks on its cells.
GridLayout panel_row_grid(const Style& st, ImVec2 size, std::size_t panels, std::size_t i, int rows, int cols, ImVec2 origin = {0, 0});
// Panels side by side under a title, sharing one scale and one colour bar.
void draw_panel_row(ImDrawList* dl, const Style& st, ImVec2 size, const std::string& title, const std::vector<Panel>& panels,
                    const Scale& scale, const std::string& bar_label, ImVec2 origin = {0, 0});

}  // namespace ta::render
