#pragma once
// The worker's jobs: training base tasks, checking the laws, running the thesis experiments.
// Each publishes immutable snapshots into a Latest<> the UI reads.
#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include "algebra/task_lattice.hpp"
#include "experiments/experiments.hpp"
#include "evf/law_check.hpp"
#include "learn/learning.hpp"
#include "worker.hpp"
#include "world.hpp"

namespace ta::app {

// What training has produced so far: the base EVFs, the bounds, and how far it got.
struct TrainingSnapshot {
  std::shared_ptr<const World> world;
  std::uint64_t generation = 0;  // which definition of the base tasks it belongs to
  LearnerKind learner = LearnerKind::Exact;
  std::vector<std::string> names;  // the base tasks
  std::vector<GoalSet> sets;
  std::vector<Evf> bases;
  Evf sup, inf;
  long samples = 0;
  std::size_t current = 0;  // the table being learned (bases in order, then Q̄_SUP)
  std::vector<double> converged_fraction;  // per table (bases, then Q̄_SUP): entries within 1e-5 of exact
  bool finished = false;
  bool converged = false;
  std::string source;  // "trained with eql", "loaded from FILE", ...
};

// Environment steps between two looks at pause/cancel and between two progress reports.
inline constexpr long kTrainingChunk = 20'000;

// Steps a second for a slowed-down training (to watch the EVFs form in a demo), shared with the
// UI, which may change it while the job runs; 0 or no rate: full speed.
using Rate = std::shared_ptr<std::atomic<double>>;
inline Rate make_rate(double steps_per_second) { return std::make_shared<std::atomic<double>>(steps_per_second); }
// The steps one press of Step takes at a rate: a second's worth (a chunk at full speed).
long step_chunk(double steps_per_second);

Worker::Job training_job(std::shared_ptr<const World> world, std::vector<std::string> names, std::vector<GoalSet> sets, LearnerKind kind,
                         LearnerOptions opt, std::uint64_t generation, Latest<TrainingSnapshot>& out, Rate rate = nullptr);

struct LawSnapshot {
  std::uint64_t generation = 0;
  std::shared_ptr<const World> world;
  LawReport report;
};
Worker::Job laws_job(std::shared_ptr<const TrainingSnapshot> trained, Latest<LawSnapshot>& out);

struct ExperimentSnapshot {
  std::string name;  // "samples" or "forty-goals"
  int runs = 0;
  SampleCounts samples;
  FortyGoalSamples forty;
};
Worker::Job experiment_job(const std::string& name, int runs, std::uint64_t seed, Latest<ExperimentSnapshot>& out);

}  // namespace ta::app
