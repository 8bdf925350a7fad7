// The shipped networks (assets/networks/SETTING/): they load, each solves its own task as its
// training log's summary says, and their zero-shot compositions score exactly what the committed
// `dqn eval --all --json` output (eval.jsonl, quoted in docs/networks.md) says: all 64 tasks for dsp and
// discounted, the three target tasks on 1000 layouts for relaxed.
#include <doctest/doctest.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <utility>

#include "dqn/dqn_eval.hpp"
#include "support/asset_dir.hpp"
#include "io/network_set_file.hpp"
#include "game/objects.hpp"

using namespace ta;

namespace {

std::vector<nlohmann::json> json_lines(const std::string& path) {
  std::ifstream in(path);
  REQUIRE_MESSAGE(in.good(), "missing " << path);
  std::vector<nlohmann::json> out;
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) out.push_back(nlohmann::json::parse(line));
  return out;
}

}  // namespace

TEST_CASE("the shipped dsp and discounted networks score what their logs and eval.jsonl record") {
  for (game::Setting setting : {game::Setting::Dsp, game::Setting::Discounted}) {
    CAPTURE(game::setting_name(setting));
    const std::string dir = asset_dir() + "/networks/" + game::setting_name(setting) + "/";
    const game::GameOracle oracle(setting);
    for (const char* task : {"Blue", "Purple", "Square", "SUP"}) {
      CAPTURE(task);
      io::SavedNetwork net = io::load_network(dir + task + ".npz");
      const GoalSet goals = std::string(task) == "SUP" ? GoalSet(6, true) : game::desired_objects(game::parse_game_task(task));
      const dqn::GameInputs inputs(net.network.architecture().input.at(1));
      const double fraction = dqn::score_policy(oracle, goals, dqn::network_evf(net.network, inputs).greedy_policy()).optimal_fraction();
      CHECK(fraction == doctest::Approx(json_lines(dir + task + ".log.jsonl").back()["summary"]["optimal_fraction"].get<double>()).epsilon(1e-12));
      CHECK(net.meta.command.find("dqn train --setting " + std::string(game::setting_name(setting)) + " --task " + task) != std::string::npos);
      CHECK(net.network.architecture() == nn::compact_architecture(5));  // the targets are compact's
    }
    dqn::NetworkSet set = io::load_network_set(setting, io::shipped_network_paths(setting));
    const dqn::ComposedResult r = dqn::evaluate_composed(set, dqn::all_game_tasks());
    const std::vector<nlohmann::json> recorded = json_lines(dir + "eval.jsonl");
    REQUIRE(recorded.size() == 65);
    for (std::size_t i = 0; i < 64; ++i) {
      CHECK(r.tasks[i] == recorded[i]["task"].get<std::string>());
      CHECK(r.scores[i].policy.optimal_fraction() == doctest::Approx(recorded[i]["optimal_fraction"].get<double>()).epsilon(1e-12));
    }
    const nlohmann::json& totals = recorded.back()["totals"];
    CHECK(r.optimal_fraction == doctest::Approx(totals["optimal_fraction"].get<double>()).epsilon(1e-12));
    CHECK(r.mean_return_gap == doctest::Approx(totals["mean_return_gap"].get<double>()).epsilon(1e-9));
    // the targets: optimal from >= 99% of (task, start) pairs, mean return gap <= 0.01
    CHECK(r.optimal_fraction >= 0.99);
    CHECK(r.mean_return_gap <= 0.01);
  }
}

TEST_CASE("the shipped relaxed networks load, compose, and succeed as often as their logs record") {
  const std::string dir = asset_dir() + "/networks/relaxed/";
  for (const char* task : {"Blue", "Purple", "Square", "SUP"}) {
    CAPTURE(task);
    io::SavedNetwork net = io::load_network(dir + task + ".npz");
    const GoalSet goals = std::string(task) == "SUP" ? GoalSet(6, true) : game::desired_objects(game::parse_game_task(task));
    const dqn::GameInputs inputs(net.network.architecture().input.at(1));
    // the training's judge: 200 layouts of seed 12345
    const double success = dqn::play_relaxed(goals, dqn::network_policy(net.network, inputs, game::Setting::Relaxed, net.meta.goals), 200, 12345).success_rate();
    CHECK(success == doctest::Approx(json_lines(dir + task + ".log.jsonl").back()["summary"]["optimal_fraction"].get<double>()).epsilon(1e-12));
    CHECK(net.meta.command.find("dqn train --setting relaxed --task " + std::string(task)) != std::string::npos);
    // compact's layers and input
    CHECK(net.network.architecture().layers == nn::compact_architecture(4).layers);
    CHECK(net.network.architecture().input == nn::compact_architecture(4).input);
  }
  // composed zero-shot, the three target tasks play the 1000 layouts of the committed
  // `dqn eval --setting relaxed --all --layouts 1000 --seed 1 --json` (eval.jsonl) as it recorded
  dqn::NetworkSet set = io::load_network_set(game::Setting::Relaxed, io::shipped_network_paths(game::Setting::Relaxed));
  // and meet the targets there: >= 95% success, mean return gap <= 0.1
  const std::vector<std::string> tasks = {"Blue | Purple", "Blue & Square", "Blue ^ Square"};
  const dqn::ComposedRelaxedResult r = dqn::evaluate_composed_relaxed(set, tasks, 1000, 1);
  const std::vector<nlohmann::json> recorded = json_lines(dir + "eval.jsonl");
  REQUIRE(recorded.size() == 65);
  REQUIRE(r.scores.size() == tasks.size());
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    CAPTURE(r.tasks[i]);
    std::vector<std::string> objects;
    for (std::size_t o : r.goals[i].members()) objects.push_back(game::object_name(o));
    const auto line = std::find_if(recorded.begin(), recorded.end() - 1, [&](const nlohmann::json& j) { return j["objects"].get<std::vector<std::string>>() == objects; });
    REQUIRE(line != recorded.end() - 1);
    CHECK(r.scores[i].layouts == 1000);
    CHECK(r.scores[i].success_rate() == doctest::Approx((*line)["success_rate"].get<double>()).epsilon(1e-12));
    CHECK(r.scores[i].mean_return_gap == doctest::Approx((*line)["mean_return_gap"].get<double>()).epsilon(1e-9));
    CHECK(r.scores[i].success_rate() >= 0.95);
    CHECK(r.scores[i].mean_return_gap <= 0.1);
  }
}
