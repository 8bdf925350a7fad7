// The oracle's exact EVFs composed in the relaxed game (exact_composition.hpp): a learned task's
// own exact values play it optimally, and the relaxed game's break with the shared absorbing set
// shows as a ceiling that depends on the wrong-goal reward (docs/networks.md's measurements, smaller).
#include <doctest/doctest.h>

#include "dqn/dqn_eval.hpp"
#include "dqn/exact_composition.hpp"
#include "game/game_oracle.hpp"
#include "game/objects.hpp"

using namespace ta;

namespace {

// Blue, Purple, Square and SUP with placeholder networks: exact composition reads only the tasks'
// names and the value rewards, never the networks.
dqn::NetworkSet exact_set(double wrong_goal_reward, double gamma = 0.9) {
  const nn::Architecture tiny{"custom", {6, 10, 10}, {{"flatten", "", 0, 0, 0, 1, 0}, {"linear", "linear1", 600, 4, 0, 1, 0}}};
  std::vector<dqn::NamedNetwork> nets;
  for (const char* task : {"Blue", "Purple", "Square", "1"}) nets.push_back({task, nn::Network<float>(tiny)});
  RewardSpec values = game::reward_spec_of(game::Setting::Relaxed);
  values.gamma = gamma;
  values.rbar_min = wrong_goal_reward;
  return dqn::NetworkSet(game::Setting::Relaxed, std::move(nets), values);
}

dqn::RelaxedScore exact_score(dqn::NetworkSet& set, const std::string& task, std::size_t layouts) {
  const dqn::ComposedRelaxedResult r = dqn::evaluate_composed_relaxed(set, {task}, layouts, 1, {}, dqn::ComposedValues::Exact);
  return r.scores.at(0);
}

}  // namespace

TEST_CASE("a learned task's exact values, through the set's algebra and GPI, play it optimally on every layout") {
  dqn::NetworkSet set = exact_set(-1.0);
  for (const char* task : {"Blue", "Purple", "Square", "1"}) {
    CAPTURE(task);
    const dqn::RelaxedScore s = exact_score(set, task, 150);
    CHECK(s.layouts == 150);
    CHECK(s.optimal_fraction() == 1.0);
    CHECK(s.mean_return_gap == doctest::Approx(0.0).epsilon(1e-9));
  }
}

TEST_CASE("composed exact values miss Blue ^ Square at r̄_MIN -1 and meet it at -0.3 (the relaxed game's ceiling)") {
  // 300 layouts of seed 1; docs/networks.md quotes 1000 (96.4%, gap 0.24 at -1)
  dqn::NetworkSet harsh = exact_set(-1.0), mild = exact_set(-0.3);
  const dqn::RelaxedScore at_minus_one = exact_score(harsh, "Blue ^ Square", 300);
  CHECK(at_minus_one.success_rate() < 0.97);
  CHECK(at_minus_one.mean_return_gap > 0.2);
  const dqn::RelaxedScore at_minus_point_three = exact_score(mild, "Blue ^ Square", 300);
  CHECK(at_minus_point_three.success_rate() >= 0.99);
  CHECK(at_minus_point_three.mean_return_gap <= 0.05);
  // disjunction of two base tasks: exact at either reward
  CHECK(exact_score(harsh, "Blue | Purple", 300).success_rate() == 1.0);
}

TEST_CASE("exact composition refuses what it cannot value") {
  dqn::NetworkSet undiscounted = exact_set(-1.0, 1.0);
  CHECK_THROWS_AS(dqn::exact_composed_policy(undiscounted, game::parse_game_task("Blue")), std::invalid_argument);
}
