#include <doctest/doctest.h>

#include "algebra/task_lattice.hpp"
#include "evf/rollouts.hpp"
#include "evf/evf_algebra.hpp"
#include "evf/exact_solver.hpp"
#include "fixtures.hpp"
#include "learn/learning.hpp"
#include "learn/learning_run.hpp"
#include "algebra/map_tasks.hpp"
#include "learn/model_learner.hpp"
#include "learn/tabular_learner.hpp"

using namespace ta;
using namespace ta::test;

namespace {

// Learns one task's EVF by Algorithm 1 until every entry is within 1e-5 of the exact one.
Evf learn_evf(const TaskFamily& f, const Task& task, std::uint64_t seed, long* steps = nullptr) {
  const Evf exact = solve_evf(f, task);
  LearnerOptions o;
  o.seed = seed;
  o.target = &exact.q;
  ExtendedQLearning learner(f, task, o);
  const LearnerProgress p = learner.step(5'000'000);
  REQUIRE(p.converged);
  CHECK_FALSE(p.diverged);
  CHECK(max_abs_difference(learner.evf().q, exact.q) <= 1e-5);
  if (steps) *steps = p.steps;
  return learner.snapshot();
}

}  // namespace

TEST_CASE("extended Q-learning converges to the exact EVF; composed learned EVFs act optimally, both classes") {
  for (TaskClass c : {TaskClass::Dsp, TaskClass::Discounted}) {
    CAPTURE(class_name(c));
    Scenario sc("four-rooms", c);
    const RewardSpec& spec = sc.family.spec();
    const TaskLattice lattice(4, named_boolean_tasks(sc.domain.map()));
    const Evf sup = learn_evf(sc.family, task_sup(4, spec), 11);
    const Evf inf = learn_evf(sc.family, task_inf(4, spec), 12);
    std::vector<Evf> learned;
    for (std::size_t j = 0; j < lattice.bases().sets.size(); ++j)
      learned.push_back(learn_evf(sc.family, boolean_task(lattice.bases().sets[j], spec), 20 + j));
    const std::vector<const Evf*> ptrs{&learned[0], &learned[1]};
    for (const auto& t : lattice.enumerate()) {
      CAPTURE(print_expr(t.expression.expr, lattice.bases().names));
      const Task task = boolean_task(t.goals, spec);
      const Evf composed = compose(t.expression.expr, ptrs, sup, inf);
      const auto ev = returns_from_every_start(sc.family, task, composed.greedy_policy(), values_of_q(solve_q(sc.family, task)));
      CHECK(ev.optimal_starts == sc.domain.state_count());
    }
  }
}

TEST_CASE("the reference protocol: eql needs several times the samples of ql (thesis Fig. 4.5)") {
  const GridDomain d(load_shipped_map("four-rooms"));
  const TaskFamily f(d, RewardSpec::dsp(d.diameter(), -0.01, -0.01, 1.0));
  GoalSet top(4);
  top.insert(0);
  top.insert(1);
  const Task task = boolean_task(top, f.spec());
  const Evf exact = solve_evf(f, task);
  const auto q = solve_q(f, task);
  double eql = 0, ql = 0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    long steps = 0;
    learn_evf(f, task, seed, &steps);
    eql += static_cast<double>(steps);
    LearnerOptions o;
    o.seed = seed;
    o.target = &q;
    QLearning standard(f, task, o);
    const auto p = standard.step(5'000'000);
    REQUIRE(p.converged);
    CHECK(max_abs_difference(standard.q(), q) <= 1e-5);
    ql += static_cast<double>(p.steps);
  }
  // the authors' code: 46,752 ± 3,256 and 13,242 ± 2,829 steps for task T (n = 10)
  CHECK(eql / 5 > 30000);
  CHECK(eql / 5 < 60000);
  CHECK(ql / 5 > 6000);
  CHECK(ql / 5 < 20000);
  CHECK(eql / ql > 2.0);
}

