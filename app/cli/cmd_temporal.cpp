// temporal: a temporal task (a formula over the map's base tasks) solved zero-shot from the base
// EVFs by the planner and the skill machine, each judged from every start against the exact
// product of the map and the formula's automaton; `temporal automaton` prints the automaton.
#include <iostream>
#include <nlohmann/json.hpp>

#include "algebra/task_lattice.hpp"
#include "cli_common.hpp"
#include "game/objects.hpp"
#include "game_args.hpp"
#include "io/model_set.hpp"
#include "temporal/game_temporal.hpp"
#include "temporal/relaxed_temporal.hpp"

namespace ta::cli {
namespace {

// The base tasks a formula reads, their goals and the goals' names.
struct Vocabulary {
  std::vector<std::string> names;
  std::vector<GoalSet> sets;
  std::vector<std::string> goal_names;
};

nlohmann::ordered_json automaton_json(const Automaton& a, const Vocabulary& v, const std::vector<std::optional<TaskExpr>>& skills) {
  nlohmann::ordered_json j;
  j["states"] = a.states;
  j["initial"] = a.initial;
  j["accepting"] = nlohmann::json::array();
  j["rejecting"] = nlohmann::json::array();
  for (std::size_t q = 0; q < a.states; ++q) {
    if (a.accepting[q]) j["accepting"].push_back(q);
    if (a.rejecting[q]) j["rejecting"].push_back(q);
  }
  j["transitions"] = nlohmann::json::array();
  for (std::size_t q = 0; q < a.states; ++q)
    if (!a.terminal(q))
      for (std::size_t g = 0; g < a.goals; ++g) j["transitions"].push_back({{"from", q}, {"goal", v.goal_names[g]}, {"to", a.step(q, g)}});
  j["skills"] = nlohmann::json::array();
  for (std::size_t q = 0; q < skills.size(); ++q)
    if (skills[q]) j["skills"].push_back({{"state", q}, {"expr", print_expr(*skills[q], v.names)}});
  return {{"automaton", j}};
}

void print_automaton(const Automaton& a, const Vocabulary& v) {
  std::cout << "automaton: " << a.states << " states, initial " << a.initial << "\n";
  for (std::size_t q = 0; q < a.states; ++q) {
    std::cout << "  state " << q << (a.accepting[q] ? " (success)" : a.rejecting[q] ? " (failure)" : "") << "\n";
    if (a.terminal(q)) continue;
    for (std::size_t t = 0; t < a.states; ++t) {
      const GoalSet goals = a.goals_between(q, t);
      if (goals.empty()) continue;
      std::cout << "    -> " << t << " on";
      for (std::size_t g : goals.members()) std::cout << " " << v.goal_names[g];
      std::cout << "\n";
    }
  }
}

Vocabulary map_vocabulary(const GridMap& map) {
  const BaseTasks b = named_boolean_tasks(map);
  Vocabulary v{b.names, b.sets, {}};
  for (std::size_t g = 0; g < map.goals.size(); ++g) v.goal_names.push_back(map.goal_label(g));
  if (v.names.empty()) throw UsageError("map " + map.name + " names no Boolean base task: a formula has nothing to read");
  return v;
}

Vocabulary game_vocabulary() {
  Vocabulary v{game::predicate_names(), game::predicate_goals(), {}};
  for (std::size_t o = 0; o < game::kObjects; ++o) v.goal_names.push_back(game::object_name(o));
  return v;
}

struct TemporalArgs {
  MapOptions map;
  std::string task_class = "dsp", task, agent = "all", learner = "exact", game, setting = "dsp";
  std::vector<std::string> load;
  std::uint64_t seed = 1;
  bool json = false, exact = false, learner_given = false, class_given = false;
  long layouts = 1000;
};

std::vector<TemporalAgent> agents_of(const TemporalArgs& args) {
  std::vector<TemporalAgent> agents;
  if (args.agent != "skill-machine") agents.push_back(TemporalAgent::Planner);
  if (args.agent != "planner") agents.push_back(TemporalAgent::SkillMachine);
  return agents;
}

void print_report(const TemporalReport& r, const Vocabulary& v, bool json) {
  for (const AgentScore& s : r.scores) {
    if (json) {
      nlohmann::ordered_json j;
      j["agent"] = s.agent;
      j["starts"] = s.starts;
      j["optimal_starts"] = s.optimal_starts;
      j["success_starts"] = s.success_starts;
      j["mean_return"] = s.mean_return;
      j["optimal_mean_return"] = s.optimal_mean_return;
      j["mean_return_gap"] = s.mean_return_gap;
      j["returns"] = s.returns;
      std::cout << j.dump() << "\n";
    } else {
      std::cout << s.agent << ": optimal from " << s.optimal_starts << " of " << s.starts << " starts, success from " << s.success_starts
                << ", mean return " << s.mean_return << " (optimal " << s.optimal_mean_return << ", gap " << s.mean_return_gap << ")\n";
    }
  }
  if (json) std::cout << automaton_json(r.automaton, v, r.skills).dump() << "\n";
  else print_automaton(r.automaton, v);
}

int print_game_or_map_automaton(const TemporalArgs& args) {
  Vocabulary v;
  if (!args.game.empty()) {
    v = game_vocabulary();
  } else {
    if (!args.map.given()) throw UsageError("temporal automaton: give --map, --map-file or --game");
    v = map_vocabulary(args.map.load());
  }
  const Automaton a = compile_automaton(parse_formula(args.task, v.names), v.sets, v.goal_names.size());
  if (args.json) std::cout << automaton_json(a, v, {}).dump() << "\n";
  else print_automaton(a, v);
  return kOk;
}

// The formula over saved models' names (--load): their own map, class and rewards; Q̄_SUP from
// the first model that carries the bounds.
int judge_loaded(const TemporalArgs& args) {
  if (args.map.given() || args.learner_given || args.class_given)
    throw UsageError("temporal: --load takes the map, class and learner of its files: give no --map, --class or --learner");
  const io::ModelSet set = load_models(args.load);
  if (!set.bounds) throw UsageError("temporal: the planner and the skill machine need Q̄_SUP, and no loaded file carries it (save models with their bounds)");
  Vocabulary v;
  std::vector<Evf> bases;
  for (std::size_t i = 0; i < set.models.size(); ++i) {
    const std::optional<GoalSet> goals = desired_goals(set.tasks[i], set.spec);
    if (!goals) throw UsageError(set.paths[i] + ": its task '" + set.models[i].task + "' is not a Boolean task (a temporal formula reads goal sets)");
    v.names.push_back(set.models[i].task_name);
    v.sets.push_back(*goals);
    bases.push_back(set.models[i].q);
  }
  for (std::size_t g = 0; g < set.map.goals.size(); ++g) v.goal_names.push_back(set.map.goal_label(g));
  const GridDomain domain(set.map);
  const TaskFamily family(domain, set.spec);
  const Automaton a = compile_automaton(parse_formula(args.task, v.names), v.sets, set.map.goals.size());
  const EvfSource evfs = table_source(family, std::move(bases), *set.models[*set.bounds].sup);
  print_report(judge_temporal(family, BaseTasks{v.names, v.sets}, a, evfs, agents_of(args)), v, args.json);
  return kOk;
}

int judge_on_map(const TemporalArgs& args) {
  if (args.task.empty()) throw UsageError("temporal: give --task FORMULA");
  if (!args.load.empty()) return judge_loaded(args);
  if (!args.map.given()) throw UsageError("temporal: give --map, --map-file or --load (the object game: taskalgebra-cli dqn temporal)");
  const GridMap map = args.map.load();
  const Vocabulary v = map_vocabulary(map);
  const GridDomain domain(map);
  const TaskFamily family(domain, RewardSpec::for_class(class_from(args.task_class), domain.diameter()));
  const Automaton a = compile_automaton(parse_formula(args.task, v.names), v.sets, map.goals.size());
  LearnerOptions opt;
  opt.seed = args.seed;
  const EvfSource evfs = learn_temporal_evfs(family, BaseTasks{v.names, v.sets}, learner_from(args.learner), opt);
  print_report(judge_temporal(family, BaseTasks{v.names, v.sets}, a, evfs, agents_of(args)), v, args.json);
  return kOk;
}

// The relaxed game: --layouts seeded random layouts, each judged against its own product.
int judge_relaxed(const TemporalArgs& args) {
  compile_game_automaton(args.task);  // a refused formula refused before the networks load
  std::optional<dqn::NetworkSet> set;
  if (!args.exact) set.emplace(game_networks(game::Setting::Relaxed, args.load));
  const BoardValueSource values = args.exact ? exact_board_values() : network_board_values(*set);
  StderrProgress progress("dqn temporal: layouts judged");
  const TemporalReport r = judge_relaxed_temporal(args.task, values, agents_of(args), static_cast<std::size_t>(args.layouts), args.seed,
                                                  [&progress](std::size_t done, std::size_t total) { progress(done, total); });
  print_report(r, game_vocabulary(), args.json);
  return kOk;
}

int judge_in_game(const TemporalArgs& args) {
  const game::Setting setting = setting_from(args.setting);
  if (args.exact && !args.load.empty()) throw UsageError("dqn temporal: --exact acts from the oracle's EVFs, --load from networks: give one");
  if (setting == game::Setting::Relaxed) return judge_relaxed(args);
  const game::GameOracle oracle(setting);
  compile_game_automaton(args.task);  // a refused formula refused before the networks load
  std::optional<dqn::NetworkSet> set;
  if (!args.exact) set.emplace(game_networks(setting, args.load));
  const EvfSource evfs = args.exact ? exact_game_source(oracle) : network_source(*set, oracle);
  print_report(judge_game_temporal(oracle, args.task, evfs, agents_of(args)), game_vocabulary(), args.json);
  return kOk;
}

}  // namespace

void register_dqn_temporal(CLI::App& dqn, std::function<int()>& run) {
  auto args = std::make_shared<TemporalArgs>();
  auto* cmd = dqn.add_subcommand("temporal",
      "a temporal task in the object game (a formula over Blue, Purple, Beige, Square, Circle) solved zero-shot from the "
      "networks (or the exact EVFs) by the planner and the skill machine, judged from the fixed layout's 58 starts "
      "(relaxed: on --layouts random layouts, a start each) against the exact product; the lines of taskalgebra-cli temporal");
  cmd->add_option("--setting", args->setting, "dsp, discounted or relaxed")->check(CLI::IsMember({"dsp", "discounted", "relaxed"}))->capture_default_str();
  cmd->add_option("--task", args->task, "the formula, e.g. '(Blue & Square then Circle) & never Beige'")->required();
  cmd->add_option("--agent", args->agent, "planner, skill-machine or all")->check(CLI::IsMember({"planner", "skill-machine", "all"}))->capture_default_str();
  cmd->add_option("--load", args->load, "network .npz files (a SUP network and base networks); default: the setting's shipped ones");
  cmd->add_flag("--exact", args->exact, "act from the oracle's exact EVFs instead of networks");
  cmd->add_option("--layouts", args->layouts, "relaxed: the random layouts judged (each against its own product)")->check(CLI::Range(1L, 100'000L))->capture_default_str();
  cmd->add_option("--seed", args->seed, "relaxed: the layouts' seed")->capture_default_str();
  cmd->add_flag("--json", args->json, "JSON lines");
  cmd->callback([&run, args] { run = [args] { return judge_in_game(*args); }; });
}

void register_temporal(CLI::App& app, std::function<int()>& run) {
  auto args = std::make_shared<TemporalArgs>();
  auto* cmd = app.add_subcommand("temporal",
      "a temporal task (LTL over the events of ending base tasks at goals: X F G U, next eventually always until, "
      "A then B, never A, with | & ^ !) solved zero-shot from the base EVFs by the planner and the skill machine, "
      "each judged from every start against the exact product of the map and the formula's automaton; one JSON line "
      "per agent (the oracle first), then the automaton");
  args->map.add_to(*cmd, false);
  add_class_option(*cmd, args->task_class);
  cmd->add_option("--task", args->task, "the formula, e.g. '(coffee then office) & never plant'");
  cmd->add_option("--agent", args->agent, "planner, skill-machine or all")->check(CLI::IsMember({"planner", "skill-machine", "all"}))->capture_default_str();
  cmd->add_option("--learner", args->learner, "the base EVFs: exact, eql or model")->check(CLI::IsMember({"exact", "eql", "model"}))->capture_default_str();
  cmd->add_option("--seed", args->seed, "the learner's seed")->capture_default_str();
  cmd->add_option("--load", args->load, "saved models (.npz, one per base task, one with Q_SUP and Q_INF) instead of --map and --learner; the formula reads their names");
  cmd->add_flag("--json", args->json, "JSON lines");
  auto* automaton = cmd->add_subcommand("automaton", "print the formula's automaton: its states and, per goal (a map's goal, a game's object), where each goes");
  auto* on_map = automaton->add_option("--map", args->map.name, "a shipped map");
  automaton->add_option("--map-file", args->map.file, "a map file")->excludes(on_map);
  automaton->add_option("--game", args->game, "the object game's predicates instead of a map: dsp, discounted or relaxed")
      ->check(CLI::IsMember({"dsp", "discounted", "relaxed"}));
  automaton->add_option("--task", args->task, "the formula")->required();
  automaton->add_flag("--json", args->json, "one line of JSON");
  cmd->require_subcommand(0, 1);
  automaton->callback([&run, args] { run = [args] { return print_game_or_map_automaton(*args); }; });
  cmd->callback([&run, args, automaton, cmd] {
    args->learner_given = cmd->count("--learner") > 0;
    args->class_given = cmd->count("--class") > 0;
    if (!automaton->parsed()) run = [args] { return judge_on_map(*args); };
  });
}

}  // namespace ta::cli
