// bench: performance numbers as JSON lines (medians over repeated runs).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <thread>
#include <iostream>
#include <nlohmann/json.hpp>

#include "bench_timing.hpp"
#include "cli_common.hpp"
#include "evf/evf_algebra.hpp"
#include "evf/exact_solver.hpp"
#include "problem/map_catalog.hpp"
#include "support/rng.hpp"
#include "learn/tabular_learner.hpp"
#include "nn/kernels.hpp"

namespace ta::cli {

// In cmd_figures.cpp: renders every canonical figure to memory, returns how many.
std::size_t render_all_figures_for_bench();
// In cmd_bench_dqn.cpp.
nlohmann::ordered_json bench_dqn(int runs, int threads);
// In cmd_bench_temporal.cpp: one line per formula.
std::vector<nlohmann::ordered_json> bench_temporal(int runs);
// The desktop app's frame and training costs come from taskalgebra-bench-app (it links the UI,
// this program does not): its JSON lines are passed on as they are.
int bench_app(const std::string& name, int runs) {
  const std::string cmd = std::string(TASKALGEBRA_BENCH_APP) + " --only " + name + (runs ? " --runs " + std::to_string(runs) : "");
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) throw std::runtime_error("cannot run " + std::string(TASKALGEBRA_BENCH_APP));
  char buf[4096];
  while (std::fgets(buf, sizeof buf, p)) std::cout << buf << std::flush;
  const int status = pclose(p);
  if (status != 0) throw std::runtime_error(std::string(TASKALGEBRA_BENCH_APP) + " failed (status " + std::to_string(status) + "); build it with scripts/build");
  return 0;
}

namespace {

nlohmann::ordered_json bench_solve(const std::string& map_name, const std::string& key, int runs) {
  const GridMap map = load_shipped_map(map_name);
  const GridDomain domain(map);
  const TaskFamily family(domain, RewardSpec::dsp(domain.diameter()));
  GoalSet desired(domain.goal_count());
  for (std::size_t g = 0; g < domain.goal_count(); g += 2) desired.insert(g);
  const Task task = boolean_task(desired, family.spec());
  double checksum = 0;
  const double s = median_seconds(runs, [&] { checksum += solve_evf(family, task).q[0]; });
  nlohmann::ordered_json j;
  j["name"] = key;
  j[key + "_ms"] = s * 1e3;
  j["states"] = domain.state_count();
  j["goals"] = domain.goal_count();
  j["entries"] = domain.state_count() * domain.goal_count() * kActions;
  j["runs"] = runs;
  j["checksum"] = checksum;
  return j;
}

nlohmann::ordered_json bench_compose(int runs) {
  // a synthetic EVF of 2048 states x 1024 goals x 5 actions = 10.5M entries (84 MB a tensor)
  const std::size_t states = 2048, goals = 1024;
  Rng rng(7);
  auto random_evf = [&] {
    Evf e(states, goals);
    for (double& x : e.q) x = rng.uniform() * 2.0 - 1.0;
    return e;
  };
  const Evf a = random_evf(), b = random_evf(), c = random_evf(), sup = random_evf(), inf = random_evf();
  std::vector<const Evf*> bases{&a, &b, &c};
  std::vector<std::string> names{"A", "B", "C"};
  const TaskExpr expr = parse_expr("(A & !B) | (!A & C)", names);  // 5 operators
  Evf out(states, goals);
  compose_into(expr, bases, sup, inf, out);  // warm up, touch the pages
  const double t_compose = median_seconds(runs, [&] { compose_into(expr, bases, sup, inf, out); });
  // bytes moved: the five input tensors read once and the output written once
  const double bytes = 6.0 * static_cast<double>(out.q.size() * sizeof(double));
  // a plain copy moving the same bytes: read half, write half
  std::vector<char> src(static_cast<std::size_t>(bytes / 2), 1), dst(static_cast<std::size_t>(bytes / 2), 0);
  std::memcpy(dst.data(), src.data(), src.size());
  const double t_copy = median_seconds(runs, [&] { std::memcpy(dst.data(), src.data(), src.size()); });
  nlohmann::ordered_json j;
  j["name"] = "compose";
  j["entries"] = out.q.size();
  j["expression"] = print_expr(expr, names);
  j["operators"] = expr.operators();
  j["compose_ms"] = t_compose * 1e3;
  j["compose_gb_per_s"] = bytes / t_compose / 1e9;
  j["copy_ms"] = t_copy * 1e3;
  j["copy_gb_per_s"] = bytes / t_copy / 1e9;
  j["compose_vs_copy"] = t_copy / t_compose;
  j["runs"] = runs;
  j["checksum"] = out.q[12345] + static_cast<double>(dst[99]);
  return j;
}

nlohmann::ordered_json bench_eql(int runs) {
  // the throughput setting of the reference: uniform random actions, all four goals known, alpha 1
  const GridMap map = load_shipped_map("four-rooms");
  const GridDomain domain(map);
  const TaskFamily family(domain, RewardSpec::dsp(domain.diameter()));
  const Task task = task_sup(domain.goal_count(), family.spec());
  const long steps = 2'000'000;
  double checksum = 0;
  const double s = median_seconds(runs, [&] {
    LearnerOptions o;
    o.all_goals_known = true;
    ExtendedQLearning learner(family, task, o);
    learner.step(steps);
    checksum += learner.evf().q[7];
  });
  nlohmann::ordered_json j;
  j["name"] = "eql";
  j["eql_steps_per_sec"] = static_cast<double>(steps) / s;
  j["ns_per_step"] = s / static_cast<double>(steps) * 1e9;
  j["steps"] = steps;
  j["goals_updated_per_step"] = domain.goal_count();
  j["runs"] = runs;
  j["checksum"] = checksum;
  return j;
}

nlohmann::ordered_json bench_figures(int runs) {
  // every canonical figure: computing its data (exact solves and seeded learners) and rendering it
  std::size_t count = 0;
  const double s = median_seconds(runs, [&] { count = render_all_figures_for_bench(); });
  nlohmann::ordered_json j;
  j["name"] = "figures";
  j["figures_seconds"] = s;
  j["figures"] = count;
  j["runs"] = runs;
  return j;
}

}  // namespace