TEST_CASE("NOT without extra learning: for DSP, Q̄_INF = Q̄_SUP - (r_U - r_∅) except at other goals' STAY") {
  Scenario sc("four-rooms", TaskClass::Dsp);
  const RewardSpec& spec = sc.family.spec();
  const Evf sup = solve_evf(sc.family, task_sup(4, spec));
  const Evf inf = solve_evf(sc.family, task_inf(4, spec));
  for (std::size_t s = 0; s < sup.states; ++s)
    for (std::size_t g = 0; g < 4; ++g)
      for (int a = 0; a < 5; ++a) {
        const bool other_goal_stop = sc.domain.is_terminal(s, a) && static_cast<std::size_t>(sc.domain.goal_of(s)) != g;
        const double shift = other_goal_stop ? 0.0 : spec.r_full - spec.r_empty;
        CHECK(inf.at(s, g, a) == doctest::Approx(sup.at(s, g, a) - shift).epsilon(1e-12));
      }
}

TEST_CASE("learners refuse impossible settings and can be resumed") {
  Scenario sc("four-rooms", TaskClass::Dsp);
  LearnerOptions bad;
  bad.alpha = 0;
  CHECK_THROWS_AS(ExtendedQLearning(sc.family, task_sup(4, sc.family.spec()), bad), std::invalid_argument);
  LearnerOptions o;
  ExtendedQLearning a(sc.family, task_sup(4, sc.family.spec()), o), b(sc.family, task_sup(4, sc.family.spec()), o);
  a.step(3000);
  for (int i = 0; i < 30; ++i) b.step(100);
  CHECK(a.progress().steps == b.progress().steps);
  CHECK(a.evf().q == b.evf().q);  // stepping in pieces is the same run
}

TEST_CASE("stream: the base tasks and the bounds learned from one stream reach their exact EVFs") {
  for (TaskClass c : {TaskClass::Dsp, TaskClass::Discounted}) {
    CAPTURE(class_name(c));
    Scenario sc("four-rooms", c);
    const RewardSpec& spec = sc.family.spec();
    const TaskLattice lattice(4, named_boolean_tasks(sc.domain.map()));
    std::vector<Task> tasks{task_sup(4, spec), task_inf(4, spec)};
    for (const auto& s : lattice.bases().sets) tasks.push_back(boolean_task(s, spec));
    std::vector<Evf> exact;
    for (const auto& t : tasks) exact.push_back(solve_evf(sc.family, t));
    std::vector<const std::vector<double>*> targets;
    for (const auto& e : exact) targets.push_back(&e.q);
    LearnerOptions o;
    o.seed = 3;
    ExtendedQLearning stream(sc.family, tasks, o, targets);
    const auto p = stream.step(5'000'000);
    REQUIRE(p.converged);
    for (std::size_t k = 0; k < tasks.size(); ++k) CHECK(max_abs_difference(stream.evf(k).q, exact[k].q) <= 1e-5);
    // one stream for four tasks costs far less than four separate runs (each ~40k steps)
    CHECK(p.steps < 100000);
  }
}

TEST_CASE("model: exact Four Rooms EVFs in at most 5,000 environment steps, every seed") {
  for (TaskClass c : {TaskClass::Dsp, TaskClass::Discounted}) {
    Scenario sc("four-rooms", c);
    GoalSet top(4);
    top.insert(0);
    top.insert(1);
    const Task task = boolean_task(top, sc.family.spec());
    const Evf exact = solve_evf(sc.family, task);
    for (std::uint64_t seed = 1; seed <= 10; ++seed) {
      LearnerOptions o;
      o.seed = seed;
      o.target = &exact.q;
      ModelBasedExtendedLearner model(sc.family, {task}, o);
      const auto p = model.step(1'000'000);
      REQUIRE(p.converged);
      CHECK(max_abs_difference(model.evf().q, exact.q) <= 1e-5);
      CHECK(p.steps <= 5000);
      CHECK(p.steps >= 520);  // 104 states x 5 actions, each tried at least once
      CHECK(model.tried_pairs() == 520);
    }
  }
  Scenario slip("four-rooms", TaskClass::Dsp, 0.1);
  CHECK_THROWS_AS(ModelBasedExtendedLearner(slip.family, {task_sup(4, slip.family.spec())}, LearnerOptions{}), std::invalid_argument);
}

