#include "jobs.hpp"

#include <algorithm>
#include <chrono>
#include <optional>
#include <thread>

#include "learn/learning_run.hpp"
#include "rate_limiter.hpp"

namespace ta::app {

long step_chunk(double steps_per_second) { return steps_per_second > 0 ? std::max(1L, static_cast<long>(steps_per_second)) : kTrainingChunk; }

namespace {

// "learning L (2 of 3): T ✓ · L 64% · Q̄_SUP waiting": how far each table is (entries converged)
std::string per_table(const std::vector<std::string>& names, const std::vector<double>& fractions, LearnerKind kind, std::size_t current, bool finished) {
  std::string out;
  const std::size_t n = fractions.size();
  if (kind == LearnerKind::Eql && !finished)
    out = "learning " + (current < names.size() ? names[current] : std::string("Q̄_SUP")) + " (" + std::to_string(current + 1) + " of " + std::to_string(n) + "): ";
  for (std::size_t i = 0; i < n; ++i) {
    const std::string name = i < names.size() ? names[i] : "Q̄_SUP";
    std::string state;
    if (fractions[i] >= 1.0) state = "✓";
    else if (kind == LearnerKind::Eql && i > current) state = "waiting";
    else state = std::to_string(static_cast<int>(std::floor(100 * fractions[i]))) + "%";
    out += (i ? " · " : "") + name + " " + state;
    if (i >= 11 && n > 13) {
      out += " · … " + std::to_string(n - i - 1) + " more";
      break;
    }
  }
  return out;
}

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? 1.0 : s / static_cast<double>(v.size());
}

}  // namespace

Worker::Job training_job(std::shared_ptr<const World> world, std::vector<std::string> names, std::vector<GoalSet> sets, LearnerKind kind,
                         LearnerOptions opt, std::uint64_t generation, Latest<TrainingSnapshot>& out, Rate rate) {
  return [world, names, sets, kind, opt, generation, &out, rate](JobControl& control) {
    const TaskFamily& f = world->family;
    std::vector<Task> tasks;
    for (const auto& s : sets) tasks.push_back(boolean_task(s, f.spec()));
    tasks.push_back(task_sup(f.goals(), f.spec()));
    LearningRun run(f, tasks, kind, opt);
    std::vector<double> fractions(tasks.size(), 0.0);
    auto publish = [&] {
      fractions = run.converged_fractions();
      auto snap = std::make_shared<TrainingSnapshot>();
      snap->world = world;
      snap->generation = generation;
      snap->learner = kind;
      snap->names = names;
      snap->sets = sets;
      std::vector<Evf> evfs = run.snapshot();
      snap->sup = std::move(evfs.back());
      evfs.pop_back();
      snap->bases = std::move(evfs);
      snap->inf = inf_from_sup(f, snap->sup);
      snap->samples = run.samples();
      snap->current = run.current_task();
      snap->converged_fraction = fractions;
      snap->finished = run.finished();
      snap->converged = run.finished() && run.converged();
      snap->source = kind == LearnerKind::Exact ? "exact (solver)" : std::string("trained with ") + learner_name(kind);
      out.publish(std::move(snap));
    };
    auto report = [&] { control.report(mean(fractions), run.samples(), per_table(names, fractions, kind, run.current_task(), run.finished())); };
    using clock = std::chrono::steady_clock;
    auto last = clock::time_point{};  // the first chunk is shown at once
    RateLimiter limiter;
    while (!run.finished()) {
      const JobControl::Go go = control.wait();
      if (go == JobControl::Go::Stop) return;
      // a Step is a second's worth of steps at the chosen speed, run at that speed and shown live
      // (so steps/s stays the speed); otherwise one chunk, then wait() sees a pause or a cancel
      const bool step = go == JobControl::Go::Step;
      for (long left = step ? step_chunk(rate ? rate->load() : 0.0) : 1; left > 0 && !run.finished();) {
        if (step && control.cancelled()) return;
        const double r = rate ? rate->load() : 0.0;
        // slowed down: chunks of a fiftieth of a second's steps, as the limiter allows them
        long chunk = r > 0 ? std::max(1L, static_cast<long>(r / 50)) : kTrainingChunk;
        if (step) chunk = std::min(chunk, left);
        const long n = r > 0 ? limiter.take(r, clock::now(), chunk) : chunk;
        if (n == 0) {
          std::this_thread::sleep_for(RateLimiter::wait_hint(r, chunk));
          continue;
        }
        run.step(n);
        left = step ? left - n : 0;
        // live heatmaps at about 20 frames a second, without slowing the learner; a Step's end at once
        if ((step && left == 0) || clock::now() - last > std::chrono::milliseconds(50)) {
          publish();
          last = clock::now();
        }
        report();
      }
    }
    publish();
    control.report(1.0, run.samples(), kind == LearnerKind::Exact ? "solved exactly"
                                       : run.converged()          ? "converged to the exact EVFs (1e-5)"
                                                                  : "stopped at the step budget, not converged: " + per_table(names, fractions, kind, 0, true));
  };
}

Worker::Job laws_job(std::shared_ptr<const TrainingSnapshot> trained, Latest<LawSnapshot>& out) {
  return [trained, &out](JobControl& control) {
    const World& w = *trained->world;
    const TaskLattice lattice(w.domain.goal_count(), BaseTasks{trained->names, trained->sets});
    std::vector<const Evf*> bases;
    for (const auto& b : trained->bases) bases.push_back(&b);
    auto snap = std::make_shared<LawSnapshot>();
    snap->generation = trained->generation;
    snap->world = trained->world;
    // policies are judged in the tasks' own sparse rewards, without the dense internal reward
    std::optional<TaskFamily> sparse;
    if (w.settings.dense_internal) sparse.emplace(w.domain, w.family.spec());
    snap->report = check_laws(
        w.family, lattice, bases, trained->sup, trained->inf, 1,
        [&](std::size_t done, std::size_t total) {
          control.check();
          control.report(static_cast<double>(done) / static_cast<double>(total), 0, "checking the laws");
        },
        64, sparse ? &*sparse : nullptr);
    out.publish(std::move(snap));
  };
}

Worker::Job experiment_job(const std::string& name, int runs, std::uint64_t seed, Latest<ExperimentSnapshot>& out) {
  return [name, runs, seed, &out](JobControl& control) {
    auto snap = std::make_shared<ExperimentSnapshot>();
    snap->name = name;
    snap->runs = runs;
    // the experiments report after each run: the place to stop when cancelled
    const Progress progress = [&](int run, int total) {
      control.check();
      control.report(static_cast<double>(run) / static_cast<double>(total), 0, name + ": run " + std::to_string(run) + " of " + std::to_string(total));
    };
    if (name == "samples") snap->samples = sample_counts(runs, seed, progress);
    else if (name == "forty-goals") snap->forty = forty_goal_samples(runs, seed, progress);
    else throw std::invalid_argument("unknown experiment " + name);
    out.publish(std::move(snap));
  };
}

}  // namespace ta::app
