// Beyond the thesis (its section 6.1): temporal tasks solved zero-shot from the base EVFs, each
// figure a map with the planner's episodes coloured by automaton state beside the automaton.
#include "io/network_set_file.hpp"
#include "parts.hpp"
#include "problem/map_catalog.hpp"
#include "temporal/game_temporal.hpp"
#include "temporal_views.hpp"

namespace ta::figures {
namespace {

// A shipped map's formula in the discounted class (failure earns nothing there, so every optimal episode
// succeeds), exact EVFs, the planner's episodes from the four corners.
render::Figure temporal_on_map(const std::string& name, const std::string& map_name, const std::string& formula) {
  const GridDomain domain(load_shipped_map(map_name));
  const TaskFamily family(domain, RewardSpec::for_class(TaskClass::Discounted, domain.diameter()));
  const BaseTasks bases = named_boolean_tasks(domain.map());
  const EvfSource exact = learn_temporal_evfs(family, bases, LearnerKind::Exact, {});
  const MapTemporalScene s = map_temporal_scene(family, bases, formula, exact, "exact EVFs", TemporalAgent::Planner, domain.corner_starts());
  return scene_figure(name, s.title, s.scene);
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
