#pragma once
// The worker's jobs: training base tasks, checking the laws, running the thesis experiments.
// Each publishes immutable snapshots into a Latest<> the UI reads.
#include <string>
#include <vector>

#include "boolean_table.hpp"
#include "experiments.hpp"
#include "law_check.hpp"
#include "learning.hpp"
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
  bool finished = false;
  bool converged = false;
  std::string source;  // "trained with eql", "loaded from FILE", ...
};

// Environment steps between two looks at pause/cancel and between two progress reports.
inline constexpr long kTrainingChunk = 20'000;

// max_steps_per_second > 0 slows the learner down to that rate (to watch the EVFs form in a demo).
Worker::Job training_job(std::shared_ptr<const World> world, std::vector<std::string> names, std::vector<GoalSet> sets, LearnerKind kind,
                         LearnOptions opt, std::uint64_t generation, Latest<TrainingSnapshot>& out, double max_steps_per_second = 0);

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