TEST_CASE("episode-budget mode stops after exactly that many episodes") {
  Scenario sc("four-rooms", TaskClass::Dsp);
  LearnerOptions o;
  o.episode_budget = 25;
  ExtendedQLearning e(sc.family, task_sup(4, sc.family.spec()), o);
  e.step(100'000'000);
  CHECK(e.progress().episodes == 25);
  QLearning q(sc.family, task_sup(4, sc.family.spec()), o);
  q.step(100'000'000);
  CHECK(q.progress().episodes == 25);
  // the reference's 500-episode protocol (rewards 2 / -0.1): composition of T, L and the bounds
  const TaskLattice lattice(4, named_boolean_tasks(sc.domain.map()));
  std::vector<Task> tasks;
  for (const auto& s : lattice.bases().sets) tasks.push_back(boolean_task(s, sc.family.spec()));
  tasks.push_back(task_sup(4, sc.family.spec()));
  LearnerOptions lo;
  lo.episode_budget = 500;
  lo.seed = 5;
  const LearnedTables t = learn_tables(sc.family, tasks, LearnerKind::Eql, lo);
  const Evf inf = inf_from_sup(sc.family, t.evfs[2]);
  const std::vector<const Evf*> ptrs{&t.evfs[0], &t.evfs[1]};
  std::size_t optimal = 0;
  for (const auto& task : lattice.enumerate()) {
    const Task tk = boolean_task(task.goals, sc.family.spec());
    const auto ev = returns_from_every_start(sc.family, tk, compose(task.expression.expr, ptrs, t.evfs[2], inf).greedy_policy(),
                                              values_of_q(solve_q(sc.family, tk)));
    optimal += ev.optimal_starts == sc.domain.state_count();
  }
  CHECK(optimal == 16);
}

TEST_CASE("a learning run stepped in small chunks gives exactly what learn_tables gives, every learner") {
  const Scenario fr("four-rooms", TaskClass::Dsp);
  const MapTasks named(fr.domain.map(), fr.family.spec());
  const std::vector<Task> tasks = {named.tasks[0], named.tasks[1], task_sup(fr.domain.goal_count(), fr.family.spec())};
  for (LearnerKind kind : {LearnerKind::Exact, LearnerKind::Eql, LearnerKind::Stream, LearnerKind::Model}) {
    const std::string learner = learner_name(kind);
    CAPTURE(learner);
    LearnerOptions opt;
    opt.seed = 7;
    const LearnedTables whole = learn_tables(fr.family, tasks, kind, opt);
    LearningRun run(fr.family, tasks, kind, opt);
    std::size_t chunks = 0;
    while (!run.finished()) {
      run.step(97);  // a chunk that divides nothing, so run boundaries fall mid-chunk
      ++chunks;
      REQUIRE(run.snapshot().size() == tasks.size());
    }
    CHECK(run.samples() == whole.samples);
    CHECK(run.converged() == whole.converged);
    const auto evfs = run.snapshot();
    for (std::size_t i = 0; i < tasks.size(); ++i) CHECK(evfs[i].q == whole.evfs[i].q);
    if (kind != LearnerKind::Exact) CHECK(chunks > 1);
  }
}

TEST_CASE("a learning run refuses standard Q-learning and an empty task list") {
  const Scenario fr("four-rooms", TaskClass::Dsp);
  const MapTasks named(fr.domain.map(), fr.family.spec());
  CHECK_THROWS_AS(LearningRun(fr.family, {named.tasks[0]}, LearnerKind::Ql, {}), std::invalid_argument);
  CHECK_THROWS_AS(LearningRun(fr.family, {}, LearnerKind::Eql, {}), std::invalid_argument);
}
