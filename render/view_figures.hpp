#pragma once
// One builder per view kind: plain figure data in, a Figure (draw call, natural size, click
// layout) out. The app's views, `taskalgebra-cli render` and the canonical figures all call
// these, so a view exported from the app is the PNG `render` writes.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "figure.hpp"
#include "panel_row.hpp"

namespace ta::render {

// The colours of value grids: `map` if given, else viridis, or the diverging map for signed
// values; values at or below clip (DSP's r̄_MIN, NaN for none) get their own colour.
Scale value_scale(const std::vector<const CellGrid*>& grids, std::optional<ColorMap> map = std::nullopt, double clip = kNoValue);
// The grids a scale spans: an EVF figure's per-goal maps, a lattice's thumbnails.
std::vector<const CellGrid*> grids_of(const EvfGridData& data);
std::vector<const CellGrid*> thumbnails(const LatticeData& data);
// The scale over every action value of the wedge figure.
Scale actions_scale(const ActionValueData& data, std::optional<ColorMap> map = std::nullopt);
// The colour of the i-th trajectory.
Rgba path_color(std::size_t i);

// A figure that only says something (no EVFs yet, nothing run yet), a centred line per '\n'.
Figure message_figure(const std::string& name, const std::string& text);
// One grid under a title with its colour bar; its cells are clickable.
Figure panel_figure(const std::string& name, const std::string& title, Panel panel, const Scale& scale, const std::string& bar_label);

// The views of one task, named after it (`task`: its expression in unicode).
Figure evf_figure(const EvfGridData& data, const std::string& task, const Scale& scale);           // "evf"
// Beyond 16 goals the EVF view shows a readable few: the goals picked, else the task's desired
// goals, else every goal, at most 16 (`of`: how many the rule chose before the cap).
inline constexpr std::size_t kMostGoalPanels = 16;
struct EvfGoalsShown {
  std::vector<std::size_t> goals;
  std::size_t of = 0;
  std::string which;  // "every goal" (at most 16), "the goals picked", "its desired goals", "the goals"
};
EvfGoalsShown evf_goals_shown(std::size_t goal_count, const GoalSet& picked, const std::optional<GoalSet>& desired);
// The EVF view of the app and `render --view evf` alike: every goal's panel at its place, or the
// few evf_goals_shown picks in a compact grid, the title saying which; scale: of the panels drawn.
Figure evf_view_figure(const GridDomain& d, const Evf& evf, const std::string& task, const GoalSet& picked, const std::optional<GoalSet>& desired,
                       const std::function<Scale(const EvfGridData&)>& scale);
Figure actions_figure(const ActionValueData& data, const std::string& task, const Scale& scale);   // "actions"
Figure policy_figure(const PolicyData& policy, const std::string& task, const Scale& scale);       // "policy"
Figure trajectories_figure(const PolicyData& policy, std::vector<Path> paths, const std::string& task, const Scale& scale);  // "trajectories"
// The frames of the trajectories view animated: frame t draws each path's first t + 1 cells, so
// there is one frame per state of the longest path, its start first (thesis-style slides).
// The paths as drawn after `shown` steps: each its first shown + 1 cells, the agent at the end.
std::vector<Path> paths_after(const std::vector<Path>& paths, std::size_t shown);
std::vector<Figure> trajectory_frames(const PolicyData& policy, const std::vector<Path>& paths, const std::string& task, const Scale& scale);
Figure rewards_figure(const CellGrid& rewards, const std::string& task, const Scale& scale);       // "rewards"

// Several EVFs, each its per-goal value maps under its title, `cols` a row, one colour bar.
Figure evf_set_figure(const std::string& name, const std::string& title, const std::vector<std::pair<std::string, EvfGridData>>& evfs,
                      const Scale& scale, int cols, int width, int height);

// The lattice of generated tasks: its Boolean table (a note says what is shown of a large one)
// and its Hasse diagram.
Figure table_figure(const LatticeData& data, const std::string& title, const std::string& note = "");  // "table"
Figure hasse_figure(const LatticeData& data, const std::string& title, const Scale& scale, const std::string& bar_label);  // "hasse"

// A line plot filling the figure.
Figure plot_figure(const std::string& name, const PlotData& plot, int width, int height);

}  // namespace ta::render
