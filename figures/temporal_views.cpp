#include "temporal_views.hpp"

#include <algorithm>
#include <cstdio>

#include "game/game_oracle.hpp"
#include "game/objects.hpp"
#include "support/rng.hpp"
#include "temporal/game_temporal.hpp"
#include "temporal/relaxed_temporal.hpp"


namespace ta::figures {

render::AutomatonData automaton_data(const Automaton& a, const BaseTasks& bases, const std::vector<std::string>& goal_names,
                                     const std::vector<std::optional<TaskExpr>>& skills) {
  render::AutomatonData d;
  d.states = a.states;
  d.initial = a.initial;
  d.accepting = a.accepting;
  d.rejecting = a.rejecting;
  const TaskLattice lattice(a.goals, bases);
  for (std::size_t q = 0; q < a.states; ++q) {
    if (a.terminal(q)) continue;
    for (std::size_t t = 0; t < a.states; ++t) {
      const GoalSet goals = a.goals_between(q, t);
      if (goals.empty()) continue;
      std::string label;
      if (goals.count() == a.goals) {
        label = "any goal";
      } else if (const Expressibility e = lattice.express(goals); e.expression) {
        label = print_expr(e.expression->expr, bases.names, Notation::Unicode);
      } else {  // goals no expression of the base tasks separates: name them
        for (std::size_t g : goals.members()) label += (label.empty() ? "" : ", ") + goal_names[g];
      }
      d.edges.push_back({q, t, label});
    }
  }
  d.skills.assign(a.states, "");
  for (std::size_t q = 0; q < skills.size() && q < a.states; ++q)
    if (skills[q]) d.skills[q] = print_expr(*skills[q], bases.names, Notation::Unicode);
  return d;
}

std::vector<render::Path> temporal_paths(const ProductTask::Episode& e, const GridDomain& d, const render::AutomatonData& colours, std::size_t shown) {
  // a stretch per automaton state: an event leaves the agent on its goal, where the next begins
  std::vector<render::Path> out;
  const std::size_t last = std::min(shown, e.states.size() - 1);
  for (std::size_t i = 0; i <= last; ++i) {
    if (i == 0 || e.automaton[i] != e.automaton[i - 1]) out.push_back({{}, false, render::automaton_state_color(colours, e.automaton[i])});
    out.back().cells.push_back(d.cell_of(e.states[i]));
  }
  out.back().stopped = last + 1 == e.states.size() && (e.success || e.failure);
  out.back().head = !out.back().stopped;
  return out;
}

TemporalScene temporal_scene(const ProductTask& task, const TemporalReport& report, const BaseTasks& bases, const std::vector<std::string>& goal_names,
                             std::size_t agent, const std::vector<std::size_t>& starts, Rng* rng) {
  const GridDomain& d = task.family().domain();
  TemporalScene s;
  s.automaton = automaton_data(report.automaton, bases, goal_names, report.skills);
  const render::CellGrid values = render::state_values(d, report.scores[0].returns);
  s.scale = render::scale_of({&values}, render::ColorMap::Viridis);
  s.map = {"V* from each start (automaton in q" + std::to_string(report.automaton.initial) + ") and the " + report.scores[agent].agent + "'s episodes", values, {}};
  for (std::size_t start : starts) {
    s.episodes.push_back(task.play(report.policies[agent], start, 4 * task.family().states() * report.automaton.states + 10, rng));
    for (render::Path& p : temporal_paths(s.episodes.back(), d, s.automaton)) s.map.paths.push_back(std::move(p));
  }
  for (const AgentScore& a : report.scores) {
    char line[200];
    std::snprintf(line, sizeof line, "%s: optimal from %zu of %zu starts, success from %zu, mean return %.3f (the oracle's %.3f)", a.agent.c_str(), a.optimal_starts,
                  a.starts, a.success_starts, a.mean_return, a.optimal_mean_return);
    s.notes.push_back(line);
  }
  return s;
}

std::string with_symbols(std::string text) {
  for (const auto& [ascii, symbol] : {std::pair{"&", "∧"}, {"|", "∨"}, {"!", "¬"}, {"^", "⊻"}})
    for (std::size_t at = text.find(ascii); at != std::string::npos; at = text.find(ascii, at + 1)) text.replace(at, 1, symbol);
  return text;
}

namespace {

// Which goals each base task desires ("coffee: g q"), the key to the map's letters.
std::string goal_key(const GridMap& map, const BaseTasks& bases) {
  std::string key;
  for (std::size_t i = 0; i < bases.names.size(); ++i) {
    key += (i ? "   " : "") + bases.names[i] + ":";
    for (std::size_t g : bases.sets[i].members()) key += " " + map.goal_label(g);
  }
  return key;
}

}  // namespace

MapTemporalScene map_temporal_scene(const TaskFamily& family, const BaseTasks& bases, const std::string& formula, const EvfSource& evfs,
                                    const std::string& evfs_name, TemporalAgent agent, const std::vector<std::size_t>& starts,
                                    const std::function<void()>& every_sweep) {
  const GridMap& map = family.domain().map();
  std::vector<std::string> goal_names;
  for (std::size_t g = 0; g < map.goals.size(); ++g) goal_names.push_back(map.goal_label(g));
  const Automaton a = compile_automaton(parse_formula(formula, bases.names), bases.sets, map.goals.size());
  // the skill machine's skills are drawn in the automaton whichever agent walks
  const TemporalReport r = judge_temporal(family, bases, a, evfs, {TemporalAgent::Planner, TemporalAgent::SkillMachine}, every_sweep);
  const ProductTask task(family, a);
  Rng rng(1);  // the same slips at every call
  MapTemporalScene out{temporal_scene(task, r, bases, goal_names, agent == TemporalAgent::Planner ? 1 : 2, starts, &rng), {}};
  out.scene.notes.insert(out.scene.notes.begin(), goal_key(map, bases));
  out.title = with_symbols(formula) + " on " + map.name + " (" + class_name(family.spec().task_class) + ", " + evfs_name + ")";
  return out;
}

render::Figure scene_figure(const std::string& name, const std::string& title, const TemporalScene& s) {
  return render::temporal_figure(name, title, s.map, s.scale, s.automaton, s.notes);
}

TemporalScene scene_at(const TemporalScene& s, const GridDomain& d, std::size_t shown, std::size_t* longest) {
  TemporalScene at = s;
  at.map.paths.clear();
  std::size_t most = 0;
  for (const ProductTask::Episode& e : s.episodes) {
    for (render::Path& p : temporal_paths(e, d, s.automaton, shown)) at.map.paths.push_back(std::move(p));
    at.automaton.lit.push_back(e.automaton[std::min(shown, e.automaton.size() - 1)]);
    most = std::max(most, e.states.size() - 1);
  }
  if (longest) *longest = most;
  return at;
}

std::vector<render::Figure> scene_frames(const std::string& name, const std::string& title, const TemporalScene& s, const GridDomain& d) {
  std::size_t longest = 0;
  scene_at(s, d, 0, &longest);
  std::vector<render::Figure> frames;
  for (std::size_t t = 0; t <= longest; ++t) frames.push_back(scene_figure(name, title, scene_at(s, d, t)));
  return frames;
}

namespace {

BaseTasks predicates() { return {game::predicate_names(), game::predicate_goals()}; }

std::vector<std::string> object_names() {
  std::vector<std::string> out;
  for (std::size_t o = 0; o < game::kObjects; ++o) out.push_back(game::object_name(o));
  return out;
}

// relaxed: the planner's episodes on one layout, beside the layout's product's optimum from each cell.
TemporalScene relaxed_scene(dqn::NetworkSet& set, const Automaton& a, const game::Layout& layout, const std::vector<Cell>& starts, const GridDomain& board) {
  TemporalScene s;
  s.automaton = automaton_data(a, predicates(), object_names(), skill_choice(a, TaskLattice(game::kObjects, predicates())).skill);
  const RewardSpec rewards = game::reward_spec_of(game::Setting::Relaxed);
  std::vector<double> best(board.state_count(), render::kNoValue);
  for (std::size_t st = 0; st < board.state_count(); ++st) {
    game::Layout from = layout;
    from.player = board.cell_of(st);
    if (board.goal_of(st) < 0)
      if (const auto o = relaxed_temporal_optimum(from, a, rewards)) best[st] = o->value;
  }
  const render::CellGrid values = render::state_values(board, best);
  s.scale = render::scale_of({&values}, render::ColorMap::Viridis);
  s.map = {"best return from each cell (in q" + std::to_string(a.initial) + "); the planner's episodes", values, {}};
  const BoardValueSource networks = network_board_values(set);
  for (const Cell c : starts) {
    game::Layout from = layout;
    from.player = c;
    const RelaxedEpisode r = play_relaxed(from, a, predicates(), networks, TemporalAgent::Planner);
    ProductTask::Episode e;
    for (std::size_t i = 0; i < r.cells.size(); ++i) e.states.push_back(static_cast<std::size_t>(board.state_at(r.cells[i]))), e.automaton.push_back(r.automaton[i]);
    e.success = r.success;
    e.failure = r.failure;
    e.ret = r.ret;
    char line[160];
    const int st = board.state_at(c);
    std::snprintf(line, sizeof line, "planner from %d,%d: return %.2f, the best %.2f, %s", c.row, c.col, r.ret, best[static_cast<std::size_t>(st)],
                  r.success ? "success" : r.failure ? "failure" : "not ended");
    s.notes.push_back(line);
    for (render::Path& p : temporal_paths(e, board, s.automaton)) s.map.paths.push_back(std::move(p));
    s.episodes.push_back(std::move(e));
  }
  return s;
}

}  // namespace

GameTemporalScene game_temporal_scene(dqn::NetworkSet& set, const std::string& formula, const game::Layout& layout, const std::vector<Cell>& starts) {
  const std::string title = with_symbols(formula) + " (" + game::setting_name(set.setting()) + ", networks)";
  if (set.setting() == game::Setting::Relaxed) {
    GridDomain board(game::board_map(layout));
    TemporalScene s = relaxed_scene(set, compile_game_automaton(formula), layout, starts, board);
    return {std::move(s), std::move(board), title};
  }
  const game::GameOracle oracle(set.setting());
  const TemporalReport r = judge_game_temporal(oracle, formula, network_source(set, oracle), {TemporalAgent::Planner, TemporalAgent::SkillMachine});
  const Automaton grid = in_grid_order(r.automaton, oracle);
  const ProductTask task(oracle.family(), grid);
  std::vector<std::size_t> states;
  for (const Cell c : starts) states.push_back(oracle.state_of(c));
  return {temporal_scene(task, r, predicates(), object_names(), 1, states), oracle.domain(), title};
}

}  // namespace ta::figures
