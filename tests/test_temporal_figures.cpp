// The temporal figures' data: episodes split where the automaton moves, each stretch in its
// state's colour; the animation's frames walk the episodes and light the states they stand in.
#include <doctest/doctest.h>

#include "problem/map_catalog.hpp"
#include "temporal_views.hpp"

using namespace ta;

TEST_CASE("a temporal episode: one path per automaton state walked, joined at the event's goal, the last stopped on success") {
  const GridDomain domain(load_shipped_map("office"));
  const TaskFamily family(domain, RewardSpec::for_class(TaskClass::Discounted, domain.diameter()));
  const std::vector<std::size_t> starts = domain.corner_starts();
  const BaseTasks bases = named_boolean_tasks(domain.map());
  const figures::MapTemporalScene s = figures::map_temporal_scene(family, bases, "(coffee then office) & never plant", learn_temporal_evfs(family, bases, LearnerKind::Exact, {}),
                                                                  "exact EVFs", TemporalAgent::Planner, starts);
  REQUIRE(s.scene.episodes.size() == starts.size());
  for (const ProductTask::Episode& e : s.scene.episodes) {
    CHECK(e.success);
    const std::vector<render::Path> paths = figures::temporal_paths(e, domain, s.scene.automaton);
    REQUIRE(paths.size() == 3);  // looking for coffee, carrying it, and the success state on the office
    CHECK(paths[0].color == render::automaton_state_color(s.scene.automaton, e.automaton.front()));
    CHECK(paths[0].cells.back() == paths[1].cells.front());  // the event leaves the agent where it is
    CHECK(paths[2].cells.size() == 1);
    CHECK(paths[2].stopped);
    CHECK(domain.goal_of(e.states.back()) == domain.map().goal_by_letter('o'));  // the office
  }
  CHECK(s.title == "(coffee then office) ∧ never plant on office (discounted, exact EVFs)");
}

TEST_CASE("the animation: a frame per step of the longest episode, each agent's state lit, the paths growing") {
  const GridDomain domain(load_shipped_map("four-rooms"));
  const TaskFamily family(domain, RewardSpec::for_class(TaskClass::Dsp, domain.diameter()));
  const std::vector<std::size_t> starts{domain.corner_starts().front()};
  const BaseTasks bases = named_boolean_tasks(domain.map());
  const figures::MapTemporalScene s =
      figures::map_temporal_scene(family, bases, "T then L", learn_temporal_evfs(family, bases, LearnerKind::Exact, {}), "exact EVFs", TemporalAgent::Planner, starts);
  const ProductTask::Episode& e = s.scene.episodes.at(0);
  const std::vector<render::Figure> frames = figures::scene_frames("trajectories", s.title, s.scene, domain);
  CHECK(frames.size() == e.states.size());
  const std::vector<render::Path> first = figures::temporal_paths(e, domain, s.scene.automaton, 0);
  REQUIRE(first.size() == 1);
  CHECK(first[0].cells.size() == 1);
  CHECK(first[0].head);
  const std::vector<render::Path> all = figures::temporal_paths(e, domain, s.scene.automaton);
  std::size_t cells = 0;
  for (const render::Path& p : all) cells += p.cells.size();
  CHECK(cells == e.states.size());  // every step in one stretch; an event's goal ends one and starts the next
}
