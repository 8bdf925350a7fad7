#pragma once
// The object game's base network trained live on the worker: the same DqnTraining `dqn train`
// runs (the same weights for the same setting, task, seed and steps), in pieces between looks at
// pause and cancel, publishing the network at every report.
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "dqn/dqn_training.hpp"
#include "worker.hpp"

namespace ta::app {

struct NetworkSnapshot {
  game::Setting setting = game::Setting::Dsp;
  std::string task;  // Blue, Purple, Square, ... or SUP
  nn::Network<float> network;
  std::vector<bool> goals;  // its goal buffer
  RewardSpec values;        // the rewards its values are in (they compose with a set's in the same)
  long steps = 0, total = 0;
  double seconds = 0;
  std::vector<std::pair<long, double>> log;  // (steps, optimal fraction or success rate)
  bool finished = false;
};

// Steps between the app's judgements of a live training: relaxed trains hundreds of thousands of
// steps, and each judgement plays 200 layouts.
inline long judge_every(game::Setting setting) { return setting == game::Setting::Relaxed ? 10'000 : 1'000; }

// steps environment steps of compact with the CPU preset (relaxed: DqnOptions::relaxed, the shipped
// networks' recipe) and `seed`, judged every `report` steps.
Worker::Job network_training_job(game::Setting setting, std::string task, long steps, std::uint64_t seed, long report, Latest<NetworkSnapshot>& out);

}  // namespace ta::app
