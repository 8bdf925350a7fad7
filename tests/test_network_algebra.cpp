// Zero-shot composition of networks: the EVF algebra over batches of values is the tables' one
// (checked on the exact EVFs, where the homomorphism must hold to float precision), Q̄_INF follows
// from Q̄_SUP under every reward convention a network is trained with, and a network set composes
// the predicates it has no network for.
#include <doctest/doctest.h>

#include "dqn/dqn_eval.hpp"
#include "dqn/extended_dqn.hpp"
#include "game/game_oracle.hpp"
#include "dqn/network_set.hpp"
#include "game/objects.hpp"
#include "algebra/task_lattice.hpp"

using namespace ta;

namespace {

// An exact EVF (object order) as the values of fixed_layout_queries (sample s * 6 + g).
std::vector<float> as_batch(const Evf& e, int actions) {
  std::vector<float> out;
  for (std::size_t s = 0; s < e.states; ++s)
    for (std::size_t g = 0; g < e.goals; ++g)
      for (int a = 0; a < actions; ++a) out.push_back(static_cast<float>(e.at(s, g, a)));
  return out;
}

double max_gap(const std::vector<float>& a, const std::vector<float>& b) {
  double m = 0;
  for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, std::abs(static_cast<double>(a[i]) - b[i]));
  return m;
}

// The learners' reward conventions: the setting's own (γ = 1 and r̄_MIN from the diameter for
// dsp), and the CPU defaults (a bootstrap γ < 1 with a step reward, wrong-goal reward -2).
std::vector<std::pair<game::Setting, RewardSpec>> conventions() {
  std::vector<std::pair<game::Setting, RewardSpec>> out;
  for (game::Setting s : {game::Setting::Dsp, game::Setting::Discounted}) {
    out.emplace_back(s, game::reward_spec_of(s));
    RewardSpec cpu = game::reward_spec_of(s);
    cpu.gamma = dqn::DqnOptions::cpu(s).gamma;
    cpu.rbar_min = dqn::DqnOptions::cpu(s).wrong_goal_reward;
    out.emplace_back(s, cpu);
  }
  return out;
}

}  // namespace

TEST_CASE("Q̄_INF from Q̄_SUP equals the exact Q̄_INF under every learner's rewards") {
  for (const auto& [setting, spec] : conventions()) {
    CAPTURE(game::setting_name(setting));
    CAPTURE(spec.gamma);
    const game::GameOracle oracle(setting, spec);
    const int actions = static_cast<int>(game::action_count(setting));
    const dqn::QueryBatch q = dqn::fixed_layout_queries(dqn::GameInputs(10), setting);
    const std::vector<float> sup = as_batch(oracle.evf(GoalSet(6, true)), actions);
    const std::vector<float> inf = dqn::inf_values_from_sup(sup, q.ends_elsewhere, spec);
    CHECK(max_gap(inf, as_batch(oracle.evf(GoalSet(6, false)), actions)) < 1e-4);
  }
}

TEST_CASE("composing exact values over batches gives every one of the 64 tasks' exact EVF") {
  BaseTasks gens;
  for (const std::string& n : game::generator_names()) {
    gens.names.push_back(n);
    gens.sets.push_back(game::desired_objects(game::parse_game_task(n)));
  }
  const std::vector<GeneratedTask> tasks = TaskLattice(6, gens).enumerate();
  REQUIRE(tasks.size() == 64);
  for (const auto& [setting, spec] : conventions()) {
    CAPTURE(game::setting_name(setting));
    const game::GameOracle oracle(setting, spec);
    const int actions = static_cast<int>(game::action_count(setting));
    const dqn::QueryBatch q = dqn::fixed_layout_queries(dqn::GameInputs(10), setting);
    dqn::NetworkValues v;
    v.actions = actions;
    for (const GoalSet& g : gens.sets) v.bases.push_back(as_batch(oracle.evf(g), actions));
    v.sup = as_batch(oracle.evf(GoalSet(6, true)), actions);
    v.inf = dqn::inf_values_from_sup(v.sup, q.ends_elsewhere, spec);  // no table for INF: derived
    double worst = 0;
    for (const GeneratedTask& t : tasks) worst = std::max(worst, max_gap(dqn::compose_values(t.expression.expr, v), as_batch(oracle.evf(t.goals), actions)));
    CHECK(worst < 1e-4);
  }
}

