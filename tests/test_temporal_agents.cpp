// Temporal tasks acted on from EVFs, judged by the exact product of the map and the automaton:
// with exact EVFs on a deterministic map the planner is optimal from every start; the skill
// machine succeeds wherever the oracle does; learned EVFs come close.
#include <doctest/doctest.h>

#include "problem/map_catalog.hpp"
#include "temporal/temporal_report.hpp"

using namespace ta;

namespace {

TemporalReport judged(const std::string& map, TaskClass c, const std::string& formula, LearnerKind learner = LearnerKind::Exact) {
  const GridMap m = load_shipped_map(map);
  const GridDomain domain(m);
  const TaskFamily family(domain, RewardSpec::for_class(c, domain.diameter()));
  const BaseTasks b = named_boolean_tasks(m);
  const Automaton a = compile_automaton(parse_formula(formula, b.names), b.sets, m.goals.size());
  LearnerOptions opt;
  opt.seed = 1;
  return judge_temporal(family, b, a, learn_temporal_evfs(family, b, learner, opt), {TemporalAgent::Planner, TemporalAgent::SkillMachine});
}

}  // namespace

TEST_CASE("exact EVFs, slip 0: the planner's return is the oracle's from every start, and the skill machine succeeds wherever the oracle does") {
  const std::vector<std::pair<std::string, std::vector<std::string>>> tasks{
      {"office",
       {"(coffee then office) & never plant", "(mail then office) & never plant", "((coffee then mail then office) | (mail then coffee then office)) & never plant",
        "(A then B then C then D) & never plant"}},
      {"four-rooms", {"T then L", "(T & !L) then (L & !T)", "!L until (T & !L)", "F (T & !L) & F (L & !T) & never (T & L)"}},
      {"four-rooms-40", {"B0 then B1", "(B2 then B3) & never (B0 & B1)"}},
      {"xy-plane", {"Left then Right", "(Top then Down) & never (Left & Right)"}},
  };
  for (const auto& [map, formulas] : tasks)
    for (TaskClass c : {TaskClass::Dsp, TaskClass::Discounted})
      for (const std::string& f : formulas) {
        CAPTURE(map);
        CAPTURE(std::string(class_name(c)));
        CAPTURE(f);
        const TemporalReport r = judged(map, c, f);
        REQUIRE(r.scores.size() == 3);
        const AgentScore &oracle = r.scores[0], &planner = r.scores[1], &skills = r.scores[2];
        CHECK(oracle.optimal_starts == oracle.starts);
        CHECK(planner.optimal_starts == planner.starts);
        for (std::size_t s = 0; s < oracle.starts; ++s) CHECK(planner.returns[s] == doctest::Approx(oracle.returns[s]).epsilon(1e-9));
        CHECK(skills.success_starts >= oracle.success_starts);
        CHECK(skills.mean_return <= oracle.mean_return + 1e-9);  // nothing beats the oracle
        // discounted: failure pays 0, so the optimum always succeeds; dsp: a long task can be worth
        // less than failing at once (r_U - 0.1 per step against r_∅), and the optimum fails fast
        if (c == TaskClass::Discounted) CHECK(oracle.success_starts == oracle.starts);
      }
}

TEST_CASE("the office's coffee task: the skill machine takes the nearest coffee, the planner the one on the way, and loses return for it") {
  const TemporalReport r = judged("office", TaskClass::Dsp, "(coffee then office) & never plant");
  const AgentScore &oracle = r.scores[0], &skills = r.scores[2];
  CHECK(skills.optimal_starts < oracle.starts);  // some starts have a nearer coffee farther from the office
  CHECK(skills.mean_return_gap > 0);
  REQUIRE(r.skills.size() == r.automaton.states);
  CHECK(r.skills[r.automaton.initial]);
}

TEST_CASE("learned EVFs (extended Q-learning, the model learner; Four Rooms, office): the planner is optimal from at least 99% of starts") {
  for (LearnerKind learner : {LearnerKind::Eql, LearnerKind::Model})
    for (TaskClass c : {TaskClass::Dsp, TaskClass::Discounted})
      for (const auto& [map, formula] : {std::pair{"four-rooms", "(T & !L) then (L & !T)"}, std::pair{"office", "(coffee then office) & never plant"}}) {
        CAPTURE(map);
        CAPTURE(std::string(class_name(c)));
        const TemporalReport r = judged(map, c, formula, learner);
        const AgentScore& planner = r.scores[1];
        CHECK(planner.optimal_starts >= 0.99 * static_cast<double>(planner.starts));
      }
}

TEST_CASE("an episode played through the product earns what policy evaluation says, from every start") {
  const GridMap m = load_shipped_map("office");
  const GridDomain domain(m);
  const TaskFamily family(domain, RewardSpec::for_class(TaskClass::Dsp, domain.diameter()));
  const BaseTasks b = named_boolean_tasks(m);
  const Automaton a = compile_automaton(parse_formula("(mail then office) & never plant", b.names), b.sets, m.goals.size());
  const ProductTask task(family, a);
  const ProductTask::Solution oracle = task.solve();
  const ProductTask::Evaluation values = task.evaluate(oracle.action);
  for (std::size_t s = 0; s < family.states(); ++s) {
    const ProductTask::Episode e = task.play(oracle.action, s, 10'000);
    CHECK(e.ret == doctest::Approx(values.value[task.index(s, a.initial)]).epsilon(1e-12));
    CHECK((e.success || e.failure));
    CHECK(e.success == (values.success[task.index(s, a.initial)] > 0.5));
    CHECK(e.states.size() == e.automaton.size());
  }
}
