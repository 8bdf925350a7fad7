// bench --only temporal: what a temporal task costs on office and Four Rooms (beyond the thesis,
// its section 6.1): compiling the formula, and judging each agent from every start against the
// product's oracle (the oracle's solve counted in), from EVFs learned once; medians.
#include <nlohmann/json.hpp>
#include <utility>

#include "bench_timing.hpp"
#include "problem/map_catalog.hpp"
#include "temporal/temporal_report.hpp"

namespace ta::cli {
namespace {

template <class F>
double median_ms(int runs, F&& f) { return median_seconds(runs, std::forward<F>(f)) * 1e3; }

nlohmann::ordered_json bench_one(const std::string& map_name, const std::string& formula, int runs) {
  const GridMap map = load_shipped_map(map_name);
  const GridDomain domain(map);
  const TaskFamily family(domain, RewardSpec::dsp(domain.diameter()));
  const BaseTasks bases = named_boolean_tasks(map);
  const EvfSource evfs = learn_temporal_evfs(family, bases, LearnerKind::Exact, {});
  std::size_t states = 0, optimal = 0;
  const double compile = median_ms(runs, [&] { states = compile_automaton(parse_formula(formula, bases.names), bases.sets, map.goals.size()).states; });
  auto judge = [&](TemporalAgent agent) {
    return median_ms(runs, [&] {
      const Automaton a = compile_automaton(parse_formula(formula, bases.names), bases.sets, map.goals.size());
      optimal = judge_temporal(family, bases, a, evfs, {agent}).scores.back().optimal_starts;
    });
  };
  nlohmann::ordered_json j;
  j["name"] = "temporal";
  j["map"] = map_name;
  j["formula"] = formula;
  j["automaton_states"] = states;
  j["starts"] = family.states();
  j["compile_ms"] = compile;
  j["judge_planner_ms"] = judge(TemporalAgent::Planner);
  j["planner_optimal_starts"] = optimal;
  j["judge_skill_machine_ms"] = judge(TemporalAgent::SkillMachine);
  j["runs"] = runs;
  return j;
}

}  // namespace

std::vector<nlohmann::ordered_json> bench_temporal(int runs) {
  return {bench_one("office", "(coffee then office) & never plant", runs), bench_one("office", "(A then B then C then D) & never plant", runs),
          bench_one("four-rooms", "F (T & !L) & F (L & !T) & never (T & L)", runs)};
}

}  // namespace ta::cli