TEST_CASE("a network set composes the predicates it has no network for, and refuses what it cannot make") {
  auto net = [](const std::string& task, std::uint64_t seed) {
    dqn::NamedNetwork n{task, nn::Network<float>(nn::compact_architecture(5))};
    Rng rng(seed);
    n.network.init(rng);
    return n;
  };
  const RewardSpec spec = game::reward_spec_of(game::Setting::Dsp);
  std::vector<dqn::NamedNetwork> nets;
  for (const char* t : {"Blue", "Purple", "Square", "1"}) nets.push_back(net(t, nets.size() + 1));
  dqn::NetworkSet set(game::Setting::Dsp, std::move(nets), spec);
  CHECK(set.learned_tasks() == std::vector<std::string>{"Blue", "Purple", "Square"});
  const dqn::QueryBatch q = dqn::fixed_layout_queries(dqn::GameInputs(40), game::Setting::Dsp);
  const dqn::NetworkValues v = set.predicate_values(q);
  REQUIRE(v.bases.size() == 5);  // Blue, Purple, Beige, Square, Circle
  // Beige is made by its minimal expression Blue ^ !Purple and Circle as !Square, by the same algebra
  dqn::NetworkValues learned{{v.bases[0], v.bases[1], v.bases[3]}, v.sup, v.inf, v.actions};
  std::vector<std::string> names{"Blue", "Purple", "Square"};
  CHECK(v.bases[2] == dqn::compose_values(parse_expr("Blue ^ !Purple", names), learned));
  CHECK(v.bases[4] == dqn::compose_values(parse_expr("!Square", names), learned));
  CHECK(set.goals_of(set.parse("Beige | Circle")).count() == 4);

  std::vector<dqn::NamedNetwork> two;
  for (const char* t : {"Blue", "Square", "1"}) two.push_back(net(t, two.size() + 7));
  dqn::NetworkSet partial(game::Setting::Dsp, std::move(two), spec);
  CHECK_NOTHROW(partial.parse("Blue & !Square"));
  const std::vector<std::string> sixteen = partial.generated_tasks();
  CHECK(sixteen.size() == 16);  // Blue and Square make four classes of objects
  for (const std::string& t : sixteen) CHECK_NOTHROW(partial.parse(t));
  CHECK(set.generated_tasks().size() == 64);
  CHECK_THROWS_WITH_AS(partial.parse("Purple"), doctest::Contains("Purple cannot be composed from the networks of Blue, Square"), std::invalid_argument);
  // a network of an expression separates no predicate: refused with the reason, at training as here
  std::vector<dqn::NamedNetwork> of_expression;
  for (const char* t : {"Blue | Square", "Purple", "1"}) of_expression.push_back(net(t, of_expression.size() + 3));
  CHECK_THROWS_WITH_AS(dqn::NetworkSet(game::Setting::Dsp, std::move(of_expression), spec), doctest::Contains("a network of the expression 'Blue | Square' cannot be composed"),
                       std::invalid_argument);
  CHECK(dqn::network_task_problem("SUP").empty());
  CHECK(dqn::network_task_problem("Circle").empty());
  CHECK_FALSE(dqn::network_task_problem("!Circle").empty());
  std::vector<dqn::NamedNetwork> no_sup;
  no_sup.push_back(net("Blue", 1));
  CHECK_THROWS_WITH_AS(dqn::NetworkSet(game::Setting::Dsp, std::move(no_sup), spec), doctest::Contains("no SUP network"), std::invalid_argument);
}

