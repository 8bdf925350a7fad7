// experiment: the thesis's sample-complexity experiments (progress on stderr).
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>

#include "algebra/task_lattice.hpp"
#include "cli_common.hpp"
#include "evf/rollouts.hpp"
#include "evf/evf_algebra.hpp"
#include "evf/exact_solver.hpp"
#include "experiments/experiments.hpp"
#include "support/rng.hpp"
#include "algebra/solvable.hpp"
#include "learn/learning.hpp"
#include "learn/model_learner.hpp"
#include "learn/tabular_learner.hpp"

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
int solvable(bool json) {
  nlohmann::ordered_json j;
  j["experiment"] = "solvable";
  j["solvable"] = nlohmann::json::array();
  for (const SolvableCount& c : solvable_after_learning(10))
    j["solvable"].push_back({{"learned", c.learned}, {"boolean_log10", c.boolean_log10}, {"disjunction_log10", c.disjunction_log10},
                             {"no_transfer_log10", c.no_transfer_log10}});
  // just below and at each power of two, where the Boolean count steps up
  std::vector<std::size_t> goal_counts;
  for (std::size_t goals = 2; goals <= 1024; goals *= 2)
    for (std::size_t g = goals > 2 ? goals - 1 : goals; g <= goals; ++g) goal_counts.push_back(g);
  j["base_tasks_needed"] = nlohmann::json::array();
  for (const BaseTasksNeeded& b : base_tasks_needed(goal_counts))
    j["base_tasks_needed"].push_back({{"goals", b.goals}, {"boolean", b.boolean}, {"disjunction", b.disjunction}});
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
  const RelaxedResult res = relaxed_experiment(episodes, seed, [](const std::string& what) { std::cerr << "relaxed: " << what << " done\n"; });
  nlohmann::ordered_json j;
  j["experiment"] = "relaxed";
  j["map"] = "four-rooms";
  j["episodes_per_task"] = episodes;
  j["step_limit"] = res.step_limit;
  j["settings"] = nlohmann::json::array();
  for (const auto& st : res.settings) {
    nlohmann::ordered_json setting;
    setting["name"] = st.name;
    setting["tasks"] = nlohmann::json::array();
    for (const auto& t : st.tasks) {
      auto row = summary_json(t.returns);
      row["expr"] = t.expr;
      row["optimal_mean_return"] = t.has_optimum ? nlohmann::json(t.optimal_mean_return) : nlohmann::json(nullptr);
      setting["tasks"].push_back(row);
    }
    setting["failed_episodes"] = st.failed_episodes;
    j["settings"].push_back(setting);
  }
  j["slip"] = nlohmann::json::array();
  for (const auto& p : res.slip)
    j["slip"].push_back({{"slip", p.slip}, {"composed_mean_return", p.composed_mean_return}, {"optimal_mean_return", p.optimal_mean_return},
                         {"worst_task_gap", p.worst_task_gap}, {"worst_task", p.worst_task}, {"improper_policies", p.improper_policies}});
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
