#include <doctest/doctest.h>

#include <bit>
#include <cmath>
#include <limits>
#include <random>


#include "algebra/task_lattice.hpp"
#include "evf/rollouts.hpp"
#include "evf/evf_algebra.hpp"
#include "evf/exact_solver.hpp"
#include "fixtures.hpp"
#include "algebra/boolean_laws.hpp"
#include "support/rng.hpp"

using namespace ta;
using namespace ta::test;

namespace {

struct Bounds {
  Evf sup, inf;
};

Bounds bounds_of(const TaskFamily& f) {
  return {solve_evf(f, task_sup(f.goals(), f.spec())), solve_evf(f, task_inf(f.goals(), f.spec()))};
}

// Composition by one whole-tensor pass per operator: the obvious reference for the fused pass.
Evf compose_naive(const TaskExpr& e, const std::vector<const Evf*>& b, const Evf& sup, const Evf& inf) {
  auto zip = [](Evf x, const Evf& y, auto f) {
    for (std::size_t i = 0; i < x.q.size(); ++i) x.q[i] = f(x.q[i], y.q[i]);
    return x;
  };
  switch (e.op) {
    case Op::Top: return sup;
    case Op::Bottom: return inf;
    case Op::Base: return *b[static_cast<std::size_t>(e.base)];
    case Op::Not: {
      Evf x = compose_naive(*e.lhs, b, sup, inf);
      for (std::size_t i = 0; i < x.q.size(); ++i) x.q[i] = sup.q[i] + inf.q[i] - x.q[i];
      return x;
    }
    case Op::And: return zip(compose_naive(*e.lhs, b, sup, inf), compose_naive(*e.rhs, b, sup, inf), [](double p, double q) { return std::min(p, q); });
    case Op::Or: return zip(compose_naive(*e.lhs, b, sup, inf), compose_naive(*e.rhs, b, sup, inf), [](double p, double q) { return std::max(p, q); });
    case Op::Xor: {
      const Evf x = compose_naive(*e.lhs, b, sup, inf), y = compose_naive(*e.rhs, b, sup, inf);
      const Evf j = zip(x, y, [](double p, double q) { return std::max(p, q); });
      Evf m = zip(x, y, [](double p, double q) { return std::min(p, q); });
      for (std::size_t i = 0; i < m.q.size(); ++i) m.q[i] = sup.q[i] + inf.q[i] - m.q[i];
      return zip(j, m, [](double p, double q) { return std::min(p, q); });
    }
  }
  return inf;
}

}  // namespace

TEST_CASE("every Boolean axiom holds on the exact EVFs of all 16 Four Rooms tasks, both classes") {
  for (TaskClass c : {TaskClass::Dsp, TaskClass::Discounted}) {
    Scenario sc("four-rooms", c);
    const Bounds bd = bounds_of(sc.family);
    std::vector<Evf> evfs;
    for (const auto& s : all_goal_sets(4)) evfs.push_back(solve_evf(sc.family, boolean_task(s, sc.family.spec())));
    for (const auto& law : boolean_laws()) {
      CAPTURE(law.name);
      CAPTURE(class_name(c));
      const TaskExpr lhs = parse_expr(law.lhs, law_variables());
      const TaskExpr rhs = parse_expr(law.rhs, law_variables());
      double worst = 0;
      for (const auto& a : evfs)
        for (const auto& b : evfs)
          for (const auto& cc : evfs) {
            const std::vector<const Evf*> abc{&a, &b, &cc};
            worst = std::max(worst, max_abs_difference(compose(lhs, abc, bd.sup, bd.inf).q, compose(rhs, abc, bd.sup, bd.inf).q));
          }
      CHECK(worst <= 1e-12);
    }
  }
}

TEST_CASE("Theorems 5.2.1-5.2.3: composed exact EVFs equal directly solved ones, all 16 tasks") {
  for (TaskClass c : {TaskClass::Dsp, TaskClass::Discounted}) {
    Scenario sc("four-rooms", c);
    const Bounds bd = bounds_of(sc.family);
    const TaskLattice lattice(4, named_boolean_tasks(sc.domain.map()));
    REQUIRE(lattice.separates_all_goals());
    std::vector<Evf> gens;
    for (const auto& s : lattice.bases().sets) gens.push_back(solve_evf(sc.family, boolean_task(s, sc.family.spec())));
    const std::vector<const Evf*> ptrs{&gens[0], &gens[1]};
    const auto tasks = lattice.enumerate();
    REQUIRE(tasks.size() == 16);
    for (const auto& t : tasks) {
      CAPTURE(print_expr(t.expression.expr, lattice.bases().names));
      const Task task = boolean_task(t.goals, sc.family.spec());
      const Evf direct = solve_evf(sc.family, task);
      const Evf composed = compose(t.expression.expr, ptrs, bd.sup, bd.inf);
      CHECK(max_abs_difference(composed.q, direct.q) <= 1e-9);
      CHECK(max_abs_difference(composed.q, compose_naive(t.expression.expr, ptrs, bd.sup, bd.inf).q) == 0.0);
      // section 5.3: the same EVF built from Q̄_SUP and Q̄_INF alone
      CHECK(max_abs_difference(evf_of_goal_set(t.goals, bd.sup, bd.inf).q, direct.q) <= 1e-9);
      const auto ev = returns_from_every_start(sc.family, task, composed.greedy_policy(), direct.values());
      CHECK(ev.optimal_starts == sc.domain.state_count());
    }
  }
}

