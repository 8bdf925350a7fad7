// experiment: the thesis's sample-complexity experiments (progress on stderr).
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>

#include "boolean_table.hpp"
#include "cli_common.hpp"
#include "exact_solver.hpp"
#include "map_catalog.hpp"
#include "model_learner.hpp"
#include "tabular_learner.hpp"

namespace ta::cli {

namespace {

struct MeanSd {
  double mean = 0, sd = 0;
};

MeanSd mean_sd(const std::vector<double>& x) {
  MeanSd m;
  for (double v : x) m.mean += v / static_cast<double>(x.size());
  for (double v : x) m.sd += (v - m.mean) * (v - m.mean) / static_cast<double>(x.size() > 1 ? x.size() - 1 : 1);
  m.sd = std::sqrt(m.sd);
  return m;
}

// Thesis Fig. 4.5 with the reference protocol (epsilon 1, alpha 1, gamma 1, goal reward 1, step
// reward -0.01, converged when every entry is within 1e-5 of the exact table, checked every step).
int samples(int runs, std::uint64_t seed, bool json) {
  const GridMap map = load_shipped_map("four-rooms");
  const GridDomain domain(map);
  const TaskFamily family(domain, RewardSpec::dsp(domain.diameter(), -0.01, -0.01, 1.0));
  const TaskLattice lattice(domain.goal_count(), named_boolean_tasks(map));
  const auto tasks = lattice.enumerate();
  const std::size_t n = tasks.size();
  // per learner: runs x tasks steps to converge
  std::vector<std::vector<double>> eql(static_cast<std::size_t>(runs), std::vector<double>(n)), ql = eql, model = eql;
  for (int r = 0; r < runs; ++r) {
    for (std::size_t t = 0; t < n; ++t) {
      const Task task = boolean_task(tasks[t].goals, family.spec());
      const Evf exact = solve_evf(family, task);
      const auto q = solve_q(family, task);
      LearnerOptions o;
      o.seed = seed + static_cast<std::uint64_t>(r) * 1000 + t;
      o.target = &exact.q;
      ExtendedQLearning e(family, task, o);
      const auto pe = e.step(50'000'000);
      o.target = &q;
      QLearning s(family, task, o);
      const auto ps = s.step(50'000'000);
      o.target = &exact.q;
      ModelBasedExtendedLearner m(family, {task}, o);
      const auto pm = m.step(50'000'000);
      if (!pe.converged || !ps.converged || !pm.converged) throw std::runtime_error("a learner did not converge within 5e7 steps");
      model[static_cast<std::size_t>(r)][t] = static_cast<double>(pm.steps);
      eql[static_cast<std::size_t>(r)][t] = static_cast<double>(pe.steps);
      ql[static_cast<std::size_t>(r)][t] = static_cast<double>(ps.steps);
    }
    std::cerr << "samples: run " << r + 1 << "/" << runs << " done\n";
  }
  // cumulative samples after learning the first k tasks, mean ± sd over runs
  auto curve = [&](const std::vector<std::vector<double>>& x) {
    nlohmann::ordered_json c = nlohmann::json::array();
    std::vector<double> cum(static_cast<std::size_t>(runs), 0.0);
    for (std::size_t t = 0; t < n; ++t) {
      for (int r = 0; r < runs; ++r) cum[static_cast<std::size_t>(r)] += x[static_cast<std::size_t>(r)][t];
      const MeanSd m = mean_sd(cum);
      c.push_back({{"tasks", t + 1}, {"mean", m.mean}, {"sd", m.sd}});
    }
    return c;
  };
  auto per_task_mean = [&](const std::vector<std::vector<double>>& x) {
    double total = 0;
    for (const auto& run : x)
      for (double v : run) total += v;
    return total / static_cast<double>(runs * static_cast<int>(n));
  };
  nlohmann::ordered_json j;
  j["experiment"] = "samples";
  j["map"] = map.name;
  j["runs"] = runs;
  j["tasks"] = n;
  j["eql_mean_samples_per_task"] = per_task_mean(eql);
  j["ql_mean_samples_per_task"] = per_task_mean(ql);
  j["model_mean_samples_per_task"] = per_task_mean(model);
  j["ratio"] = per_task_mean(eql) / per_task_mean(ql);
  j["eql_cumulative"] = curve(eql);
  j["ql_cumulative"] = curve(ql);
  j["model_cumulative"] = curve(model);
  j["per_task"] = nlohmann::json::array();
  for (std::size_t t = 0; t < n; ++t) {
    std::vector<double> a, b, c;
    for (int r = 0; r < runs; ++r) {
      a.push_back(eql[static_cast<std::size_t>(r)][t]);
      b.push_back(ql[static_cast<std::size_t>(r)][t]);
      c.push_back(model[static_cast<std::size_t>(r)][t]);
    }
    j["per_task"].push_back({{"expression", print_expr(tasks[t].expression.expr, lattice.bases().names)},
                             {"eql_mean", mean_sd(a).mean}, {"eql_sd", mean_sd(a).sd},
                             {"ql_mean", mean_sd(b).mean}, {"ql_sd", mean_sd(b).sd},
                             {"model_mean", mean_sd(c).mean}, {"model_sd", mean_sd(c).sd}});
  }
  if (json) {
    std::cout << j.dump() << "\n";
  } else {
    std::cout << "Four Rooms, all 16 tasks, " << runs << " runs each (reference protocol)\n"
              << "extended Q-learning: " << j["eql_mean_samples_per_task"].get<double>() << " steps per task\n"
              << "standard Q-learning: " << j["ql_mean_samples_per_task"].get<double>() << " steps per task\n"
              << "model-based extended: " << j["model_mean_samples_per_task"].get<double>() << " steps per task\n"
              << "ratio: " << j["ratio"].get<double>() << "\n";
  }
  return kOk;
}

}  // namespace

void register_experiment(CLI::App& app, std::function<int()>& run) {
  struct Args {
    std::string name;
    int runs = 10;
    std::uint64_t seed = 1;
    bool json = false;
  };
  auto args = std::make_shared<Args>();
  auto* cmd = app.add_subcommand("experiment", "the thesis's experiments: samples (Fig. 4.5)");
  cmd->add_option("NAME", args->name, "the experiment")->required()->check(CLI::IsMember({"samples"}));
  cmd->add_option("--runs", args->runs, "independent runs")->check(CLI::Range(1, 1000))->capture_default_str();
  cmd->add_option("--seed", args->seed, "base seed")->capture_default_str();
  cmd->add_flag("--json", args->json, "JSON output");
  cmd->callback([&run, args] {
    run = [args] { return samples(args->runs, args->seed, args->json); };
  });
}

}  // namespace ta::cli
