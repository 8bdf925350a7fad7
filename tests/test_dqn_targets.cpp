// Extended DQN's targets: n-step returns, the value bounds, clipped and double-DQN bootstraps.
#include <doctest/doctest.h>

#include <cmath>

#include "dqn/extended_dqn.hpp"
#include "game/objects.hpp"

using namespace ta;

TEST_CASE("n-step transitions: n rewards discounted before the bootstrap, fewer when the episode ends first") {
  auto board = [](int row) {
    dqn::BoardState b;
    b.layout.player = {row, 1};
    return b;
  };
  dqn::NStepWindow w(3, 0.5);
  CHECK(w.step(board(1), 0, -1.0, board(2), false, false, -1).empty());
  CHECK(w.step(board(2), 1, -2.0, board(3), false, false, -1).empty());
  const auto first = w.step(board(3), 2, -4.0, board(4), false, false, -1);
  REQUIRE(first.size() == 1);  // from board 1, three steps on, at board 4
  CHECK(first[0].now.layout.player.row == 1);
  CHECK(first[0].next.layout.player.row == 4);
  CHECK(first[0].steps == 3);
  CHECK(first[0].prefix == doctest::Approx(-1.0 + 0.5 * -2.0));
  CHECK(first[0].reward == -4.0f);
  CHECK(!first[0].done);
  // the episode ends at object 2: the two waiting steps and this one, each done
  const auto end = w.step(board(4), 3, 2.0, board(4), true, false, 2);
  REQUIRE(end.size() == 3);
  CHECK(end[0].now.layout.player.row == 2);
  CHECK(end[0].steps == 3);
  CHECK(end[0].prefix == doctest::Approx(-2.0 + 0.5 * -4.0));
  CHECK(end[1].steps == 2);
  CHECK(end[1].prefix == doctest::Approx(-4.0));
  CHECK(end[2].steps == 1);
  CHECK(end[2].prefix == 0.0f);
  for (const auto& t : end) {
    CHECK(t.done);
    CHECK(t.collected == 2);
    CHECK(t.reward == 2.0f);
  }
  // a truncated episode bootstraps from where it was cut
  CHECK(w.step(board(5), 0, -1.0, board(6), false, false, -1).empty());
  const auto cut = w.step(board(6), 0, -1.0, board(7), false, true, -1);
  REQUIRE(cut.size() == 2);
  CHECK(cut[0].next.layout.player.row == 7);
  CHECK(cut[0].steps == 2);
  CHECK(!cut[0].done);
  CHECK(cut[1].collected == -1);
  // n = 1: every step at once, as one-step DQN
  dqn::NStepWindow one(1, 0.9);
  const auto t = one.step(board(1), 1, -0.1, board(2), false, false, -1);
  REQUIRE(t.size() == 1);
  CHECK(t[0].steps == 1);
  CHECK(t[0].prefix == 0.0f);
}

TEST_CASE("value_range bounds every return an episode can earn, and the bounds are returns") {
  const RewardSpec relaxed = dqn::ExtendedDqn(game::Setting::Relaxed, GoalSet(game::kObjects, true), nn::compact_architecture(4)).value_spec();
  RewardSpec discounted = relaxed;
  discounted.step_reward = 0, discounted.r_empty = 0, discounted.r_full = 2, discounted.gamma = 0.9, discounted.rbar_min = 0;
  RewardSpec undiscounted = relaxed;
  undiscounted.gamma = 1;
  CHECK(dqn::value_range(relaxed) == std::pair(-2.0, 2.0));  // γ 0.95, step -0.1, r̄_MIN -2
  CHECK(dqn::value_range(discounted) == std::pair(0.0, 2.0));
  CHECK(dqn::value_range(undiscounted).first == -std::numeric_limits<double>::infinity());
  CHECK(dqn::value_range(undiscounted).second == 2.0);
  for (const RewardSpec& r : {relaxed, discounted, undiscounted}) {
    const auto [lo, hi] = dqn::value_range(r);
    double seen_lo = 1e300, seen_hi = -1e300;
    for (int k = 0; k <= 400; ++k)  // k steps, then each terminal reward (or none: the steps alone)
      for (double end : {r.r_full, r.r_empty, r.rbar_min, 0.0}) {
        double ret = 0, discount = 1;
        for (int t = 0; t < k; ++t, discount *= r.gamma) ret += discount * r.step_reward;
        if (end != 0.0) ret += discount * end;
        CHECK(ret >= lo - 1e-9);
        CHECK(ret <= hi + 1e-9);
        seen_lo = std::min(seen_lo, ret), seen_hi = std::max(seen_hi, ret);
      }
    CHECK(seen_hi == doctest::Approx(hi));
    if (std::isfinite(lo)) CHECK(seen_lo == doctest::Approx(lo).epsilon(1e-6));
  }
}

TEST_CASE("clip_values: bootstrapped values are clamped to value_range before they enter a target") {
  // the online and target networks value everything at about 100: an unclipped target bootstraps
  // about -0.1 + 0.95 * 100, a clipped one at most -0.1 + 0.95 * 2
  auto first_loss = [](bool clip) {
    dqn::DqnOptions o = dqn::DqnOptions::cpu(game::Setting::Relaxed);
    o.learning_starts = 2, o.target_every = 1, o.clip_values = clip, o.terminal_share = 0;
    dqn::ExtendedDqn learner(game::Setting::Relaxed, GoalSet(game::kObjects, true), nn::compact_architecture(4), o);
    learner.network().parameters().back()->value.data.assign(4, 100.0f);  // linear2's biases
    learner.step(1);  // the target network copies them
    learner.step(1);  // the first update
    REQUIRE(learner.progress().updates == 1);
    return learner.progress().last_loss;
  };
  const double unclipped = first_loss(false), clipped = first_loss(true);
  CHECK(unclipped < 10);
  CHECK(clipped > 90);
}

TEST_CASE("double DQN: the online network picks the move, the target network values it; plain DQN takes the target's own best") {
  // two boards, three moves; the online network prefers another move than the target on both
  nn::Tensor<float> target({2, 3}), online({2, 3});
  target.data = {1.0f, 5.0f, 3.0f, -2.0f, -1.0f, -4.0f};
  online.data = {9.0f, 0.0f, 0.0f, 0.0f, 0.0f, 7.0f};
  CHECK(dqn::bootstrap_values(target, nullptr, std::nullopt) == std::vector<float>{5.0f, -1.0f});
  CHECK(dqn::bootstrap_values(target, &online, std::nullopt) == std::vector<float>{1.0f, -4.0f});
  // clipping applies to the value taken, after the pick
  CHECK(dqn::bootstrap_values(target, nullptr, std::pair{-3.0, 2.0}) == std::vector<float>{2.0f, -1.0f});
  CHECK(dqn::bootstrap_values(target, &online, std::pair{-3.0, 2.0}) == std::vector<float>{1.0f, -3.0f});
}
