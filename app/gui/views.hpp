#pragma once
// Every view of the app as a figure: a title, a natural size and a draw call, built from the
// session by the same render/ code the headless figures use. The window draws it scaled to
// fit; Export draws the very same call at its natural size into a PNG.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "draw.hpp"
#include "figures.hpp"
#include "law_check.hpp"
#include "session.hpp"

namespace ta::app {

enum class View { Map, Evf, Actions, Policy, Trajectories, Rewards, Table, Hasse, Experiments, Laws, Tour };
inline constexpr View kViews[] = {View::Map,   View::Evf,  View::Actions,     View::Policy, View::Trajectories, View::Rewards,
                                  View::Table, View::Hasse, View::Experiments, View::Laws,   View::Tour};
const char* view_name(View v);   // the --view name: map, evf, actions, ...
const char* view_label(View v);  // the tab's label
std::optional<View> parse_view(const std::string& name);
std::string view_names();  // "map, evf, ..." for messages

struct ViewFigure {
  std::string name;
  int width = 800, height = 600;  // natural size, at scale 1 (the exported PNG's)
  float min_width = 0, min_height = 0;  // the smallest readable layout at scale 1: smaller views scroll
  bool keep_aspect = false;             // drawn at its natural proportions (the thesis figures)
  render::DrawFn draw;
  // single-grid views: where the grid lies in figure coordinates, for clicks on cells
  std::function<render::GridLayout(const render::Style&, ImVec2 size)> grid;
  // the Hasse view: node positions and the expression each node composes
  std::function<render::HasseLayout(const render::Style&, ImVec2 size)> hasse;
  // the Boolean table view: which task row is at a height
  std::function<int(const render::Style&, ImVec2 size, float y)> table_row;
  std::vector<std::string> node_expressions;  // per lattice node or table row: its expression
  std::optional<render::Scale> colors;        // value views: the colour scale drawn
};

// A figure that only says something (no EVFs yet, nothing run yet).
ViewFigure message_figure(const std::string& name, const std::string& text);

ViewFigure map_view(const Session& s);
ViewFigure evf_view(const Session& s);
ViewFigure actions_view(const Session& s);
ViewFigure policy_view(const Session& s);
// starts: the chosen start states; shown: how many steps of each path to draw (animation)
struct TrajectoryPlay {
  std::vector<std::size_t> starts;
  std::size_t shown = 1u << 30;
};
ViewFigure trajectories_view(const Session& s, const TrajectoryPlay& play, std::size_t* longest = nullptr);
ViewFigure rewards_view(const Session& s);
ViewFigure table_view(const Session& s);
ViewFigure hasse_view(const Session& s);
ViewFigure laws_map_view(const Session& s, const LawReport& report, std::size_t law);
ViewFigure experiment_view(const ExperimentSnapshot& e);
// What an experiment's figure shows and the thesis's point, in a sentence or two.
std::string experiment_caption(const std::string& name);
// The standard value functions of two tasks composed by min, against the EVFs' conjunction.
ViewFigure standard_vs_evf_view();

}  // namespace ta::app
