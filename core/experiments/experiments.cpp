#include "experiments/experiments.hpp"

#include <cmath>
#include <stdexcept>

#include "algebra/task_lattice.hpp"
#include "evf/evf_algebra.hpp"
#include "support/rng.hpp"
#include "evf/exact_solver.hpp"
#include "learn/learning.hpp"
#include "problem/map_catalog.hpp"
#include "learn/model_learner.hpp"
#include "learn/tabular_learner.hpp"

namespace ta {

MeanSd mean_sd(const std::vector<double>& x) {
  MeanSd m;
  for (double v : x) m.mean += v / static_cast<double>(x.size());
  for (double v : x) m.sd += (v - m.mean) * (v - m.mean) / static_cast<double>(x.size() > 1 ? x.size() - 1 : 1);
  m.sd = std::sqrt(m.sd);
  return m;
}

std::vector<MeanSd> cumulative(const std::vector<std::vector<double>>& runs) {
  std::vector<MeanSd> out;
  if (runs.empty()) return out;
  std::vector<double> cum(runs.size(), 0.0);
  for (std::size_t t = 0; t < runs[0].size(); ++t) {
    for (std::size_t r = 0; r < runs.size(); ++r) cum[r] += runs[r][t];
    out.push_back(mean_sd(cum));
  }
  return out;
}

SampleCounts sample_counts(int runs, std::uint64_t seed, const Progress& progress) {
  const GridMap map = load_shipped_map("four-rooms");
  const GridDomain domain(map);
  const TaskFamily family(domain, RewardSpec::dsp(domain.diameter(), -0.01, -0.01, 1.0));
  const TaskLattice lattice(domain.goal_count(), named_boolean_tasks(map));
  const auto tasks = lattice.enumerate();
  const std::size_t n = tasks.size();
  SampleCounts out;
  for (const auto& t : tasks) out.tasks.push_back(print_expr(t.expression.expr, lattice.bases().names));
  out.eql.assign(static_cast<std::size_t>(runs), std::vector<double>(n));
  out.ql = out.model = out.eql;
  for (int r = 0; r < runs; ++r) {
    for (std::size_t t = 0; t < n; ++t) {
      const Task task = boolean_task(tasks[t].goals, family.spec());
      const Evf exact = solve_evf(family, task);
      const auto q = solve_q(family, task);
      LearnerOptions o;
      o.seed = seed + static_cast<std::uint64_t>(r) * 1000 + t;
      o.target = &exact.q;
      ExtendedQLearning e(family, task, o);
      const auto pe = e.step(50'000'000);
      o.target = &q;
      QLearning s(family, task, o);
      const auto ps = s.step(50'000'000);
      o.target = &exact.q;
      ModelBasedExtendedLearner m(family, {task}, o);
      const auto pm = m.step(50'000'000);
      if (!pe.converged || !ps.converged || !pm.converged) throw std::runtime_error("a learner did not converge within 5e7 steps");
      const auto ri = static_cast<std::size_t>(r);
      out.eql[ri][t] = static_cast<double>(pe.steps);
      out.ql[ri][t] = static_cast<double>(ps.steps);
      out.model[ri][t] = static_cast<double>(pm.steps);
    }
    if (progress) progress(r + 1, runs);
  }
  return out;
}

FortyGoalSamples forty_goal_samples(int runs, std::uint64_t seed, const Progress& progress) {
  const GridMap map = load_shipped_map("four-rooms-40");
  const GridDomain domain(map);
  const TaskFamily family(domain, RewardSpec::dsp(domain.diameter(), -0.01, -0.01, 1.0));
  const RewardSpec& spec = family.spec();
  const std::size_t n = domain.goal_count();
  const TaskLattice lattice = map_generators(map).lattice;
  std::vector<Task> boolean{task_sup(n, spec)};
  for (const auto& s : lattice.bases().sets) boolean.push_back(boolean_task(s, spec));
  std::vector<Task> single;
  for (std::size_t g = 0; g < n; ++g) {
    GoalSet s(n);
    s.insert(g);
    single.push_back(boolean_task(s, spec));
  }
  FortyGoalSamples out;
  for (int r = 0; r < runs; ++r) {
    LearnerOptions opt;
    opt.seed = seed + static_cast<std::uint64_t>(r) * 1000;
    std::vector<double> b, d;
    for (const Task& t : boolean) {
      opt.seed += 1;
      const auto l = learn_tables(family, {t}, LearnerKind::Eql, opt);
      out.converged = out.converged && l.converged;
      b.push_back(static_cast<double>(l.samples));
    }
    for (const Task& t : single) {
      opt.seed += 1;
      const auto l = learn_tables(family, {t}, LearnerKind::Ql, opt);
      out.converged = out.converged && l.converged;
      d.push_back(static_cast<double>(l.samples));
    }
    const auto st = learn_tables(family, boolean, LearnerKind::Stream, opt);
    const auto mo = learn_tables(family, boolean, LearnerKind::Model, opt);
    out.converged = out.converged && st.converged && mo.converged;
    out.stream.push_back(static_cast<double>(st.samples));
    out.model.push_back(static_cast<double>(mo.samples));
    out.boolean.push_back(b);
    out.disjunctive.push_back(d);
    if (progress) progress(r + 1, runs);
  }
  return out;
}

namespace {

// The composed policies of every task under slip p: expected returns from a uniform start,
// computed exactly (policy evaluation), not sampled.
SlipPoint slip_point(const GridMap& map, const TaskLattice& lattice, const std::vector<GeneratedTask>& tasks, const RewardSpec& spec, double p) {
  const std::size_t n = map.goals.size();
  const GridDomain slippery(map, p);
  const TaskFamily f(slippery, spec);
  std::vector<Evf> base;
  for (const auto& s : lattice.bases().sets) base.push_back(solve_evf(f, boolean_task(s, spec)));
  const Evf sup = solve_evf(f, task_sup(n, spec));
  const Evf inf = solve_evf(f, task_inf(n, spec));
  std::vector<const Evf*> ptrs;
  for (const auto& e : base) ptrs.push_back(&e);
  SlipPoint point;
  point.slip = p;
  for (const auto& t : tasks) {
    const Task task = boolean_task(t.goals, spec);
    const PolicyValues pv = policy_values(f, task, compose(t.expression.expr, ptrs, sup, inf).greedy_policy());
    const auto v = values_of_q(solve_q(f, task));
    double m = 0, c = 0;
    for (std::size_t s = 0; s < v.size(); ++s) {
      m += v[s] / static_cast<double>(v.size());
      c += pv.v[s] / static_cast<double>(v.size());
    }
    point.improper_policies += !pv.proper;
    point.composed_mean_return += c / static_cast<double>(tasks.size());
    point.optimal_mean_return += m / static_cast<double>(tasks.size());
    if (m - c > point.worst_task_gap || point.worst_task.empty()) {
      point.worst_task_gap = std::max(point.worst_task_gap, m - c);
      point.worst_task = print_expr(t.expression.expr, lattice.bases().names);
    }
  }
  return point;
}

}  // namespace

RelaxedResult relaxed_experiment(std::size_t episodes, std::uint64_t seed, const std::function<void(const std::string&)>& progress) {
  const GridMap map = load_shipped_map("four-rooms");
  const GridDomain domain(map);
  const std::size_t n = domain.goal_count();
  const RewardSpec spec = RewardSpec::dsp(domain.diameter());
  const TaskFamily sparse(domain, spec);
  const TaskFamily dense(domain, spec, dense_internal_bonus(domain));
  const TaskLattice lattice = map_generators(map).lattice;
  const auto tasks = lattice.enumerate();
  RelaxedResult out;
  Rng rng(seed);
  struct Setting {
    const char* name;
    bool dense, own_absorbing;
  };
  for (const Setting st : {Setting{"sparse reward, same absorbing set", false, false}, Setting{"sparse reward, different absorbing set", false, true},
                           Setting{"dense reward, same absorbing set", true, false}, Setting{"dense reward, different absorbing set", true, true}}) {
    const TaskFamily& learn_in = st.dense ? dense : sparse;
    auto make_task = [&](const GoalSet& goals) {
      Task t = boolean_task(goals, spec);
      if (st.own_absorbing) for (std::size_t g = 0; g < n; ++g) t.stops.push_back(goals.contains(g));
      return t;
    };
    std::vector<Evf> base;
    for (const auto& s : lattice.bases().sets) base.push_back(solve_evf(learn_in, make_task(s)));
    const Evf sup = solve_evf(learn_in, make_task(GoalSet(n, true)));
    const Evf inf = inf_from_sup(learn_in, sup);
    std::vector<const Evf*> ptrs;
    for (const auto& e : base) ptrs.push_back(&e);
    RelaxedSetting setting{st.name, {}, 0};
    for (const auto& t : tasks) {
      const Task task = make_task(t.goals);
      const auto policy = compose(t.expression.expr, ptrs, sup, inf).greedy_policy();
      RelaxedTask row{print_expr(t.expression.expr, lattice.bases().names), summarise_random_starts(sparse, task, policy, episodes, out.step_limit, rng)};
      try {
        const auto v = values_of_q(solve_q(sparse, task));
        for (double x : v) row.optimal_mean_return += x / static_cast<double>(v.size());
      } catch (const std::runtime_error&) {
        row.has_optimum = false;
      }
      setting.failed_episodes += row.returns.failures;
      setting.tasks.push_back(std::move(row));
    }
    out.settings.push_back(std::move(setting));
    if (progress) progress(st.name);
  }
  // slip: the dynamics stop being deterministic (Theorem 4.2.1 and Corollary 4.2.2.1 need them)
  for (int step = 0; step <= 6; ++step) {
    out.slip.push_back(slip_point(map, lattice, tasks, spec, 0.05 * step));
    if (progress) progress("slip " + std::to_string(out.slip.back().slip));
  }
  return out;
}

}  // namespace ta
