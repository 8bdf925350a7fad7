// learn: learn one task's EVF (and Q̄_SUP, from which Q̄_INF follows) and save it as .npz.
#include <iostream>
#include <nlohmann/json.hpp>

#include "output_options.hpp"
#include "cli_common.hpp"
#include "io/evf_file.hpp"
#include "evf/exact_solver.hpp"
#include "learn/learning.hpp"
#include "algebra/map_tasks.hpp"

namespace ta::cli {

LearnerKind learner_from(const std::string& value) {
  auto k = parse_learner(value);
  if (!k) throw UsageError("unknown learner '" + value + "'; expected exact, eql, ql, stream or model");
  return *k;
}

void register_learn(CLI::App& app, std::function<int()>& run) {
  struct Args {
    MapOptions map;
    std::string task, name, task_class = "dsp", learner, out;
    std::uint64_t seed = 1;
    long steps = 20'000'000;
  };
  auto args = std::make_shared<Args>();
  auto* cmd = app.add_subcommand("learn",
      "learn the EVF of a task (an expression over the map's named tasks) together with Q_SUP (Q_INF follows "
      "from it), until every entry is within 1e-5 of the exact table or the step budget is spent, and save an .npz");
  args->map.add_to(*cmd, true);
  cmd->add_option("--task", args->task, "the task, e.g. T or 'T & !L'")->required();
  cmd->add_option("--name", args->name, "its name in expressions (default: --task when that is a single name)");
  add_class_option(*cmd, args->task_class);
  cmd->add_option("--learner", args->learner, "exact, eql, stream or model")->required()
      ->check(CLI::IsMember({"exact", "eql", "ql", "stream", "model"}));
  cmd->add_option("--seed", args->seed, "random seed")->capture_default_str();
  cmd->add_option("--steps", args->steps, "environment step budget (per run)")->check(CLI::Range(1L, 2'000'000'000L))->capture_default_str();
  cmd->add_option("--out", args->out, "the .npz file to write")->required()->check(options::output_file());
  cmd->callback([&run, args] {
    run = [args] {
      const GridMap map = args->map.load();
      const LearnerKind kind = learner_from(args->learner);
      if (kind == LearnerKind::Ql)
        throw UsageError("ql learns a standard Q function, which cannot be composed into other tasks; use exact, eql, stream or model");
      const std::string name = args->name.empty() ? args->task : args->name;
      if (!is_valid_task_name(name)) throw UsageError("'" + name + "' is not a valid task name; give --name NAME for a composite task");
      const GridDomain domain(map);
      const TaskFamily family(domain, RewardSpec::for_class(class_from(args->task_class), domain.diameter()));
      const MapTasks named(map, family.spec());
      const TaskExpr expr = named.parse(args->task);
      const Task task = named.task_of(expr);
      LearnerOptions opt;
      opt.seed = args->seed;
      opt.max_steps = args->steps;
      const LearnedTables learned = learn_tables(family, {task, task_sup(domain.goal_count(), family.spec())}, kind, opt);
      io::EvfModel m;
      m.map_text = write_map(map);
      m.task_name = name;
      m.task = print_expr(expr, named.names);
      m.spec = family.spec();
      m.learner = learner_name(kind);
      m.seed = args->seed;
      m.samples = learned.samples;
      m.q = learned.evfs[0];
      m.sup = learned.evfs[1];
      m.inf = inf_from_sup(family, *m.sup);
      io::save_evf_model(args->out, m);
      nlohmann::ordered_json j;
      j["out"] = args->out;
      j["task"] = m.task;
      j["name"] = name;
      j["learner"] = m.learner;
      j["samples"] = learned.samples;
      j["converged"] = learned.converged;
      j["max_abs_error"] = max_abs_difference(m.q.q, solve_evf(family, task).q);
      std::cout << j.dump() << "\n";
      return kOk;
    };
  });
}

}  // namespace ta::cli
