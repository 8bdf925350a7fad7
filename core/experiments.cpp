#include "experiments.hpp"

#include <cmath>
#include <stdexcept>

#include "boolean_table.hpp"
#include "exact_solver.hpp"
#include "learning.hpp"
#include "map_catalog.hpp"
#include "model_learner.hpp"
#include "tabular_learner.hpp"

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
    LearnOptions opt;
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

}  // namespace ta
