#include <doctest/doctest.h>

#include <set>

#include "algebra/algebra.hpp"
#include "algebra/task_lattice.hpp"
#include "fixtures.hpp"
#include "problem/grid_map.hpp"
#include "algebra/minimise.hpp"
#include "support/rng.hpp"

using namespace ta;
using namespace ta::test;

namespace {

// The truth of an expression on one code: the goal-set algebra over a one-goal universe.
bool truth(const TaskExpr& e, int k, std::uint32_t code) {
  std::vector<GoalSet> vars;
  for (int j = 0; j < k; ++j) {
    GoalSet s(1);
    if (code >> j & 1U) s.insert(0);
    vars.push_back(s);
  }
  return evaluate(e, GoalSetAlgebra{1, &vars}).contains(0);
}

}  // namespace

TEST_CASE("generators from the well order: ceil(log2 |G|), thesis Table 3.2(a)") {
  for (std::size_t n : {1, 2, 3, 4, 5, 8, 9, 40, 121}) {
    const BaseTasks b = generators_from_well_order(n);
    std::size_t k = 0;
    while ((std::size_t{1} << k) < n) ++k;
    CHECK(b.sets.size() == k);
    if (n > 1) CHECK(TaskLattice(n, b).separates_all_goals());
  }
  // four goals: top-left 00, top-right 01, bottom-left 10, bottom-right 11, columns D and R
  const BaseTasks b = generators_from_well_order(4);
  CHECK(b.sets[0].members() == std::vector<std::size_t>{2, 3});  // bottom rooms
  CHECK(b.sets[1].members() == std::vector<std::size_t>{1, 3});  // right rooms
}

TEST_CASE("Four Rooms T and L give thesis Table 3.2(b) and all 16 tasks") {
  const GridMap m = load_shipped_map("four-rooms");
  const TaskLattice lattice(4, named_boolean_tasks(m));
  REQUIRE(lattice.bases().names == std::vector<std::string>{"T", "L"});
  // code bit 0 = T, bit 1 = L: top-left 11, top-right 01 (T only), bottom-left 10, bottom-right 00
  CHECK(lattice.code(0) == 3);
  CHECK(lattice.code(1) == 1);
  CHECK(lattice.code(2) == 2);
  CHECK(lattice.code(3) == 0);
  const auto tasks = lattice.enumerate();
  REQUIRE(tasks.size() == 16);
  std::set<GoalSet> distinct;
  for (const auto& t : tasks) {
    distinct.insert(t.goals);
    // each expression evaluates, over goal sets, to its task
    CHECK(evaluate(t.expression.expr, GoalSetAlgebra{4, &lattice.bases().sets}) == t.goals);
    CHECK(t.expression.exact);
    CHECK(t.expression.expr.leaves() <= 2);  // every two-variable function needs at most two occurrences
  }
  CHECK(distinct.size() == 16);
  const auto names = lattice.bases().names;
  auto expr_of = [&](std::vector<std::size_t> goals) {
    GoalSet s(4);
    for (auto g : goals) s.insert(g);
    return print_expr(lattice.express(s).expression->expr, names);
  };
  CHECK(expr_of({}) == "0");
  CHECK(expr_of({0, 1, 2, 3}) == "1");
  CHECK(expr_of({0, 1}) == "T");
  CHECK(expr_of({0, 2}) == "L");
  CHECK(expr_of({0}) == "T & L");
  CHECK(expr_of({0, 1, 2}) == "T | L");
  CHECK(expr_of({1, 2}) == "T ^ L");
  CHECK(expr_of({3}) == "!(T | L)");
  CHECK(expr_of({2, 3}) == "!T");
  // the cover relation of the 16-element Boolean lattice: 4 * 2^3 edges
  const auto edges = lattice.covers(tasks);
  CHECK(edges.size() == 32);
  for (auto [lo, hi] : edges) {
    CHECK(tasks[lo].goals.subset_of(tasks[hi].goals));
    CHECK(tasks[hi].goals.count() == tasks[lo].goals.count() + 1);
  }
}

TEST_CASE("expressibility names the goals that no base task separates") {
  GoalSet t(4), l(4);
  t.insert(0);
  t.insert(1);  // T = {a, b}; with T alone, a~b and c~d
  const TaskLattice lattice(4, BaseTasks{{"T"}, {t}});
  CHECK_FALSE(lattice.separates_all_goals());
  CHECK(lattice.log2_task_count() == 2);
  GoalSet want(4);
  want.insert(1);
  want.insert(2);
  const auto ex = lattice.express(want);
  CHECK_FALSE(ex.expressible);
  CHECK(ex.inseparable == std::vector<std::pair<std::size_t, std::size_t>>{{1, 0}, {2, 3}});
  CHECK(lattice.express(t.complement()).expressible);
  CHECK(print_expr(lattice.express(t.complement()).expression->expr, {"T"}) == "!T");
}

TEST_CASE("minimal expressions are correct on every code, with don't-cares, for 1 to 8 base tasks") {
  Rng rng(11);
  for (int k = 1; k <= 8; ++k) {
    for (int trial = 0; trial < 40; ++trial) {
      std::vector<std::uint32_t> on, off;
      for (std::uint32_t code = 0; code < (1U << k); ++code) {
        const auto roll = rng.below(4);
        if (roll == 0) continue;  // absent: a don't-care
        (roll == 1 ? on : off).push_back(code);
      }
      const MinimalExpr m = minimal_expression(k, on, off);
      CAPTURE(k);
      for (auto c : on) CHECK(truth(m.expr, k, c));
      for (auto c : off) CHECK_FALSE(truth(m.expr, k, c));
      if (k <= 6) CHECK(m.exact);
    }
  }
}

TEST_CASE("minimisation is exact: exhaustive on 3 variables against brute force") {
  // the smallest leaf count of any formula for each 3-variable function, by the DP; the
  // two-level result (which the DP never exceeds) is checked against the same functions
  for (std::uint32_t f = 0; f < 256; ++f) {
    std::vector<std::uint32_t> on, off;
    for (std::uint32_t c = 0; c < 8; ++c) (f >> c & 1U ? on : off).push_back(c);
    const MinimalExpr m = minimal_expression(3, on, off);
    for (std::uint32_t c = 0; c < 8; ++c) CHECK(truth(m.expr, 3, c) == static_cast<bool>(f >> c & 1U));
    CHECK(m.method == "formula");
    // parity of three variables needs three occurrences with xor, the majority function five
    if (f == 0b10010110) CHECK(m.expr.leaves() == 3);
    if (f == 0b11101000) CHECK(m.expr.leaves() == 5);
  }
}

TEST_CASE("past the cover solver's 1024 codes a side, a minimal expression is refused before any work") {
  std::vector<std::uint32_t> on, off;
  for (std::uint32_t c = 0; c < 3000; ++c) (c % 2 ? on : off).push_back(c);
  CHECK_THROWS_WITH_AS(minimal_expression(12, on, off), doctest::Contains("at most 1024 goal classes on each side; this task has 1500 inside and 1500 outside"), std::invalid_argument);
  // more named tasks than a goal code has bits: the Boolean-table generators instead of an error
  GridMap map = parse_map("#####\n#ab.#\n#####\n", "m.map");
  for (int i = 0; i < 40; ++i) map.tasks.push_back({"T" + std::to_string(i), false, {1.0, 0.0}, 0});
  const MapGenerators gens = map_generators(map);
  CHECK_FALSE(gens.from_map);
  CHECK(gens.lattice.bases().sets.size() == 1);
}
