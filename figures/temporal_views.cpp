#include "temporal_views.hpp"

#include <algorithm>
#include <cstdio>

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
                             std::size_t agent, const std::vector<std::size_t>& starts) {
  const GridDomain& d = task.family().domain();
  TemporalScene s;
  s.automaton = automaton_data(report.automaton, bases, goal_names, report.skills);
  const render::CellGrid values = render::state_values(d, report.scores[0].returns);
  s.scale = render::scale_of({&values}, render::ColorMap::Viridis);
  s.map = {"V* from each start (automaton in q" + std::to_string(report.automaton.initial) + ") and the " + report.scores[agent].agent + "'s episodes", values, {}};
  for (std::size_t start : starts) {
    s.episodes.push_back(task.play(report.policies[agent], start, 4 * task.family().states() * report.automaton.states + 10));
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

}  // namespace ta::figures
