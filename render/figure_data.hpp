#pragma once
// Plain figure data made from core results by pure functions; the drawers in draw.hpp turn it
// into ImDrawList calls. Nothing here learns, opens windows or chooses files.
#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "algebra/poset_examples.hpp"
#include "algebra/task_lattice.hpp"
#include "colormap.hpp"
#include "problem/domain.hpp"
#include "evf/evf.hpp"
#include "problem/task.hpp"

namespace ta::render {

inline constexpr double kNoValue = std::numeric_limits<double>::quiet_NaN();

enum class CellKind : std::uint8_t { Free, Wall, Goal };

// One value per grid cell (NaN where there is none) and what each cell is.
struct CellGrid {
  int rows = 0, cols = 0;
  std::vector<double> value;
  std::vector<CellKind> kind;
  std::vector<char> label;  // a goal's letter, or 0
  double at(int r, int c) const { return value[static_cast<std::size_t>(r * cols + c)]; }
};

// How values map to colours. Values at or below `clip` (the r̄_MIN of wrong goals) are drawn in
// their own colour and marked on the colour bar instead of stretching the scale.
struct Scale {
  double lo = 0, hi = 1;
  bool has_clip = false;
  double clip = 0;
  ColorMap map = ColorMap::Viridis;
  // the diverging map puts 0 at its white middle when the values have both signs
  bool centred() const { return map == ColorMap::Diverging && lo < 0 && hi > 0; }
  Rgba color(double v) const;
  bool clipped(double v) const { return has_clip && v <= clip + 1e-9; }
};

CellGrid empty_grid(const GridDomain& d);
// A value per state (e.g. V or V̄(·, g)).
CellGrid state_values(const GridDomain& d, const std::vector<double>& per_state);
// The goal rewards of a task at the goal cells (thesis Figs. 3.1-3.5).
CellGrid goal_rewards(const GridDomain& d, const Task& task);

// The scale of several grids together; clip marks values at r̄_MIN (pass NaN for none).
Scale scale_of(const std::vector<const CellGrid*>& grids, ColorMap map, double clip = kNoValue);
// Viridis by default, the diverging map for signed values (as the thesis's per-goal EVF figure).
ColorMap default_map_for(const std::vector<const CellGrid*>& grids, double clip = kNoValue);

// The per-goal EVF figure: one small value map per goal, placed at the goal's position among
// the goals' distinct rows and columns.
struct GoalPanel {
  int panel_row = 0, panel_col = 0;
  std::string label;
  Cell goal;
  CellGrid values;  // V̄(s, g) = max_a Q̄(s, g, a)
};
struct EvfGridData {
  int panel_rows = 0, panel_cols = 0;
  std::vector<GoalPanel> panels;
  bool legend = true;  // the line saying what the squares mean (off where several EVFs share one)
};
EvfGridData evf_grid(const GridDomain& d, const Evf& evf);
// Only the panels of `goals` (indices), in a compact grid: a readable few of many goals.
EvfGridData evf_grid(const GridDomain& d, const Evf& evf, const std::vector<std::size_t>& goals);

// Values V(s) = max_g max_a Q̄ with the greedy action of every free cell (thesis Fig. 4.3c).
struct PolicyData {
  CellGrid values;
  std::vector<int> action;  // per cell, -1 for walls
};
PolicyData policy_of(const GridDomain& d, const Evf& evf);
// A per-state policy as per-cell arrows (-1 on walls).
std::vector<int> arrows_of(const GridDomain& d, const std::vector<int>& per_state);

// Q(s, a) = max_g Q̄(s, g, a) per cell and action, for the wedge figure (thesis Fig. 4.3b).
struct ActionValueData {
  int rows = 0, cols = 0;
  std::vector<double> q;  // [cell * 5 + a], NaN for walls
  std::vector<CellKind> kind;
};
ActionValueData action_values(const GridDomain& d, const Evf& evf);

// Box plots of returns, one box per task, with the failures shown and an optional optimum marker.
struct Box {
  std::string label;
  double q1 = 0, median = 0, q3 = 0, whisker_low = 0, whisker_high = 0;
  std::size_t episodes = 0, failures = 0;
  bool has_optimum = false;
  double optimum = 0;
};
struct BoxPlotData {
  std::string title, y_label;
  std::vector<Box> boxes;
  std::string failure_label = "fail";  // the word after each box's red count
  double tick = 1.0;                   // the y grid's step
  std::string note;                    // said inside the plot (what flat boxes mean), or ""
};

// A line plot: named series of (x, y) with optional ± bands.
struct Series {
  std::string name;
  std::vector<double> x, y, band;  // band: ± half-width per point, or empty
  Rgba color;
  bool dashed = false;  // drawn dashed over the others (a reference another line may cover)
};
struct PlotData {
  std::string title, x_label, y_label;
  bool log_y = false;
  std::vector<Series> series;
};

// The Boolean table and Hasse diagram of the generated tasks (thesis Figs. 3.6, 5.10, 5.11).
struct LatticeNode {
  GoalSet goals;           // the task's desired goals
  std::vector<bool> bits;  // per goal, in the thesis's well order (thesis_goal_order)
  std::string expression;  // unicode: the task, or (a neighbour) the goals it adds or drops
  std::string composes;    // the task's own minimal expression, composed when it is clicked
  CellGrid thumbnail;      // rewards or composed values
  int rank = 0;            // number of desired goals
  bool highlighted = false;  // drawn with a frame (the app's current task)
};
// The thesis's well order of the goals (its Table 3.2b and Fig. 3.6): label 0 is the last goal in
// reading order, so on Four Rooms the bits read d c b a and L = 0101, T = 0011 as in the thesis.
std::vector<std::size_t> thesis_goal_order(std::size_t goals);
struct LatticeData {
  std::vector<std::string> goal_labels;  // in the thesis's well order
  std::vector<std::string> base_names;
  std::vector<std::vector<bool>> base_bits;  // [base][goal in the well order]
  std::vector<LatticeNode> nodes;
  std::vector<std::pair<std::size_t, std::size_t>> edges;  // covers (lower, upper)
  std::size_t hidden_lower = 0, hidden_upper = 0;             // neighbours left out for space
};

// The whole lattice of the generated tasks (up to 2^max_log2 of them) with the Boolean table;
// each thumbnail is the task's goal rewards unless `thumbnail` draws something else.
LatticeData lattice_table(const GridDomain& d, const TaskLattice& lattice, const RewardSpec& spec,
                          const std::function<CellGrid(const GeneratedTask&)>& thumbnail = {}, std::size_t max_log2 = 6);
// Beyond 5 goals the lattice is too big to draw whole: the neighbourhood of one task, namely the
// tasks it covers (rank 0), the task (rank 1) and the tasks that cover it (rank 2), each with its
// goal rewards as thumbnail and its minimal expression, and the base tasks' rows of the table.
// Neighbours are labelled by the goals they add (+) or drop (−); at most max_per_side each way.
LatticeData lattice_neighbourhood(const GridDomain& d, const TaskLattice& lattice, const GoalSet& centre, const RewardSpec& spec,
                                  std::size_t max_per_side = 8);

// An order-theory example as a Hasse diagram's data: label-only nodes (no thumbnails, no bits),
// drawn by the same draw_hasse as the task lattice.
LatticeData poset_lattice(const Poset& p);

}  // namespace ta::render
