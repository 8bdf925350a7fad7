#include <doctest/doctest.h>

#include <cmath>

#include "algebra/algebra.hpp"
#include "fixtures.hpp"
#include "algebra/boolean_laws.hpp"

using namespace ta;
using namespace ta::test;

namespace {

double distance(const Task& x, const Task& y) {
  double m = 0;
  for (std::size_t g = 0; g < x.goal_reward.size(); ++g) m = std::max(m, std::abs(x.goal_reward[g] - y.goal_reward[g]));
  return m;
}

// The largest violation of a law over every (a, b, c) drawn from `tasks`.
double violation(const BooleanLaw& law, const std::vector<Task>& tasks, const RewardSpec& spec) {
  const TaskExpr lhs = parse_expr(law.lhs, law_variables());
  const TaskExpr rhs = parse_expr(law.rhs, law_variables());
  double worst = 0;
  for (const auto& a : tasks)
    for (const auto& b : tasks)
      for (const auto& c : tasks) {
        const std::vector<Task> abc{a, b, c};
        TaskRewardAlgebra alg{a.goal_reward.size(), spec, &abc};
        worst = std::max(worst, distance(evaluate(lhs, alg), evaluate(rhs, alg)));
      }
  return worst;
}

}  // namespace

TEST_CASE("every Boolean axiom holds on the rewards of the 16 Four Rooms tasks, both classes") {
  for (TaskClass c : {TaskClass::Dsp, TaskClass::Discounted}) {
    const RewardSpec spec = RewardSpec::for_class(c, 20);
    std::vector<Task> tasks;
    for (const auto& s : all_goal_sets(4)) tasks.push_back(boolean_task(s, spec));
    for (const auto& law : boolean_laws()) {
      CAPTURE(law.name);
      CAPTURE(class_name(c));
      CHECK(violation(law, tasks, spec) <= 1e-12);
    }
  }
}

TEST_CASE("dense rewards form a De Morgan algebra, not a Boolean one (thesis Fig. 3.2)") {
  const GridMap m = load_shipped_map("xy-plane");
  const RewardSpec spec = RewardSpec::dsp(20);
  std::vector<Task> dense;
  for (const auto& t : m.tasks)
    if (t.dense) dense.push_back(dense_task(t.levels, spec));
  REQUIRE(dense.size() == 4);
  for (const auto& law : boolean_laws()) {
    CAPTURE(law.name);
    const double v = violation(law, dense, spec);
    if (law.de_morgan) CHECK(v < 1e-12);
    else if (std::string(law.lhs) != "a ^ b") CHECK(v > 0.5);  // fails by a wide margin, not by rounding
  }
  // Fig. 3.2f: (L ∧ ¬L) ∧ (D ∧ ¬D) is not the bottom task but "go to the centre"
  std::vector<std::string> names;
  const TaskExpr e = parse_expr_open("(Left_dense & !Left_dense) & (Down_dense & !Down_dense)", names);
  std::vector<Task> bases;
  for (const auto& n : names) bases.push_back(dense_task(m.find_task(n)->levels, spec));
  TaskRewardAlgebra alg{m.goals.size(), spec, &bases};
  const Task centre = evaluate(e, alg);
  const auto mid = static_cast<std::size_t>(m.goal_at({6, 6}));
  const auto corner = static_cast<std::size_t>(m.goal_at({1, 1}));
  CHECK(centre.goal_reward[mid] == doctest::Approx(spec.r_empty + 0.5 * (spec.r_full - spec.r_empty)));
  CHECK(centre.goal_reward[corner] == doctest::Approx(spec.r_empty));
  for (double r : centre.goal_reward) CHECK(r <= centre.goal_reward[mid] + 1e-12);
}

TEST_CASE("Proposition 3.5.1: F(P(G)) -> M commutes with every expression") {
  const RewardSpec spec = RewardSpec::dsp(20);
  const auto sets = all_goal_sets(4);
  std::vector<std::string> names{"a", "b"};
  for (const char* text : {"a | b", "a & !b", "(a | b) & !(a & b)", "a ^ b", "!(a ^ !b) | 0", "1 & a"}) {
    const TaskExpr e = parse_expr(text, names);
    for (const auto& x : sets)
      for (const auto& y : sets) {
        const std::vector<GoalSet> gs{x, y};
        const std::vector<Task> ts{boolean_task(x, spec), boolean_task(y, spec)};
        const GoalSet set = evaluate(e, GoalSetAlgebra{4, &gs});
        const Task task = evaluate(e, TaskRewardAlgebra{4, spec, &ts});
        CHECK(distance(task, boolean_task(set, spec)) < 1e-12);
        CHECK(desired_goals(task, spec) == set);
      }
  }
}

TEST_CASE("reward constants of the authors' code and r̄_MIN from the diameter (thesis 4.2.2)") {
  const RewardSpec d = RewardSpec::dsp(22);
  CHECK(d.rbar_min == doctest::Approx(-46.2));  // the reference code's bound D = 22
  const RewardSpec d20 = RewardSpec::dsp(20);
  CHECK(d20.rbar_min == doctest::Approx(-42.0));
  CHECK(d20.gamma == 1.0);
  const RewardSpec g = RewardSpec::discounted();
  CHECK(g.gamma == 0.95);
  CHECK(g.rbar_min == 0.0);
  CHECK(g.step_reward == 0.0);
  CHECK(g.r_full == 2.0);
  CHECK(desired_goals(dense_task({0.5, 1, 0, 0}, d), d) == std::nullopt);
}
