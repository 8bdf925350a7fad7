#include <doctest/doctest.h>

#include "fixtures.hpp"
#include "problem/grid_env.hpp"
#include "support/rng.hpp"

using namespace ta;
using namespace ta::test;

TEST_CASE("the generator's stream is fixed: same numbers on every machine") {
  Rng r(2020);
  const std::uint64_t first = r.next_u64();
  Rng again(2020);
  CHECK(again.next_u64() == first);
  // golden values of xoshiro256** seeded through SplitMix64 with 0
  Rng zero(0);
  CHECK(zero.next_u64() == 0x99ec5f36cb75f2b4ULL);
  CHECK(zero.next_u64() == 0xbf6e1f784956452aULL);
  Rng u(9);
  for (int i = 0; i < 1000; ++i) {
    const auto x = u.below(7);
    CHECK(x < 7);
    const double d = u.uniform();
    CHECK(d >= 0.0);
    CHECK(d < 1.0);
  }
}

TEST_CASE("reset(seed) is deterministic and starts are uniform over the free cells") {
  Scenario sc("four-rooms", TaskClass::Dsp);
  GridEnv env(sc.family, task_sup(4, sc.family.spec()));
  const auto s1 = env.reset(17);
  CHECK(env.reset(17) == s1);
  std::vector<int> hits(sc.domain.state_count(), 0);
  env.reset(1);
  for (int i = 0; i < 104 * 200; ++i) ++hits[env.reset()];
  for (int h : hits) {
    CHECK(h > 120);
    CHECK(h < 290);
  }
}

TEST_CASE("step: rewards, termination on STAY at a goal, truncation at the step limit") {
  Scenario sc("four-rooms", TaskClass::Dsp);
  GoalSet only_a(4);
  only_a.insert(0);
  GridEnv env(sc.family, boolean_task(only_a, sc.family.spec()), 3);
  env.reset_to(sc.domain.goal_state(1));  // on b, not desired
  auto r = env.step(kStay);
  CHECK(r.terminated);
  CHECK(r.reward == doctest::Approx(-0.1));
  CHECK_THROWS_AS(env.step(kUp), std::logic_error);
  env.reset_to(sc.domain.goal_state(0));
  r = env.step(kStay);
  CHECK(r.terminated);
  CHECK(r.reward == doctest::Approx(2.0));
  env.reset_to(static_cast<std::size_t>(sc.domain.state_at({1, 1})));
  CHECK_FALSE(env.step(kStay).terminated);
  CHECK_FALSE(env.step(kUp).truncated);
  r = env.step(kUp);
  CHECK(r.truncated);
  CHECK_FALSE(r.terminated);
  CHECK(r.reward == doctest::Approx(-0.1));
  env.reset_to(0);
  CHECK_THROWS_AS(env.step(9), std::out_of_range);
}

TEST_CASE("slip replaces a move by each other move with probability p/3; STAY never slips") {
  Scenario sc("xy-plane", TaskClass::Discounted, 0.3);
  GridEnv env(sc.family, task_sup(sc.domain.goal_count(), sc.family.spec()), 100000);
  const auto centre = static_cast<std::size_t>(sc.domain.state_at({6, 6}));
  env.reset(4);
  int counts[5] = {0, 0, 0, 0, 0};
  const int n = 30000;
  for (int i = 0; i < n; ++i) {
    env.reset_to(centre);
    const auto next = env.step(kRight).next_state;
    for (int a = 0; a < 4; ++a)
      if (sc.domain.move(centre, a) == next) ++counts[a];
  }
  CHECK(counts[kRight] == doctest::Approx(0.7 * n).epsilon(0.03));
  for (int a : {kUp, kDown, kLeft}) CHECK(counts[a] == doctest::Approx(0.1 * n).epsilon(0.1));
  for (int i = 0; i < 100; ++i) {
    env.reset_to(centre);
    CHECK(env.step(kStay).terminated);  // every cell of the xy-plane is a goal
  }
}
