#pragma once
// Drawers: one per figure kind, each drawing plain figure data inside a given rectangle of an
// ImDrawList. The same calls serve the desktop app and the headless PNG renderer.
#include <imgui.h>

#include <string>
#include <vector>

#include "figure_data.hpp"

#include <functional>

namespace ta::render {

struct Style {
  ImFont* font = nullptr;
  float scale = 1.0f;  // multiplies every size below
  float text = 15.0f;
  float title = 17.0f;
  float size(float base) const { return base * scale; }
};

// Where a grid's cells fall inside a rectangle: square cells, centred.
struct GridLayout {
  ImVec2 origin;
  float cell = 0;
  int rows = 0, cols = 0;
  ImVec2 cell_min(int r, int c) const { return {origin.x + static_cast<float>(c) * cell, origin.y + static_cast<float>(r) * cell}; }
  ImVec2 cell_centre(int r, int c) const { return {origin.x + (static_cast<float>(c) + 0.5f) * cell, origin.y + (static_cast<float>(r) + 0.5f) * cell}; }
};
GridLayout layout_grid(ImVec2 min, ImVec2 max, int rows, int cols);

// max_width > 0: a text wider than that is drawn smaller to fit (a long title in a narrow window)
void draw_text(ImDrawList* dl, const Style& st, ImVec2 pos, float size, Rgba color, const std::string& text, float align_x = 0.0f, float max_width = 0.0f);
// A figure's title, centred at its top, made smaller where the figure is narrower than it.
void draw_title(ImDrawList* dl, const Style& st, ImVec2 size, const std::string& title);

// Heatmap of a grid: walls, values through the scale, goals outlined in green with their letters.
void draw_grid(ImDrawList* dl, const Style& st, const GridLayout& g, const CellGrid& grid, const Scale& scale, bool letters = true);
// Whether draw_grid frames and letters the goals (not where nearly every cell is one).
bool goal_letters_shown(const CellGrid& grid);
// Greedy actions: an arrow per cell, a dot for STAY; on the goals of `grid` whose letters are
// drawn, a smaller mark in the cell's corner so it never covers the letter.
void draw_policy(ImDrawList* dl, const Style& st, const GridLayout& g, const std::vector<int>& action, const CellGrid& grid = {});
// A vertical colour bar with labelled ticks, and a marked box for clipped values.
void draw_colorbar(ImDrawList* dl, const Style& st, ImVec2 min, ImVec2 max, const Scale& scale, const std::string& label);
// Where each goal's panel of the per-goal EVF figure goes (same order as data.panels).
std::vector<GridLayout> layout_evf_grid(const Style& st, ImVec2 min, ImVec2 max, const EvfGridData& data);
// The per-goal EVF figure in a rectangle.
void draw_evf_grid(ImDrawList* dl, const Style& st, ImVec2 min, ImVec2 max, const EvfGridData& data, const Scale& scale);
// Several EVFs' per-goal figures in a rectangle, `cols` a row, each under its title (thesis Figs. 5.1-5.4).
void draw_evf_set(ImDrawList* dl, const Style& st, ImVec2 min, ImVec2 max, const std::vector<std::pair<std::string, EvfGridData>>& evfs,
                  const Scale& scale, int cols);


// Each cell split into four wedges (UP RIGHT DOWN LEFT) and a circle for STAY (thesis Fig. 4.3b).
void draw_action_values(ImDrawList* dl, const Style& st, const GridLayout& g, const ActionValueData& data, const Scale& scale);
// Box plots: box q1..q3, median line, whiskers; failures written above the box in red; the
// optimum as a green diamond. y is clipped to [y_min, y_max].
void draw_boxplot(ImDrawList* dl, const Style& st, ImVec2 min, ImVec2 max, const BoxPlotData& plot, double y_min, double y_max);
// A path through cell centres: a line, a ring at the start and a filled dot where it stopped.
// `head`: the agent is at the path's end now (an animation's frame): a white-ringed dot there.
void draw_trajectory(ImDrawList* dl, const Style& st, const GridLayout& g, const std::vector<Cell>& path, Rgba color, bool stopped, bool head = false);
// A line plot with axes, ticks, a legend and ± bands; log_y plots log10 of y.
void draw_plot(ImDrawList* dl, const Style& st, ImVec2 min, ImVec2 max, const PlotData& plot);


// Where draw_boolean_table puts the generated tasks' rows (for clicks).
struct BooleanTableLayout {
  float row = 0, first_task_y = 0;
  float bits_x = 0, pitch = 0, box = 0;  // where the goal columns start, their spacing, a box's side
  std::size_t tasks = 0;
  int task_at(float y) const;  // the task row at height y, or -1
};
BooleanTableLayout layout_boolean_table(const Style& st, ImVec2 min, ImVec2 max, const LatticeData& data);
void draw_boolean_table(ImDrawList* dl, const Style& st, ImVec2 min, ImVec2 max, const LatticeData& data);
// The narrowest width (at scale 1) at which every goal keeps a box one can see.
float boolean_table_min_width(const LatticeData& data);
// Where draw_hasse puts each node's thumbnail centre, and the thumbnail's side (for clicks).
struct HasseLayout {
  std::vector<ImVec2> centre;
  float thumb = 0;
  std::vector<float> spacing;  // per rank: the distance between neighbouring nodes' centres
  float room(int rank) const { return rank >= 0 && static_cast<std::size_t>(rank) < spacing.size() ? spacing[static_cast<std::size_t>(rank)] * 0.96f : 0.0f; }
  // the node whose thumbnail or labels contain p, or -1
  int node_at(ImVec2 p, float label_height) const;
};
HasseLayout layout_hasse(const Style& st, ImVec2 min, ImVec2 max, const LatticeData& data);
void draw_hasse(ImDrawList* dl, const Style& st, ImVec2 min, ImVec2 max, const LatticeData& data, const Scale& scale);


using DrawFn = std::function<void(ImDrawList*, const Style&, ImVec2 size)>;
// Runs a figure's draw call (which draws from (0, 0)) at `origin` inside the current window,
// scaled by style.scale: text is laid out unclipped and then moved, so a figure looks the same
// in a window as in its PNG. Clipped to [origin, origin + size].
void draw_at(ImDrawList* dl, const Style& st, ImVec2 origin, ImVec2 size, const DrawFn& draw);

}  // namespace ta::render
