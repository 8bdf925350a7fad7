#include <doctest/doctest.h>

#include <cmath>

#include "evf/rollouts.hpp"
#include "evf/exact_solver.hpp"
#include "fixtures.hpp"

using namespace ta;
using namespace ta::test;

TEST_CASE("DSP EVF equals the closed form of Corollary 4.2.2.1 on Four Rooms") {
  Scenario sc("four-rooms", TaskClass::Dsp);
  const RewardSpec& spec = sc.family.spec();
  const GridDomain& d = sc.domain;
  for (const auto& set : all_goal_sets(4)) {
    const Task task = boolean_task(set, spec);
    const Evf evf = solve_evf(sc.family, task);
    const auto v = evf.goal_values();
    for (std::size_t s = 0; s < d.state_count(); ++s)
      for (std::size_t g = 0; g < 4; ++g) {
        // shortest path to g, one reward per move, then the goal reward for STAY
        const double expected = spec.step_reward * d.distance_to_goal(s, g) + task.goal_reward[g];
        CHECK(v[s * 4 + g] == doctest::Approx(expected).epsilon(1e-12));
      }
  }
}

TEST_CASE("discounted EVF equals gamma^T r_g (Corollary 4.2.3.1)") {
  Scenario sc("four-rooms", TaskClass::Discounted);
  const Task task = boolean_task(all_goal_sets(4)[0b0110], sc.family.spec());
  const Evf evf = solve_evf(sc.family, task);
  const auto v = evf.goal_values();
  for (std::size_t s = 0; s < sc.domain.state_count(); ++s)
    for (std::size_t g = 0; g < 4; ++g) {
      const double expected = std::pow(0.95, sc.domain.distance_to_goal(s, g)) * task.goal_reward[g];
      CHECK(v[s * 4 + g] == doctest::Approx(expected).epsilon(1e-12));
    }
}

TEST_CASE("Theorem 4.2.1: Q* = max_g Q̄*, and the greedy EVF policy is optimal") {
  for (TaskClass c : {TaskClass::Dsp, TaskClass::Discounted}) {
    Scenario sc("four-rooms", c);
    for (const auto& set : all_goal_sets(4)) {
      const Task task = boolean_task(set, sc.family.spec());
      const Evf evf = solve_evf(sc.family, task);
      const auto q = solve_q(sc.family, task);
      CHECK(max_abs_difference(evf.max_over_goals(), q) < 1e-12);
      const auto ev = returns_from_every_start(sc.family, task, evf.greedy_policy(), values_of_q(q));
      CHECK(ev.optimal_starts == sc.domain.state_count());
    }
  }
}

TEST_CASE("with slip the solver converges; max_g Q̄ can only fall short of Q* (no hedging between goals)") {
  Scenario sc("four-rooms", TaskClass::Discounted, 0.2);
  const Task task = boolean_task(all_goal_sets(4)[0b1001], sc.family.spec());
  SolveStats stats;
  const Evf evf = solve_evf(sc.family, task, {}, &stats);
  CHECK(stats.converged);
  const auto q = solve_q(sc.family, task);
  // Theorem 4.2.1 needs deterministic dynamics: each goal's MDP commits to its goal, while Q*
  // may hedge between two goals when a slip could carry it to either
  const auto qmax = evf.max_over_goals();
  double shortfall = 0;
  for (std::size_t i = 0; i < q.size(); ++i) {
    CHECK(qmax[i] <= q[i] + 1e-9);
    shortfall = std::max(shortfall, q[i] - qmax[i]);
  }
  CHECK(shortfall > 1e-6);
  // a Bellman residual check on the standard values
  const auto v = values_of_q(q);
  for (std::size_t s = 0; s < sc.domain.state_count(); ++s) {
    for (int a = 0; a < 4; ++a) {
      double backup = 0;
      for (const auto& o : sc.family.outcomes(s, a)) backup += o.prob * (o.reward + 0.95 * v[o.next]);
      CHECK(q[s * 5 + static_cast<std::size_t>(a)] == doctest::Approx(backup).epsilon(1e-9));
    }
  }
}

TEST_CASE("greedy tie-break: lowest action index within the tolerance") {
  const double a[5] = {1.0, 2.0, 2.0 - 1e-12, 2.0, 0.0};
  CHECK(greedy_action(a) == 1);
  const double b[5] = {2.0 - 1e-12, 2.0, 0.0, 0.0, 0.0};
  CHECK(greedy_action(b) == 0);
  const double c[5] = {0.0, 0.0, 0.0, 0.0, 0.0};
  CHECK(greedy_action(c) == 0);
}

TEST_CASE("rollouts follow the dynamics and collect the task's rewards") {
  Scenario sc("four-rooms", TaskClass::Dsp);
  const Task task = boolean_task(all_goal_sets(4)[0b0001], sc.family.spec());  // only a
  const Evf evf = solve_evf(sc.family, task);
  const auto start = static_cast<std::size_t>(sc.domain.state_at({1, 1}));
  const Trajectory t = rollout(sc.family, task, evf.greedy_policy(), start, 100);
  CHECK(t.terminated);
  CHECK(t.goal == 0);
  CHECK(t.states.size() == 5);  // four moves to (3,3)
  CHECK(t.ret == doctest::Approx(4 * -0.1 + 2.0));
}

TEST_CASE("policy evaluation: the optimal policy's value is V*, also under slip; an improper policy is -inf in DSP") {
  for (double slip : {0.0, 0.2}) {
    Scenario sc("four-rooms", TaskClass::Dsp, slip);
    const Task task = boolean_task(all_goal_sets(4)[0b0110], sc.family.spec());
    const auto q = solve_q(sc.family, task);
    const PolicyValues pv = policy_values(sc.family, task, greedy_policy_of_q(q));
    CHECK(pv.proper);
    CHECK(max_abs_difference(pv.v, values_of_q(q)) < 1e-9);
  }
  Scenario sc("four-rooms", TaskClass::Dsp);
  const std::vector<int> always_up(sc.domain.state_count(), kUp);
  const PolicyValues pv = policy_values(sc.family, task_sup(4, sc.family.spec()), always_up);
  CHECK_FALSE(pv.proper);
  CHECK(std::isinf(pv.v[0]));
}

TEST_CASE("a task with its own absorbing set: STAY at an undesired goal does not end the episode") {
  Scenario sc("four-rooms", TaskClass::Dsp);
  Task task = boolean_task(all_goal_sets(4)[0b0001], sc.family.spec());  // only a
  task.stops = {true, false, false, false};
  const auto b = sc.domain.goal_state(1);
  CHECK_FALSE(sc.family.ends_episode(task, b, kStay));
  CHECK(sc.family.ends_episode(task, sc.domain.goal_state(0), kStay));
  const auto q = solve_q(sc.family, task);
  // staying on b costs a step and leaves the agent where it was
  CHECK(q[b * 5 + kStay] == doctest::Approx(-0.1 + values_of_q(q)[b]));
  Task nothing = task_inf(4, sc.family.spec());
  nothing.stops = {false, false, false, false};
  CHECK_THROWS_AS(solve_q(sc.family, nothing), std::runtime_error);
}

TEST_CASE("a solve that does not converge is an error, not a result") {
  Scenario sc("four-rooms", TaskClass::Discounted, 0.2);
  const Task task = boolean_task(all_goal_sets(4)[0b1001], sc.family.spec());
  SolveOptions few;
  few.max_sweeps = 3;  // with slip the values need many more sweeps
  CHECK_THROWS_WITH_AS(solve_evf(sc.family, task, few), doctest::Contains("did not converge in 3 sweeps"), std::runtime_error);
}
