// Temporal tasks in the object game (dsp, discounted, the fixed layout's 58 starts), judged by the
// exact product of the board and the automaton: the thesis's own example (section 6.1) and three
// more, acted on from the oracle's exact EVFs and from the shipped networks.
#include <doctest/doctest.h>

#include "game/objects.hpp"
#include "io/network_set_file.hpp"
#include "temporal/game_temporal.hpp"
#include "temporal/relaxed_temporal.hpp"

using namespace ta;

namespace {

const std::vector<std::string> kFormulas{"(Blue & Square then Circle) & never Beige", "eventually Purple & eventually Blue", "!Square until (Blue & Circle)",
                                         "Purple then Beige then Blue"};
const std::vector<TemporalAgent> kBoth{TemporalAgent::Planner, TemporalAgent::SkillMachine};

}  // namespace

TEST_CASE("game, exact EVFs: the planner's return is the oracle's from all 58 starts; the skill machine succeeds from every one") {
  for (game::Setting setting : {game::Setting::Dsp, game::Setting::Discounted}) {
    const game::GameOracle oracle(setting);
    const EvfSource exact = exact_game_source(oracle);
    for (const std::string& f : kFormulas) {
      CAPTURE(game::setting_name(setting));
      CAPTURE(f);
      const TemporalReport r = judge_game_temporal(oracle, f, exact, kBoth);
      const AgentScore &truth = r.scores[0], &planner = r.scores[1], &skills = r.scores[2];
      CHECK(truth.starts == 58);
      for (std::size_t s = 0; s < truth.starts; ++s) CHECK(planner.returns[s] == doctest::Approx(truth.returns[s]).epsilon(1e-9));
      CHECK(planner.success_starts == truth.starts);  // between equal returns it takes the one that succeeds
      CHECK(skills.success_starts == truth.starts);
      CHECK(skills.mean_return <= truth.mean_return + 1e-9);
    }
  }
}

TEST_CASE("game, the shipped networks: the planner succeeds from at least 99% of the 58 starts and is optimal from at least 95%") {
  for (game::Setting setting : {game::Setting::Dsp, game::Setting::Discounted}) {
    const game::GameOracle oracle(setting);
    dqn::NetworkSet set = io::load_network_set(setting, io::shipped_network_paths(setting));
    const EvfSource networks = network_source(set, oracle);
    CHECK(networks.values.gamma == doctest::Approx(setting == game::Setting::Dsp ? 0.95 : 0.9));  // not the task's γ in dsp
    for (const std::string& f : kFormulas) {
      CAPTURE(game::setting_name(setting));
      CAPTURE(f);
      const TemporalReport r = judge_game_temporal(oracle, f, networks, kBoth);
      const AgentScore& planner = r.scores[1];
      CHECK(planner.success_starts >= 0.99 * 58);
      CHECK(planner.optimal_starts >= 0.95 * 58);
      CHECK(r.scores[2].success_starts >= 0.9 * 58);
    }
  }
}

TEST_CASE("game automata read objects in object order; the grid's order is a permutation of the same machine") {
  const game::GameOracle oracle(game::Setting::Dsp);
  const Automaton objects = compile_game_automaton("(Blue & Square then Circle) & never Beige");
  const Automaton grid = in_grid_order(objects, oracle);
  REQUIRE(grid.states == objects.states);
  for (std::size_t q = 0; q < objects.states; ++q)
    for (std::size_t o = 0; o < game::kObjects; ++o) CHECK(grid.step(q, oracle.goal_of_object(o)) == objects.step(q, o));
  // blue-square (object 4) takes the initial state on; beige (2, 3) fails
  CHECK(objects.step(objects.initial, 4) != objects.initial);
  CHECK(objects.rejecting[objects.step(objects.initial, 2)]);
  CHECK(objects.rejecting[objects.step(objects.initial, 3)]);
}

TEST_CASE("relaxed: the product's optimum of 'eventually Blue' is the Blue task's own optimum on every layout (both solvers agree)") {
  const Automaton a = compile_game_automaton("eventually Blue");
  const RewardSpec rewards = game::reward_spec_of(game::Setting::Relaxed);
  Rng rng(5);
  for (int k = 0; k < 200; ++k) {
    const game::Layout layout = game::random_layout(rng);
    const std::optional<RelaxedOptimum> temporal = relaxed_temporal_optimum(layout, a, rewards);
    const std::optional<double> base = game::relaxed_optimal_return(layout, game::predicate_goals()[0], 1000);
    REQUIRE(temporal.has_value() == base.has_value());
    if (!base) continue;
    CHECK(temporal->success);
    CHECK(temporal->value == doctest::Approx(*base).epsilon(1e-12));
  }
}

TEST_CASE("relaxed: from exact values the planner succeeds on every layout where the oracle does; from the shipped networks on at least 90%") {
  dqn::NetworkSet set = io::load_network_set(game::Setting::Relaxed, io::shipped_network_paths(game::Setting::Relaxed));
  for (const std::string& f : kFormulas) {
    CAPTURE(f);
    const TemporalReport exact = judge_relaxed_temporal(f, exact_board_values(), kBoth, 30, 1);
    REQUIRE(exact.scores.size() == 3);
    CHECK(exact.scores[0].starts >= 25);
    CHECK(exact.scores[1].success_starts >= exact.scores[0].success_starts);
    CHECK(exact.scores[1].mean_return <= exact.scores[0].mean_return + 1e-9);
    CHECK(exact.scores[2].mean_return <= exact.scores[0].mean_return + 1e-9);
    const TemporalReport networks = judge_relaxed_temporal(f, network_board_values(set), {TemporalAgent::Planner}, 30, 1);
    CHECK(networks.scores[1].success_starts >= 0.9 * static_cast<double>(networks.scores[0].starts));
  }
}