TEST_CASE("homomorphism on the 40-goal map, a seeded sample of tasks") {
  Scenario sc("four-rooms-40", TaskClass::Dsp);
  const Bounds bd = bounds_of(sc.family);
  const TaskLattice lattice(40, named_boolean_tasks(sc.domain.map()));
  REQUIRE(lattice.separates_all_goals());
  std::vector<Evf> gens;
  std::vector<const Evf*> ptrs;
  for (const auto& s : lattice.bases().sets) gens.push_back(solve_evf(sc.family, boolean_task(s, sc.family.spec())));
  for (const auto& e : gens) ptrs.push_back(&e);
  Rng rng(3);
  for (int i = 0; i < 12; ++i) {
    GoalSet set(40);
    for (std::size_t g = 0; g < 40; ++g)
      if (rng.below(2)) set.insert(g);
    const auto ex = lattice.express(set);
    REQUIRE(ex.expressible);
    const Task task = boolean_task(set, sc.family.spec());
    const Evf direct = solve_evf(sc.family, task);
    CHECK(max_abs_difference(compose(ex.expression->expr, ptrs, bd.sup, bd.inf).q, direct.q) <= 1e-9);
    CHECK(max_abs_difference(evf_of_goal_set(set, bd.sup, bd.inf).q, direct.q) <= 1e-9);
  }
}

TEST_CASE("Theorem 5.2.2 on dense rewards: De Morgan composition of the xy-plane EVFs") {
  Scenario sc("xy-plane", TaskClass::Dsp);
  const Bounds bd = bounds_of(sc.family);
  const GridMap& m = sc.domain.map();
  std::vector<std::string> names;
  std::vector<Task> tasks;
  std::vector<Evf> evfs;
  for (const char* n : {"Left_dense", "Down_dense"}) {
    names.push_back(n);
    tasks.push_back(dense_task(m.find_task(n)->levels, sc.family.spec()));
    evfs.push_back(solve_evf(sc.family, tasks.back()));
  }
  const std::vector<const Evf*> ptrs{&evfs[0], &evfs[1]};
  for (const char* text : {"Left_dense | Down_dense", "Left_dense & Down_dense", "!Left_dense", "!(Left_dense | Down_dense)",
                           "(Left_dense & !Left_dense) & (Down_dense & !Down_dense)"}) {
    CAPTURE(text);
    const TaskExpr e = parse_expr(text, names);
    const Task composed_task = evaluate(e, TaskRewardAlgebra{m.goals.size(), sc.family.spec(), &tasks});
    CHECK(max_abs_difference(compose(e, ptrs, bd.sup, bd.inf).q, solve_evf(sc.family, composed_task).q) <= 1e-9);
  }
}

TEST_CASE("fused composition matches the per-operator reference on random tensors, any length") {
  Rng rng(5);
  for (std::size_t states : {1, 3, 52, 103}) {
    auto random_evf = [&] {
      Evf e(states, 7);
      for (double& x : e.q) x = rng.uniform() * 4 - 2;
      return e;
    };
    const Evf a = random_evf(), b = random_evf(), sup = random_evf(), inf = random_evf();
    const std::vector<const Evf*> ptrs{&a, &b};
    std::vector<std::string> names{"a", "b"};
    for (const char* text : {"a", "!a", "a ^ b", "(a | !b) & !(a & 1) | 0"}) {
      const TaskExpr e = parse_expr(text, names);
      CHECK(max_abs_difference(compose(e, ptrs, sup, inf).q, compose_naive(e, ptrs, sup, inf).q) == 0.0);
    }
  }
}

TEST_CASE("composition refuses mismatched shapes") {
  const Evf a(3, 2), b(4, 2), sup(3, 2), inf(3, 2);
  std::vector<std::string> names{"a", "b"};
  const std::vector<const Evf*> ptrs{&a, &b};
  CHECK_THROWS_AS(compose(parse_expr("a | b", names), ptrs, sup, inf), std::invalid_argument);
}

TEST_CASE("the composition loops' builds agree bit for bit: the baseline, and AVX2 where this CPU has it") {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-50, 50);
  const double special[] = {0.0, -0.0, std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                            std::numeric_limits<double>::quiet_NaN(), 1e-310, -42.0};
  std::vector<const kernels::Build*> builds{&kernels::baseline_build()};
  if (kernels::avx2_build()) builds.push_back(kernels::avx2_build());
  MESSAGE("builds checked: " << builds.size() << "; chosen: " << std::string(kernels::chosen_build().name));
  auto bits = [](double x) { return std::bit_cast<std::uint64_t>(x); };
  for (std::size_t n : {0, 1, 3, 4, 7, 8, 17, 256, 1001}) {
    std::vector<double> a(n), b(n), c(n);
    for (std::size_t i = 0; i < n; ++i) {
      a[i] = i % 5 == 0 ? special[i % 7] : u(rng);
      b[i] = i % 3 == 0 ? special[(i + 2) % 7] : u(rng);
      c[i] = u(rng);
    }
    for (const kernels::Build* k : builds) {
      CAPTURE(k->name);
      CAPTURE(n);
      std::vector<double> mx(n), mn(n), cm(n);
      k->max(a.data(), b.data(), mx.data(), n);
      k->min(a.data(), b.data(), mn.data(), n);
      k->complement(a.data(), b.data(), c.data(), cm.data(), n);
      // against the definitions, written here once more
      for (std::size_t i = 0; i < n; ++i) {
        CHECK(bits(mx[i]) == bits(a[i] > b[i] ? a[i] : b[i]));
        CHECK(bits(mn[i]) == bits(a[i] < b[i] ? a[i] : b[i]));
        const double want = (a[i] + b[i]) - c[i];
        CHECK((bits(cm[i]) == bits(want) || (std::isnan(cm[i]) && std::isnan(want))));
      }
    }
  }
}
