#include "jobs.hpp"

#include <algorithm>
#include <chrono>
#include <optional>
#include <thread>

#include "learning_run.hpp"

namespace ta::app {

Worker::Job training_job(std::shared_ptr<const World> world, std::vector<std::string> names, std::vector<GoalSet> sets, LearnerKind kind,
                         LearnOptions opt, std::uint64_t generation, Latest<TrainingSnapshot>& out, double max_steps_per_second) {
  return [world, names, sets, kind, opt, generation, &out, max_steps_per_second](JobControl& control) {
    const TaskFamily& f = world->family;
    std::vector<Task> tasks;
    for (const auto& s : sets) tasks.push_back(boolean_task(s, f.spec()));
    tasks.push_back(task_sup(f.goals(), f.spec()));
    LearningRun run(f, tasks, kind, opt);
    const std::string what = std::string("training with ") + learner_name(kind);
    auto publish = [&] {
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
      snap->finished = run.finished();
      snap->converged = run.finished() && run.converged();
      snap->source = std::string("trained with ") + learner_name(kind);
      out.publish(std::move(snap));
    };
    using clock = std::chrono::steady_clock;
    auto last = clock::time_point{};  // the first chunk is shown at once
    const bool slowed = max_steps_per_second > 0;
    // slowed down: chunks of a fiftieth of a second's steps, each waiting for its time
    const long chunk = slowed ? std::max(1L, static_cast<long>(max_steps_per_second / 50)) : kTrainingChunk;
    const auto began = clock::now();
    while (!run.finished()) {
      if (control.stop_requested()) return;
      if (slowed) {
        const auto due = began + std::chrono::duration_cast<clock::duration>(std::chrono::duration<double>(static_cast<double>(run.samples()) / max_steps_per_second));
        if (due > clock::now()) std::this_thread::sleep_until(std::min(due, clock::now() + std::chrono::milliseconds(20)));
        if (due > clock::now()) continue;  // look at pause and cancel at least every 20 ms
      }
      run.step(chunk);
      const double fraction = (static_cast<double>(run.current_task()) + (run.finished() ? 1.0 : 0.5)) / static_cast<double>(run.task_count());
      const std::string table = run.current_task() < sets.size() ? names[run.current_task()] : "Q̄_SUP";
      control.report(kind == LearnerKind::Eql ? fraction : -1.0, run.samples(), what + (kind == LearnerKind::Eql ? ": " + table : ""));
      // live heatmaps at about 20 frames a second, without slowing the learner
      if (clock::now() - last > std::chrono::milliseconds(50)) {
        publish();
        last = clock::now();
      }
    }
    publish();
    control.report(1.0, run.samples(), run.converged() ? "converged to the exact EVFs (1e-5)" : "stopped at the step budget, not converged");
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
