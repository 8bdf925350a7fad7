// compose: zero-shot composition of learned tables, either learned here for every task a map's
// generators produce (--all --learner L), or loaded from .npz files (--load ... --expr E).
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>

#include "output_options.hpp"
#include "algebra/task_lattice.hpp"
#include "cli_common.hpp"
#include "evf/rollouts.hpp"
#include "evf/evf_algebra.hpp"
#include "io/evf_file.hpp"
#include "io/model_set.hpp"
#include "evf/exact_solver.hpp"
#include "learn/learning.hpp"
#include "algebra/map_tasks.hpp"
#include "evf/verify.hpp"

namespace ta::cli {


namespace {

// The composed greedy policy's returns from every start against the task's optimum, as JSON.
nlohmann::ordered_json judged(const TaskFamily& family, const StartReturns& ev, const std::string& expr) {
  nlohmann::ordered_json j;
  j["expr"] = expr;
  j["starts"] = family.states();
  j["optimal_starts"] = ev.optimal_starts;
  j["mean_return"] = ev.mean_return;
  j["optimal_mean_return"] = ev.optimal_mean_return;
  j["failed_episodes"] = ev.failures;
  return j;
}

int compose_all(const GridMap& map, TaskClass c, LearnerKind kind, std::uint64_t seed, long steps, bool json) {
  const GridDomain domain(map);
  const TaskFamily family(domain, RewardSpec::for_class(c, domain.diameter()));
  const RewardSpec& spec = family.spec();
  const std::size_t n = domain.goal_count();
  const TaskLattice lattice = map_generators(map).lattice;
  std::vector<Task> to_learn;
  for (const auto& s : lattice.bases().sets) to_learn.push_back(boolean_task(s, spec));
  to_learn.push_back(task_sup(n, spec));
  // standard Q functions have no identity for the lower bound: learn it too
  if (kind == LearnerKind::Ql) to_learn.push_back(task_inf(n, spec));
  LearnerOptions opt;
  opt.seed = seed;
  opt.max_steps = steps;
  const LearnedTables learned = learn_tables(family, to_learn, kind, opt);
  const std::size_t k = lattice.bases().sets.size();
  const Evf& sup = learned.evfs[k];
  const Evf inf = kind == LearnerKind::Ql ? learned.evfs[k + 1] : inf_from_sup(family, sup);
  std::vector<const Evf*> bases;
  for (std::size_t i = 0; i < k; ++i) bases.push_back(&learned.evfs[i]);
  std::size_t all_optimal = 0, count = 0;
  for (const ComposedTaskCheck& c : check_composed_tasks(family, lattice, bases, sup, inf, goal_sets_to_check(lattice, seed))) {
    const std::string text = print_expr(c.expression.expr, lattice.bases().names);
    const auto j = judged(family, c.returns, text);
    all_optimal += c.optimal_everywhere(family.states());
    ++count;
    if (json) std::cout << j.dump() << "\n";
    else std::cout << text << ": " << j["optimal_starts"] << "/" << family.states() << " optimal starts, mean return "
                   << j["mean_return"] << " (optimal " << j["optimal_mean_return"] << ")\n";
  }
  nlohmann::ordered_json totals;
  totals["tasks"] = count;
  totals["all_optimal"] = all_optimal;
  totals["samples"] = learned.samples;
  totals["learner"] = learner_name(kind);
  totals["class"] = class_name(c);
  totals["learned_tables_converged"] = learned.converged;
  if (json) std::cout << nlohmann::ordered_json{{"totals", totals}}.dump() << "\n";
  else std::cout << all_optimal << " of " << count << " tasks optimal from every start; " << learned.samples << " samples\n";
  return kOk;
}

int compose_loaded(const std::vector<std::string>& files, const std::string& text, const std::string& out, bool json) {
  // one rule for every caller: the same walls, goal cells (in order), task class and rewards
  const io::ModelSet set = load_models(files);
  const std::vector<io::EvfModel>& models = set.models;
  const io::EvfModel& first = models.front();
  std::vector<std::string> names;
  for (const auto& m : models) names.push_back(m.task_name);
  const TaskExpr expr = parse_expr(text, names);
  const GridDomain domain(set.map);
  const TaskFamily family(domain, set.spec);
  const io::EvfModel* with_bounds = set.bounds ? &models[*set.bounds] : nullptr;
  const bool needs_bounds = expr.any_node([](const TaskExpr& e) { return e.op == Op::Not || e.op == Op::Xor || e.op == Op::Top || e.op == Op::Bottom; });
  if (!with_bounds && needs_bounds) throw UsageError("this expression needs Q_SUP and Q_INF, and no loaded file carries them");
  const Evf& sup = with_bounds ? *with_bounds->sup : first.q;
  const Evf& inf = with_bounds ? *with_bounds->inf : first.q;
  std::vector<const Evf*> bases;
  for (const auto& m : models) bases.push_back(&m.q);
  const Evf composed = compose(expr, bases, sup, inf);
  // the composed task itself: the same expression over the loaded tasks' rewards
  const Task task = evaluate(expr, TaskRewardAlgebra{domain.goal_count(), family.spec(), &set.tasks});
  const StartReturns ev = returns_from_every_start(family, task, composed.greedy_policy(), values_of_q(solve_q(family, task)));
  auto j = judged(family, ev, print_expr(expr, names));
  j["max_abs_error"] = max_abs_difference(composed.q, solve_evf(family, task).q);
  if (!out.empty()) {
    io::EvfModel m = first;
    m.task_name = "composed";
    std::vector<std::string> underlying;
    for (const auto& x : models) underlying.push_back("(" + x.task + ")");
    m.task = print_expr(expr, underlying);
    m.learner = "composed";
    m.samples = 0;
    for (const auto& x : models) m.samples += x.samples;
    m.q = composed;
    m.sup = sup;
    m.inf = inf;
    io::save_evf_model(out, m);
    j["out"] = out;
  }
  if (json) std::cout << j.dump() << "\n";
  else std::cout << j["expr"].get<std::string>() << ": " << j["optimal_starts"] << "/" << j["starts"] << " optimal starts, mean return "
                 << j["mean_return"] << " (optimal " << j["optimal_mean_return"] << "), max |Q - Q*| " << j["max_abs_error"] << "\n";
  return kOk;
}

}  // namespace

void register_compose(CLI::App& app, std::function<int()>& run) {
  struct Args {
    MapOptions map;
    std::string task_class = "dsp", learner, expr, out;
    std::vector<std::string> load;
    std::uint64_t seed = 1;
    long steps = 20'000'000;
    bool all = false, json = false;
  };
  auto args = std::make_shared<Args>();
  auto register_on = [&run, args](CLI::App* cmd) {
    args->map.add_to(*cmd, false);
    add_class_option(*cmd, args->task_class);
    cmd->add_option("--learner", args->learner, "with --all: exact, eql, ql, stream or model")
        ->check(CLI::IsMember({"exact", "eql", "ql", "stream", "model"}));
    cmd->add_option("--seed", args->seed, "random seed")->capture_default_str();
    cmd->add_option("--steps", args->steps, "environment step budget per learning run")->check(CLI::Range(1L, 2'000'000'000L))->capture_default_str();
    cmd->add_flag("--all", args->all, "learn the map's generators and Q_SUP, compose every task they generate (a seeded sample of 256 beyond 10 goals)");
    cmd->add_option("--load", args->load, "a saved model (.npz); repeat for several");
    cmd->add_option("--expr", args->expr, "with --load: the expression over the loaded models' names");
    cmd->add_option("--out", args->out, "with --load: save the composed EVF here")->check(options::output_file());
    cmd->add_flag("--json", args->json, "JSON lines");
    cmd->callback([&run, args] {
      run = [args] {
        if (args->all == !args->load.empty()) throw UsageError("give either --all (with a map and --learner) or --load FILE ... --expr EXPR");
        if (args->all) {
          if (!args->map.given()) throw UsageError("--all needs --map or --map-file");
          if (args->learner.empty()) throw UsageError("--all needs --learner");
          return compose_all(args->map.load(), class_from(args->task_class), learner_from(args->learner), args->seed, args->steps, args->json);
        }
        if (args->expr.empty()) throw UsageError("--load needs --expr");
        // the loaded files carry their own learner, map and class: options that would be ignored are refused
        if (!args->learner.empty() || args->map.given()) throw UsageError("--learner and --map apply to --all; the models given to --load carry their own");
        return compose_loaded(args->load, args->expr, args->out, args->json);
      };
    });
  };
  register_on(app.add_subcommand("compose", "zero-shot composition of learned EVFs: --all --learner L, or --load FILE ... --expr EXPR"));
  // the same command is also one of the experiments: `experiment compose ...`
  for (CLI::App* sub : app.get_subcommands([](CLI::App* a) { return a->get_name() == "experiment"; }))
    register_on(sub->add_subcommand("compose", "the compose command as an experiment (same options)"));
}

}  // namespace ta::cli
