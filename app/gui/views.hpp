#pragma once
// Every view of the app as a figure, built from the session by render/'s view builders (the ones
// `render` and `figures` use). The window draws it scaled to fit; Export draws the very same
// call at its natural size into a PNG.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "view_figures.hpp"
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

// A view is a render::Figure, built by render/'s view builders from the session's data.
using ViewFigure = render::Figure;
using render::message_figure;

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
