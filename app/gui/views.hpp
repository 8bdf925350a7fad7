#pragma once
// Every view of the app as a figure, built from a map's content by render/'s view builders (the ones
// `render` and `figures` use). The window draws it scaled to fit; Export draws the very same
// call at its natural size into a PNG.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "view_figures.hpp"
#include "evf/law_check.hpp"
#include "map_content.hpp"
#include "map_editing.hpp"
#include "temporal_job.hpp"

namespace ta::app {

enum class View { Map, Evf, Actions, Policy, Trajectories, Automaton, Rewards, Table, Hasse, Experiments, Laws, Tour };
inline constexpr View kViews[] = {View::Map,     View::Evf,   View::Actions, View::Policy,      View::Trajectories, View::Automaton,
                                  View::Rewards, View::Table, View::Hasse,   View::Experiments, View::Laws,         View::Tour};
// The object game's views (named in game_app_views.hpp).
enum class GameView { Board, Evf, Policy, Trajectories, Automaton, Laws };
inline constexpr GameView kGameViews[] = {GameView::Board, GameView::Evf, GameView::Policy, GameView::Trajectories, GameView::Automaton, GameView::Laws};
const char* view_name(View v);   // the --view name: map, evf, actions, ...
const char* view_label(View v);  // the tab's label
std::optional<View> parse_view(const std::string& name);
std::string view_names();  // "map, evf, ..." for messages

// A view is a render::Figure, built by render/'s view builders from the content's data.
using ViewFigure = render::Figure;
using render::message_figure;

// editing: its base task's goals are marked
ViewFigure map_view(const MapContent& s, const MapEditing& editing);
ViewFigure evf_view(const MapContent& s);
ViewFigure actions_view(const MapContent& s);
ViewFigure policy_view(const MapContent& s);
// Episodes from the content's starts; shown: steps of each drawn (the animation); longest: set to
// the longest episode's steps. A temporal formula's are the planner's, judged on the worker
// (`temporal`: its snapshot when current), beside the automaton lit where the agents stand.
ViewFigure trajectories_view(const MapContent& s, std::size_t shown, std::size_t* longest = nullptr, const TemporalSnapshot* temporal = nullptr);
// A temporal formula's automaton: each edge's goals as their minimal expression, each state's
// skill once the worker judged it.
ViewFigure automaton_view(const MapContent& s, const TemporalSnapshot* temporal);
ViewFigure rewards_view(const MapContent& s);
ViewFigure table_view(const MapContent& s);
ViewFigure hasse_view(const MapContent& s);
ViewFigure laws_map_view(const MapContent& s, const LawReport& report, std::size_t law);
ViewFigure experiment_view(const ExperimentSnapshot& e);
// What an experiment's figure shows and the thesis's point, in a sentence or two.
std::string experiment_caption(const std::string& name);
// The standard value functions of two tasks composed by min, against the EVFs' conjunction.
ViewFigure standard_vs_evf_view();

// The goals the EVF view shows (render::evf_goals_shown of the content's picks and task).
render::EvfGoalsShown evf_goals_shown(const MapContent& s);

}  // namespace ta::app