TEST_CASE("the relaxed game's exact EVF: its GPI value is each layout's optimal return; a goal no episode ends at is worth r / (1 - gamma)") {
  Rng rng(21);
  const RewardSpec game_rewards = game::reward_spec_of(game::Setting::Relaxed);
  RewardSpec cpu = game_rewards;
  cpu.gamma = 0.95;
  cpu.rbar_min = -2.0;  // = -0.1 / (1 - 0.95)
  REQUIRE(dqn::unreached_goal_value(cpu) == -2.0f);
  RewardSpec other = cpu;
  other.rbar_min = -29.4;
  CHECK_FALSE(dqn::unreached_goal_value(other));
  CHECK_FALSE(dqn::unreached_goal_value(game_rewards));  // γ = 1
  for (const char* task : {"Blue", "Square", "Purple | Circle", "1"}) {
    const GoalSet desired = game::desired_objects(game::parse_game_task(task));
    for (int k = 0; k < 50; ++k) {
      const game::Layout l = game::random_layout(rng);
      game::ObjectMask all;
      all.fill(true);
      const std::vector<double> q = game::relaxed_evf(l, all, desired, game_rewards);
      const std::size_t p = static_cast<std::size_t>(l.player.row * game::kBoardSize + l.player.col);
      double v = -INFINITY;
      for (std::size_t g : desired.members())
        for (std::size_t a = 0; a < 4; ++a) v = std::max(v, q[(p * game::kObjects + g) * 4 + a]);
      CHECK(v == doctest::Approx(*game::relaxed_optimal_return(l, desired)).epsilon(1e-12));
      // under r̄_MIN = r / (1 - γ) every undesired goal's value is that constant, at every cell
      // and move; under another r̄_MIN it is not
      const std::vector<double> c = game::relaxed_evf(l, all, desired, cpu), d = game::relaxed_evf(l, all, desired, other);
      bool constant = true, varies = false;
      for (std::size_t g = 0; g < game::kObjects; ++g) {
        if (desired.contains(g)) continue;
        for (std::size_t cell = 0; cell < 100; ++cell)
          for (std::size_t a = 0; a < 4; ++a) {
            const double x = c[(cell * game::kObjects + g) * 4 + a], y = d[(cell * game::kObjects + g) * 4 + a];
            if (std::isnan(x)) continue;
            constant = constant && std::abs(x + 2.0) < 1e-9;
            varies = varies || std::abs(y + 2.0) > 0.1;
          }
      }
      CHECK(constant);
      if (desired.count() < game::kObjects) CHECK(varies);
    }
  }
}

TEST_CASE("a network without some goals is read as the constant there, and refused under rewards where that is unknown") {
  auto net = [](const std::string& task, std::uint64_t seed, std::vector<bool> goals) {
    dqn::NamedNetwork n{task, nn::Network<float>(nn::compact_architecture(5)), std::move(goals)};
    Rng rng(seed);
    n.network.init(rng);
    return n;
  };
  const std::vector<bool> all(6, true), blue_only{false, false, false, false, true, true};
  RewardSpec cpu = game::reward_spec_of(game::Setting::Dsp);
  cpu.gamma = 0.95;
  cpu.rbar_min = -2.0;
  std::vector<dqn::NamedNetwork> nets;
  nets.push_back(net("Blue", 1, blue_only));
  nets.push_back(net("Square", 2, all));
  nets.push_back(net("1", 3, all));
  dqn::NetworkSet set(game::Setting::Dsp, std::move(nets), cpu);
  const dqn::QueryBatch q = dqn::fixed_layout_queries(dqn::GameInputs(40), game::Setting::Dsp);
  const dqn::NetworkValues v = set.predicate_values(q);
  std::size_t constant = 0, other = 0;
  for (std::size_t i = 0; i < v.bases[0].size(); ++i) {
    const bool blue_goal = q.goals[i / 5] >= 4;
    if (!blue_goal) constant += v.bases[0][i] == -2.0f;
    else other += v.bases[0][i] != -2.0f;
  }
  CHECK(constant == 58 * 4 * 5);
  CHECK(other == 58 * 2 * 5);
  std::vector<dqn::NamedNetwork> again;
  again.push_back(net("Blue", 1, blue_only));
  again.push_back(net("1", 3, all));
  CHECK_THROWS_WITH_AS(dqn::NetworkSet(game::Setting::Dsp, std::move(again), game::reward_spec_of(game::Setting::Dsp)),
                       doctest::Contains("was not trained on the goal purple-square"), std::invalid_argument);
}
