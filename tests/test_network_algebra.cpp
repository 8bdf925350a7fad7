// Zero-shot composition of networks: the EVF algebra over batches of values is the tables' one
// (checked on the exact EVFs, where the homomorphism must hold to float precision), Q̄_INF follows
// from Q̄_SUP under every reward convention a network is trained with, and a network set composes
// the predicates it has no network for.
#include <doctest/doctest.h>

#include "dqn_eval.hpp"
#include "extended_dqn.hpp"
#include "game_oracle.hpp"
#include "network_set.hpp"
#include "objects.hpp"
#include "task_lattice.hpp"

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
  const dqn::QueryBatch q = dqn::fixed_layout_queries(dqn::GameInputs(42), game::Setting::Dsp);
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
  CHECK_THROWS_WITH_AS(partial.parse("Purple"), doctest::Contains("Purple cannot be composed from the networks of Blue, Square"), std::invalid_argument);
  std::vector<dqn::NamedNetwork> no_sup;
  no_sup.push_back(net("Blue", 1));
  CHECK_THROWS_WITH_AS(dqn::NetworkSet(game::Setting::Dsp, std::move(no_sup), spec), doctest::Contains("no SUP network"), std::invalid_argument);
}
