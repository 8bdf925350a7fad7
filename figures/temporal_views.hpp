#pragma once
// What the temporal figures and the app's temporal views draw of one formula (beyond the thesis,
// its section 6.1): the automaton as a diagram with each edge's goals as their minimal Boolean
// expression, and the agents' episodes as paths coloured by the automaton state they walk in.
#include <string>
#include <vector>

#include "draw_automaton.hpp"
#include "figure_data.hpp"
#include "dqn/network_set.hpp"
#include "game/board.hpp"
#include "temporal/temporal_report.hpp"

namespace ta::figures {

// bases and goal_names in the automaton's goal order; skills: the skill machine's, if any.
render::AutomatonData automaton_data(const Automaton& a, const BaseTasks& bases, const std::vector<std::string>& goal_names,
                                     const std::vector<std::optional<TaskExpr>>& skills);
// One episode as paths, one per stretch walked in one automaton state, in that state's colour;
// `shown`: only its first steps (an animation's frame), the agent at the end.
std::vector<render::Path> temporal_paths(const ProductTask::Episode& e, const GridDomain& d, const render::AutomatonData& colours,
                                         std::size_t shown = SIZE_MAX);

// A judged formula on a map: the oracle's value from each start (the automaton initial) as the
// map's colours, one agent's episodes from `starts` over it, and a line per agent of the report.
struct TemporalScene {
  render::Panel map;
  render::Scale scale;
  render::AutomatonData automaton;
  std::vector<std::string> notes;
  std::vector<ProductTask::Episode> episodes;
};
// `task`: the product the report judged (its automaton in the grid's goal order); `agent`: the
// index of the report's score whose episodes are drawn.
// rng: the slips of a map that slips (the same at every call for one seed).
TemporalScene temporal_scene(const ProductTask& task, const TemporalReport& report, const BaseTasks& bases, const std::vector<std::string>& goal_names,
                             std::size_t agent, const std::vector<std::size_t>& starts, Rng* rng = nullptr);
// A formula over a map's base tasks judged with `evfs` (the bases' EVFs and Q̄_SUP), the agent's
// episodes from `starts`; the title names the formula as typed, with the thesis's symbols, and
// `evfs_name` (e.g. "exact EVFs").
struct MapTemporalScene {
  TemporalScene scene;
  std::string title;
};
// every_sweep: as ProductTask's (a cancellation may throw from it).
MapTemporalScene map_temporal_scene(const TaskFamily& family, const BaseTasks& bases, const std::string& formula, const EvfSource& evfs,
                                    const std::string& evfs_name, TemporalAgent agent, const std::vector<std::size_t>& starts,
                                    const std::function<void()>& every_sweep = {});
// The scene after `shown` steps of each episode (an animation's frame), the automaton lit where
// its agents stand; the steps of the longest episode in *longest.
TemporalScene scene_at(const TemporalScene& s, const GridDomain& d, std::size_t shown, std::size_t* longest = nullptr);
// The formula as typed, with the Boolean operators as the thesis writes them.
std::string with_symbols(std::string formula);

// A formula in the object game from a set of networks: on the fixed layout (dsp, discounted) the
// planner's episodes from `starts` judged against the board's product, the oracle's value from
// each start as colours; relaxed: on `layout`, the planner's episode from each start and the
// layout's own product searched from every cell. board: the grid the scene is drawn on.
struct GameTemporalScene {
  TemporalScene scene;
  GridDomain board;
  std::string title;
};
GameTemporalScene game_temporal_scene(dqn::NetworkSet& set, const std::string& formula, const game::Layout& layout, const std::vector<Cell>& starts);

// The scene as one figure, and as an animation's frames: frame t shows each episode's first t
// steps, the automaton lit where its agents stand.
render::Figure scene_figure(const std::string& name, const std::string& title, const TemporalScene& s);
std::vector<render::Figure> scene_frames(const std::string& name, const std::string& title, const TemporalScene& s, const GridDomain& d);

}  // namespace ta::figures