void register_bench(CLI::App& app, std::function<int()>& run) {
  struct Args {
    std::vector<std::string> only;
    bool json = false;
    int runs = 0;
    int threads = static_cast<int>(std::max(1U, std::thread::hardware_concurrency()));
    std::string kernels;
  };
  auto args = std::make_shared<Args>();
  auto* cmd = app.add_subcommand("bench", "benchmarks, one JSON object per line: solve-four-rooms, solve-forty-goals, compose, eql, figures, frame, app-training, dqn, temporal");
  cmd->add_option("--only", args->only, "run only these benchmarks")
      ->check(CLI::IsMember({"solve-four-rooms", "solve-forty-goals", "compose", "eql", "figures", "frame", "app-training", "dqn", "temporal"}));
  cmd->add_flag("--json", args->json, "JSON lines (the default output is JSON as well)");
  cmd->add_option("--runs", args->runs, "repetitions per benchmark (default: 21 for solves, 9 for compose)")
      ->check(CLI::Range(1, 1000));
  // no default shown: it is the machine's, and the help (docs/cli.md) is the same on every machine
  add_threads_option(*cmd, args->threads, "threads for the networks (dqn; default: every core)");
  cmd->add_option("--kernels", args->kernels, "the networks' kernel variant (dqn): generic, avx2 or avx512, where the CPU runs it (default: the fastest it runs)")
      ->check(CLI::Validator([](std::string& name) { return nn::kernel_variant_problem(name); }, "VARIANT"));
  cmd->callback([&run, args] {
    run = [args] {
      if (!args->kernels.empty()) nn::use_kernel_variant(args->kernels);
      auto wanted = [&](const std::string& n) { return args->only.empty() || std::find(args->only.begin(), args->only.end(), n) != args->only.end(); };
      if (wanted("solve-four-rooms")) std::cout << bench_solve("four-rooms", "four_rooms_evf", args->runs ? args->runs : 21).dump() << std::endl;
      if (wanted("solve-forty-goals")) std::cout << bench_solve("four-rooms-40", "forty_goal_evf", args->runs ? args->runs : 21).dump() << std::endl;
      if (wanted("eql")) std::cout << bench_eql(args->runs ? args->runs : 5).dump() << std::endl;
      if (wanted("figures")) std::cout << bench_figures(args->runs ? args->runs : 3).dump() << std::endl;
      if (wanted("compose")) std::cout << bench_compose(args->runs ? args->runs : 9).dump() << std::endl;
      if (wanted("temporal"))
        for (const auto& line : bench_temporal(args->runs ? args->runs : 21)) std::cout << line.dump() << std::endl;
      if (wanted("dqn")) std::cout << bench_dqn(args->runs ? args->runs : 21, args->threads).dump() << std::endl;
      if (wanted("frame")) bench_app("frame", args->runs);
      if (wanted("app-training")) bench_app("app-training", args->runs);
      return kOk;
    };
  });
}

}  // namespace ta::cli
