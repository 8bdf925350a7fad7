// experiment: the thesis's sample-complexity experiments (progress on stderr).
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>

#include "boolean_table.hpp"
#include "cli_common.hpp"
#include "evaluation.hpp"
#include "evf_algebra.hpp"
#include "exact_solver.hpp"
#include "experiments.hpp"
#include "rng.hpp"
#include "learning.hpp"
#include "map_catalog.hpp"
#include "model_learner.hpp"
#include "tabular_learner.hpp"

namespace ta::cli {

namespace {

// Thesis Fig. 4.5 with the reference protocol (epsilon 1, alpha 1, gamma 1, goal reward 1, step
// reward -0.01, converged when every entry is within 1e-5 of the exact table, checked every step).
int samples(int runs, std::uint64_t seed, bool json) {
  const SampleCounts counts = sample_counts(runs, seed, [](int r, int n) { std::cerr << "samples: run " << r << "/" << n << " done\n"; });
  const std::size_t n = counts.tasks.size();
  const auto& eql = counts.eql;
  const auto& ql = counts.ql;
  const auto& model = counts.model;
  const std::string map_name = "four-rooms";
  // cumulative samples after learning the first k tasks, mean ± sd over runs
  auto curve = [&](const std::vector<std::vector<double>>& x) {
    nlohmann::ordered_json c = nlohmann::json::array();
    const auto cum = cumulative(x);
    for (std::size_t t = 0; t < cum.size(); ++t) c.push_back({{"tasks", t + 1}, {"mean", cum[t].mean}, {"sd", cum[t].sd}});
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
  j["map"] = map_name;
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
    j["per_task"].push_back({{"expression", counts.tasks[t]},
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

// Thesis Fig. 5.18: cumulative samples until every task of the 40-goal map is solvable. Boolean:
// Q̄_SUP (Q̄_INF follows from it) then the 6 generators, by extended Q-learning; disjunction only:
// the 40 single-goal tasks by Q-learning (their standard Q functions compose by max only);
// and the same 7 tables from one stream, and by the model-based learner.
int forty_goals(int runs, std::uint64_t seed, bool json) {
  const FortyGoalSamples res = forty_goal_samples(runs, seed, [](int r, int n) { std::cerr << "forty-goals: run " << r << "/" << n << " done\n"; });
  const auto& b_runs = res.boolean;
  const auto& d_runs = res.disjunctive;
  const auto& stream = res.stream;
  const auto& model = res.model;
  const bool converged = res.converged;
  const std::size_t n = 40;
  // cumulative curves, and how many tasks the learned tables solve after each one (log2)
  auto curve = [&](const std::vector<std::vector<double>>& x, auto solvable_log2) {
    nlohmann::ordered_json c = nlohmann::json::array();
    const auto cum = cumulative(x);
    for (std::size_t t = 0; t < cum.size(); ++t)
      c.push_back({{"tables", t + 1}, {"mean", cum[t].mean}, {"sd", cum[t].sd}, {"solvable_tasks_log2", solvable_log2(t + 1)}});
    return c;
  };
  const auto b_curve = curve(b_runs, [&](std::size_t learned) {
    // Q̄_SUP first (then ⊤ and ⊥ are solvable), then k generators: 2^(2^k) tasks, at most 2^|G|
    const std::size_t k = learned - 1;
    return static_cast<double>(std::min<std::size_t>(k >= 6 ? n : std::size_t{1} << k, n));
  });
  const auto d_curve = curve(d_runs, [](std::size_t learned) {
    return std::log2(std::pow(2.0, static_cast<double>(learned)) - 1.0);  // non-empty unions
  });
  nlohmann::ordered_json j;
  j["experiment"] = "forty-goals";
  j["map"] = "four-rooms-40";
  j["runs"] = runs;
  j["boolean_cumulative_samples"] = b_curve.back()["mean"];
  j["disjunctive_cumulative_samples"] = d_curve.back()["mean"];
  j["stream_samples"] = mean_sd(stream).mean;
  j["model_samples"] = mean_sd(model).mean;
  j["all_converged"] = converged;
  j["boolean_curve"] = b_curve;
  j["disjunctive_curve"] = d_curve;
  if (json) {
    std::cout << j.dump() << "\n";
  } else {
    std::cout << "40-goal Four Rooms, " << runs << " runs: samples until all 2^40 tasks are solvable\n"
              << "Boolean (Q_SUP + 6 generators, eql): " << j["boolean_cumulative_samples"].get<double>() << "\n"
              << "disjunction only (40 single-goal tasks, ql): " << j["disjunctive_cumulative_samples"].get<double>() << "\n"
              << "the 7 Boolean tables from one stream: " << j["stream_samples"].get<double>() << "\n"
              << "the 7 Boolean tables, model-based: " << j["model_samples"].get<double>() << "\n";
  }
  return kOk;
}

// Thesis Fig. 5.5: (a) tasks solvable after learning n tasks, (b) tasks to learn for |G| goals.
// The Boolean counts come from the lattice the generators actually produce.
int solvable(bool json) {
  nlohmann::ordered_json j;
  j["experiment"] = "solvable";
  j["solvable"] = nlohmann::json::array();
  for (std::size_t k = 1; k <= 10; ++k) {
    const std::size_t goals = std::size_t{1} << k;  // k generators separate at most 2^k goals
    const TaskLattice lattice(goals, generators_from_well_order(goals));
    // log10 of 2^(classes): Boolean; 2^k - 1 non-empty unions: disjunction; k: no transfer
    j["solvable"].push_back({{"learned", k},
                             {"boolean_log10", static_cast<double>(lattice.log2_task_count()) * std::log10(2.0)},
                             {"disjunction_log10", std::log10(std::pow(2.0, static_cast<double>(k)) - 1.0)},
                             {"no_transfer_log10", std::log10(static_cast<double>(k))}});
  }
  j["base_tasks_needed"] = nlohmann::json::array();
  for (std::size_t goals = 2; goals <= 1024; goals *= 2) {
    // just below and at each power of two, where the Boolean count steps up
    for (std::size_t g = goals > 2 ? goals - 1 : goals; g <= goals; ++g) {
      const TaskLattice lattice(g, generators_from_well_order(g));
      if (!lattice.separates_all_goals()) throw std::logic_error("generators do not separate the goals");
      j["base_tasks_needed"].push_back({{"goals", g}, {"boolean", lattice.k()}, {"disjunction", g}});
    }
  }
  if (json) {
    std::cout << j.dump() << "\n";
  } else {
    std::cout << "learned  log10 solvable: Boolean  disjunction  no transfer\n";
    for (const auto& r : j["solvable"])
      std::cout << r["learned"] << "\t" << r["boolean_log10"].get<double>() << "\t" << r["disjunction_log10"].get<double>() << "\t"
                << r["no_transfer_log10"].get<double>() << "\n";
    std::cout << "\ngoals  base tasks needed: Boolean  disjunction\n";
    for (const auto& r : j["base_tasks_needed"]) std::cout << r["goals"] << "\t" << r["boolean"] << "\t" << r["disjunction"] << "\n";
  }
  return kOk;
}

nlohmann::ordered_json summary_json(const ReturnSummary& s) {
  return {{"episodes", s.episodes}, {"failed_episodes", s.failures}, {"mean", s.mean}, {"median", s.median}, {"q1", s.q1}, {"q3", s.q3},
          {"whisker_low", s.whisker_low}, {"whisker_high", s.whisker_high}, {"min", s.min}, {"max", s.max}};
}

// Thesis Fig. 5.17 and a slip sweep: what breaks when the assumptions are relaxed. Base EVFs
// are the exact optima of each relaxed setting (so learning noise is not mixed in), Q̄_INF comes
// from Q̄_SUP as it would without extra learning, and every composed policy is run from random
// starts in the sparse-reward version of its task.
int relaxed(std::size_t episodes, std::uint64_t seed, bool json) {
  const GridMap map = load_shipped_map("four-rooms");
  const GridDomain domain(map);
  const std::size_t n = domain.goal_count();
  const RewardSpec spec = RewardSpec::dsp(domain.diameter());
  const TaskFamily sparse(domain, spec);
  const TaskFamily dense(domain, spec, dense_internal_bonus(domain));
  const TaskLattice lattice = map_generators(map).lattice;
  const auto tasks = lattice.enumerate();
  const int step_limit = 200;
  Rng rng(seed);
  nlohmann::ordered_json j;
  j["experiment"] = "relaxed";
  j["map"] = map.name;
  j["episodes_per_task"] = episodes;
  j["step_limit"] = step_limit;
  j["settings"] = nlohmann::json::array();
  struct Setting {
    const char* name;
    bool dense, own_absorbing;
  };
  for (const Setting st : {Setting{"sparse reward, same absorbing set", false, false}, Setting{"sparse reward, different absorbing set", false, true},
                           Setting{"dense reward, same absorbing set", true, false}, Setting{"dense reward, different absorbing set", true, true}}) {
    const TaskFamily& learn_in = st.dense ? dense : sparse;
    auto make_task = [&](const GoalSet& goals) {
      Task t = boolean_task(goals, spec);
      if (st.own_absorbing) for (std::size_t g = 0; g < n; ++g) t.stops.push_back(goals.contains(g));
      return t;
    };
    std::vector<Evf> base;
    for (const auto& s : lattice.bases().sets) base.push_back(solve_evf(learn_in, make_task(s)));
    const Evf sup = solve_evf(learn_in, make_task(GoalSet(n, true)));
    const Evf inf = inf_from_sup(learn_in, sup);
    std::vector<const Evf*> ptrs;
    for (const auto& e : base) ptrs.push_back(&e);
    nlohmann::ordered_json setting;
    setting["name"] = st.name;
    setting["tasks"] = nlohmann::json::array();
    std::size_t failed = 0;
    for (const auto& t : tasks) {
      const Task task = make_task(t.goals);
      const auto policy = compose(t.expression.expr, ptrs, sup, inf).greedy_policy();
      const ReturnSummary s = summarise_random_starts(sparse, task, policy, episodes, step_limit, rng);
      auto row = summary_json(s);
      row["expr"] = print_expr(t.expression.expr, lattice.bases().names);
      // the optimum of the same task; a task with no absorbing goal has none
      try {
        const auto v = values_of_q(solve_q(sparse, task));
        double m = 0;
        for (double x : v) m += x / static_cast<double>(v.size());
        row["optimal_mean_return"] = m;
      } catch (const std::runtime_error&) {
        row["optimal_mean_return"] = nullptr;
      }
      failed += s.failures;
      setting["tasks"].push_back(row);
    }
    setting["failed_episodes"] = failed;
    j["settings"].push_back(setting);
    std::cerr << "relaxed: " << st.name << " done\n";
  }
  // slip: the dynamics stop being deterministic (Theorem 4.2.1 and Corollary 4.2.2.1 need them)
  j["slip"] = nlohmann::json::array();
  for (int step = 0; step <= 6; ++step) {
    const double p = 0.05 * step;
    const GridDomain slippery(map, p);
    const TaskFamily f(slippery, spec);
    std::vector<Evf> base;
    for (const auto& s : lattice.bases().sets) base.push_back(solve_evf(f, boolean_task(s, spec)));
    const Evf sup = solve_evf(f, task_sup(n, spec));
    const Evf inf = solve_evf(f, task_inf(n, spec));
    std::vector<const Evf*> ptrs;
    for (const auto& e : base) ptrs.push_back(&e);
    // expected returns from a uniform start, computed exactly (policy evaluation), not sampled
    double composed = 0, optimal = 0, worst_gap = 0;
    std::size_t improper = 0;
    std::string worst;
    for (const auto& t : tasks) {
      const Task task = boolean_task(t.goals, spec);
      const PolicyValues pv = evaluate_policy(f, task, compose(t.expression.expr, ptrs, sup, inf).greedy_policy());
      const auto v = values_of_q(solve_q(f, task));
      double m = 0, c = 0;
      for (std::size_t s = 0; s < v.size(); ++s) {
        m += v[s] / static_cast<double>(v.size());
        c += pv.v[s] / static_cast<double>(v.size());
      }
      improper += !pv.proper;
      composed += c / static_cast<double>(tasks.size());
      optimal += m / static_cast<double>(tasks.size());
      if (m - c > worst_gap || worst.empty()) {
        worst_gap = std::max(worst_gap, m - c);
        worst = print_expr(t.expression.expr, lattice.bases().names);
      }
    }
    j["slip"].push_back({{"slip", p}, {"composed_mean_return", composed}, {"optimal_mean_return", optimal},
                         {"worst_task_gap", worst_gap}, {"worst_task", worst}, {"improper_policies", improper}});
    std::cerr << "relaxed: slip " << p << " done\n";
  }
  if (json) {
    std::cout << j.dump() << "\n";
  } else {
    for (const auto& s : j["settings"]) {
      std::cout << s["name"].get<std::string>() << " (" << s["failed_episodes"] << " failed episodes)\n";
      for (const auto& t : s["tasks"])
        std::cout << "  " << t["expr"].get<std::string>() << ": median " << t["median"] << ", q1 " << t["q1"] << ", q3 " << t["q3"]
                  << ", failed " << t["failed_episodes"] << ", optimal mean " << t["optimal_mean_return"] << "\n";
    }
    std::cout << "slip  composed  optimal  worst gap\n";
    for (const auto& s : j["slip"])
      std::cout << s["slip"] << "  " << s["composed_mean_return"] << "  " << s["optimal_mean_return"] << "  " << s["worst_task_gap"] << "\n";
  }
  return kOk;
}

}  // namespace

void register_experiment(CLI::App& app, std::function<int()>& run) {
  struct Args {
    std::string name;
    int runs = 10;
    long episodes = 100000;
    std::uint64_t seed = 1;
    bool json = false;
  };
  auto args = std::make_shared<Args>();
  auto* cmd = app.add_subcommand("experiment",
      "the thesis's experiments: samples (Fig. 4.5), forty-goals (Fig. 5.18), solvable (Fig. 5.5), relaxed (Fig. 5.17 and a slip sweep)");
  cmd->add_option("NAME", args->name, "the experiment (or the subcommand compose)")->check(CLI::IsMember({"samples", "forty-goals", "solvable", "relaxed"}));
  cmd->add_option("--episodes", args->episodes, "relaxed: random-start episodes per task")->check(CLI::Range(1L, 100'000'000L))->capture_default_str();
  cmd->add_option("--runs", args->runs, "independent runs")->check(CLI::Range(1, 1000))->capture_default_str();
  cmd->add_option("--seed", args->seed, "base seed")->capture_default_str();
  cmd->add_flag("--json", args->json, "JSON output");
  cmd->callback([&run, args, cmd] {
    if (cmd->get_subcommands().size() > 0) return;  // experiment compose: its own callback runs
    if (args->name.empty()) throw CLI::RequiredError("NAME (samples, forty-goals, solvable, relaxed or compose)");
    run = [args] {
      if (args->name == "forty-goals") return forty_goals(args->runs, args->seed, args->json);
      if (args->name == "solvable") return solvable(args->json);
      if (args->name == "relaxed") return relaxed(static_cast<std::size_t>(args->episodes), args->seed, args->json);
      return samples(args->runs, args->seed, args->json);
    };
  });
}

}  // namespace ta::cli
