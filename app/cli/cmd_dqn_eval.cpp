// dqn eval and dqn q: composed networks judged against the oracle, and one network's values.
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli_common.hpp"
#include "dqn/dqn_eval.hpp"
#include "game_args.hpp"
#include "io/network_set_file.hpp"
#include "game/objects.hpp"

namespace ta::cli {
namespace {

struct EvalArgs {
  std::string setting = "dsp", expr;
  std::vector<std::string> load;
  bool all = false, generated = false, json = false, exact = false;
  long layouts = 1000;
  std::uint64_t seed = 1;
};

nlohmann::json number_or_null(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }

// The relaxed game: each task's composed policy on --layouts random layouts of --seed.
// --all: the 64 tasks Blue, Purple and Square generate; --generated: those the loaded networks do.
std::vector<std::string> tasks_of(const EvalArgs& a, const dqn::NetworkSet& set) {
  if (a.all) return dqn::all_game_tasks();
  if (a.generated) return set.generated_tasks();
  return {a.expr};
}

int eval_relaxed(const EvalArgs& a, dqn::NetworkSet& set) {
  StderrProgress progress("dqn eval: tasks played");
  const dqn::ComposedRelaxedResult r = dqn::evaluate_composed_relaxed(set, tasks_of(a, set),
                                                                      static_cast<std::size_t>(a.layouts), a.seed,
                                                                      [&progress](std::size_t done, std::size_t total) { progress(done, total); },
                                                                      a.exact ? dqn::ComposedValues::Exact : dqn::ComposedValues::Networks);
  for (std::size_t i = 0; i < r.tasks.size(); ++i) {
    const dqn::RelaxedScore& s = r.scores[i];
    nlohmann::json objects = nlohmann::json::array();
    for (std::size_t o : r.goals[i].members()) objects.push_back(game::object_name(o));
    nlohmann::ordered_json line{{"task", r.tasks[i]}, {"objects", objects}, {"optimal_fraction", number_or_null(s.optimal_fraction())},
                                {"mean_return_gap", s.layouts ? nlohmann::json(s.mean_return_gap) : nlohmann::json(nullptr)}, {"success_rate", number_or_null(s.success_rate())},
                                {"layouts", s.layouts}};
    if (a.json) std::cout << line.dump() << "\n";
    else std::cout << r.tasks[i] << ": success on " << s.successes << " of " << s.layouts << " layouts, optimal on " << s.optimal << ", mean return gap " << s.mean_return_gap << "\n";
  }
  nlohmann::ordered_json totals{{"tasks", r.tasks.size()}, {"optimal_fraction", number_or_null(r.optimal_fraction)}, {"mean_return_gap", r.mean_return_gap},
                                {"success_rate", number_or_null(r.success_rate)}};
  if (a.exact) totals["values"] = "exact";
  if (a.json) std::cout << nlohmann::ordered_json{{"totals", totals}}.dump() << "\n";
  else std::cout << "totals: " << totals.dump() << "\n";
  return kOk;
}

int eval(const EvalArgs& a) {
  const game::Setting setting = setting_from(a.setting);
  if (a.all + a.generated + !a.expr.empty() != 1) throw UsageError("dqn eval needs one of --expr EXPR, --all and --generated");
  if (a.exact && setting != game::Setting::Relaxed) throw UsageError("--exact is for --setting relaxed (in dsp and discounted the networks are judged against the oracle's own values)");
  dqn::NetworkSet set = game_networks(setting, a.load);
  if (setting == game::Setting::Relaxed) return eval_relaxed(a, set);
  const dqn::ComposedResult r = dqn::evaluate_composed(set, tasks_of(a, set));
  for (std::size_t i = 0; i < r.tasks.size(); ++i) {
    const dqn::TableScore& s = r.scores[i];
    nlohmann::json objects = nlohmann::json::array();
    for (std::size_t o : r.goals[i].members()) objects.push_back(game::object_name(o));
    nlohmann::ordered_json line{{"task", r.tasks[i]}, {"objects", objects}, {"optimal_fraction", s.policy.optimal_fraction()},
                                {"mean_return_gap", s.policy.mean_return_gap}, {"success_rate", number_or_null(s.success)}, {"evf_error_max", s.evf_error_max()}};
    if (a.json) std::cout << line.dump() << "\n";
    else std::cout << r.tasks[i] << ": optimal from " << s.policy.optimal_starts << " of " << s.policy.starts << " starts, mean return gap " << s.policy.mean_return_gap
                   << ", EVF error " << s.evf_error_max() << "\n";
  }
  nlohmann::ordered_json totals{{"tasks", r.tasks.size()}, {"optimal_fraction", r.optimal_fraction}, {"mean_return_gap", r.mean_return_gap},
                                {"success_rate", number_or_null(r.success_rate)}};
  if (a.json) std::cout << nlohmann::ordered_json{{"totals", totals}}.dump() << "\n";
  else std::cout << "totals: " << totals.dump() << "\n";
  return kOk;
}

struct QArgs {
  std::string load, state, goal;
  bool json = false;
};

int q_values(const QArgs& a) {
  io::SavedNetwork saved = file_errors_are_usage([&] { return io::load_network(a.load); });
  const auto object = game::parse_object(a.goal);
  if (!object) throw UsageError("unknown object '" + a.goal + "'; objects: " + game::object_names());
  const Cell cell = parse_cell(a.state);
  const dqn::GameInputs inputs(saved.network.architecture().input.at(1));
  nn::Tensor<float> x = inputs.batch(1);
  const auto& cells = game::free_cells();
  inputs.write(x, 0, static_cast<std::size_t>(std::find(cells.begin(), cells.end(), cell) - cells.begin()), *object);
  const nn::Tensor<float>& q = saved.network.infer(x);
  const std::vector<double> values(q.data.begin(), q.data.end());
  if (a.json) std::cout << nlohmann::json{{"q", values}}.dump() << "\n";
  else
    for (std::size_t i = 0; i < values.size(); ++i) std::cout << game::game_action_name(static_cast<int>(i)) << " " << values[i] << "\n";
  return kOk;
}

}  // namespace

void register_dqn_eval(CLI::App& dqn, std::function<int()>& run) {
  auto args = std::make_shared<EvalArgs>();
  auto* e = dqn.add_subcommand("eval", "compose the base networks zero-shot and judge every task against the exact oracle (returns from every start, EVF error)");
  e->add_option("--setting", args->setting, "dsp, discounted or relaxed")->capture_default_str();
  e->add_option("--load", args->load, "network files (default: the shipped Blue, Purple, Square and SUP of the setting)");
  e->add_option("--expr", args->expr, "a task: an expression over Blue, Purple, Beige, Square, Circle");
  e->add_flag("--all", args->all, "all 64 tasks that Blue, Purple and Square generate");
  e->add_flag("--generated", args->generated, "every task the loaded networks generate, as minimal expressions over their tasks (16 for Blue, Square and SUP)");
  e->add_option("--layouts", args->layouts, "relaxed: random layouts to play")->check(CLI::Range(1L, 1'000'000L))->capture_default_str();
  e->add_option("--seed", args->seed, "relaxed: the layouts' seed")->capture_default_str();
  e->add_flag("--exact", args->exact, "relaxed: compose the oracle's exact EVFs of the networks' tasks (under their rewards) instead of the networks: the ceiling zero-shot composition has in this game");
  e->add_flag("--json", args->json, "one JSON line per task, then the totals");
  e->callback([&run, args] { run = [args] { return eval(*args); }; });

  auto qa = std::make_shared<QArgs>();
  auto* q = dqn.add_subcommand("q", "one network's values for the fixed layout's picture with the player at --state and --goal's goal image");
  q->add_option("--load", qa->load, "the network (.npz)")->required();
  q->add_option("--state", qa->state, "the player's cell 'row,col'")->required();
  q->add_option("--goal", qa->goal, "the goal object: " + game::object_names())->required();
  q->add_flag("--json", qa->json, "{\"q\": [...]}");
  q->callback([&run, qa] { run = [qa] { return q_values(*qa); }; });
}

}  // namespace ta::cli
