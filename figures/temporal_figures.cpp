// Beyond the thesis (its section 6.1): temporal tasks solved zero-shot from the base EVFs, each
// figure a map with the planner's episodes coloured by automaton state beside the automaton.
#include "io/network_set_file.hpp"
#include "parts.hpp"
#include "problem/map_catalog.hpp"
#include "temporal/game_temporal.hpp"
#include "temporal_views.hpp"

namespace ta::figures {
namespace {

render::Figure scene_figure(const std::string& name, const std::string& title, const TemporalScene& s) {
  return render::temporal_figure(name, title, s.map, s.scale, s.automaton, s.notes);
}

// A formula as typed, with the Boolean operators as the thesis writes them.
std::string with_symbols(std::string text) {
  for (const auto& [ascii, symbol] : {std::pair{"&", "∧"}, {"|", "∨"}, {"!", "¬"}, {"^", "⊻"}})
    for (std::size_t at = text.find(ascii); at != std::string::npos; at = text.find(ascii, at + 1)) text.replace(at, 1, symbol);
  return text;
}

// Which goal letters each base task desires ("coffee: g q"), for the map's key.
std::string goal_key(const GridMap& map, const BaseTasks& bases) {
  std::string key;
  for (std::size_t i = 0; i < bases.names.size(); ++i) {
    key += (i ? "   " : "") + bases.names[i] + ":";
    for (std::size_t g : bases.sets[i].members()) key += " " + map.goal_label(g);
  }
  return key;
}

// A shipped map's formula in the discounted class (failing costs there, so every optimal episode
// succeeds), exact EVFs, the planner's episodes from the four corners.
render::Figure temporal_on_map(const std::string& name, const std::string& map_name, const std::string& formula) {
  const GridMap map = load_shipped_map(map_name);
  const GridDomain domain(map);
  const TaskFamily family(domain, RewardSpec::for_class(TaskClass::Discounted, domain.diameter()));
  const BaseTasks bases = named_boolean_tasks(map);
  std::vector<std::string> goal_names;
  for (std::size_t g = 0; g < map.goals.size(); ++g) goal_names.push_back(map.goal_label(g));
  const Automaton a = compile_automaton(parse_formula(formula, bases.names), bases.sets, map.goals.size());
  const TemporalReport r = judge_temporal(family, bases, a, learn_temporal_evfs(family, bases, LearnerKind::Exact, {}), {TemporalAgent::Planner, TemporalAgent::SkillMachine});
  const ProductTask task(family, a);
  TemporalScene s = temporal_scene(task, r, bases, goal_names, 1, domain.corner_starts());
  s.notes.insert(s.notes.begin(), goal_key(map, bases));
  return scene_figure(name, with_symbols(formula) + " on " + map.name + " (discounted, exact EVFs)", s);
}

}  // namespace

render::Figure temporal_office() { return temporal_on_map("temporal-office", "office", "(coffee then office) & never plant"); }

render::Figure temporal_four_rooms() { return temporal_on_map("temporal-four-rooms", "four-rooms", "F (T & !L) & F (L & !T) & never (T & L)"); }

render::Figure temporal_game_dsp() {
  const std::string formula = "(Blue & Square then Circle) & never Beige";
  const game::GameOracle oracle(game::Setting::Dsp);
  dqn::NetworkSet set = io::load_network_set(game::Setting::Dsp, io::shipped_network_paths(game::Setting::Dsp));
  const TemporalReport r = judge_game_temporal(oracle, formula, network_source(set, oracle), {TemporalAgent::Planner, TemporalAgent::SkillMachine});
  const Automaton grid = in_grid_order(r.automaton, oracle);
  const ProductTask task(oracle.family(), grid);
  std::vector<std::string> objects;
  for (std::size_t o = 0; o < game::kObjects; ++o) objects.push_back(game::object_name(o));
  TemporalScene s = temporal_scene(task, r, BaseTasks{game::predicate_names(), game::predicate_goals()}, objects, 1, oracle.domain().corner_starts());
  s.notes.insert(s.notes.begin(), "a purple-square  b purple-circle  c beige-square  d beige-circle  e blue-square  f blue-circle; the agents act from the shipped dsp networks");
  return scene_figure("temporal-game-dsp", with_symbols(formula) + " on the game's board (dsp, shipped networks)", s);
}

}  // namespace ta::figures
