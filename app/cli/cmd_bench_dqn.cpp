// bench --only dqn: the extended DQN's costs (issue's keys dqn_update_ms, dqn_select_ms,
// dqn_env_steps_per_sec), medians over repeated runs.
#include <algorithm>
#include <chrono>
#include <memory>
#include <nlohmann/json.hpp>

#include "dqn/extended_dqn.hpp"
#include "game/objects.hpp"
#include "nn/threads.hpp"

namespace ta::cli {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// A learner whose replay holds `steps` random-policy transitions and whose goal buffer has them all.
std::unique_ptr<dqn::ExtendedDqn> filled_learner(const nn::Architecture& arch, long steps) {
  dqn::DqnOptions o;
  o.learning_starts = 1'000'000'000;  // no updates while filling
  o.epsilon_steps = 1'000'000'000;
  auto learner = std::make_unique<dqn::ExtendedDqn>(game::Setting::Dsp, game::predicate_goals()[0], arch, o);
  learner->step(steps);
  return learner;
}

// Median milliseconds of one train_batch of `learner`.
double update_ms(dqn::ExtendedDqn& learner, int runs) {
  std::vector<double> update;
  for (int r = 0; r < runs; ++r) {
    const auto t = Clock::now();
    learner.train_batch();
    update.push_back(seconds_since(t) * 1e3);
  }
  return median(update);
}

}  // namespace

nlohmann::ordered_json bench_dqn(int runs, int threads) {
  nn::set_threads(threads);
  const int actions = static_cast<int>(game::action_count(game::Setting::Dsp));
  nlohmann::ordered_json j;
  j["name"] = "dqn";
  {
    // thesis network, batch 32: forward, backward and Adam on the batch, and the target network's
    // forward on the next states
    const auto owner = filled_learner(nn::thesis_architecture(actions), 2000);
    dqn::ExtendedDqn& learner = *owner;
    learner.train_batch();  // warm: buffers sized
    std::vector<double> update, select;
    for (int r = 0; r < runs; ++r) {
      auto t = Clock::now();
      learner.train_batch();
      update.push_back(seconds_since(t) * 1e3);
      t = Clock::now();
      learner.greedy_action(static_cast<std::size_t>(r % 58));
      select.push_back(seconds_since(t) * 1e3);
    }
    j["dqn_update_ms"] = median(update);
    j["dqn_select_ms"] = median(select);
    j["goals_in_buffer"] = std::count(learner.goals_seen().begin(), learner.goals_seen().end(), true);
  }
  {
    // compact network, the default schedule with training (one update per step), after learning starts
    const dqn::DqnOptions o;
    dqn::ExtendedDqn learner(game::Setting::Dsp, game::predicate_goals()[0], nn::compact_architecture(actions), o);
    learner.step(o.learning_starts);
    std::vector<double> rate;
    const long chunk = 500;
    for (int r = 0; r < std::max(3, runs / 4); ++r) {
      const auto t = Clock::now();
      learner.step(chunk);
      rate.push_back(static_cast<double>(chunk) / seconds_since(t));
    }
    j["dqn_env_steps_per_sec"] = median(rate);
    j["compact_update_ms"] = update_ms(learner, runs);
  }
  {
    // the strided design, batch 32, for docs/benchmarks.md's comparison
    const auto owner = filled_learner(nn::strided_architecture(actions), 2000);
    owner->train_batch();  // warm
    j["strided_update_ms"] = update_ms(*owner, runs);
  }
  j["threads"] = threads;
  j["runs"] = runs;
  return j;
}

}  // namespace ta::cli
