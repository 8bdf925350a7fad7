// bench --only dqn: the extended DQN's costs (dqn_update_ms, dqn_select_ms, dqn_env_steps_per_sec),
// medians over repeated runs, with the update's rate (dqn_update_gflops) beside the rate of the
// matrix product it runs on (gemm_gflops), so its share of the peak shows.
#include <algorithm>
#include <chrono>
#include <memory>
#include <nlohmann/json.hpp>

#include "dqn/extended_dqn.hpp"
#include "game/objects.hpp"
#include "nn/matrix_product.hpp"
#include "nn/kernels.hpp"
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

// Median milliseconds of one GPI action (argmax_a max_g over the goal buffer) of `learner`.
double select_ms(dqn::ExtendedDqn& learner, int runs) {
  learner.greedy_action(0);  // warm
  std::vector<double> select;
  for (int r = 0; r < runs; ++r) {
    const auto t = Clock::now();
    learner.greedy_action(static_cast<std::size_t>(r % 58));
    select.push_back(seconds_since(t) * 1e3);
  }
  return median(select);
}

// The arithmetic of one update (2 flops a multiply-add): the online network's forward and backward
// (weights' and inputs' gradients, but not the picture's) and the target network's forward.
double update_flops(const nn::Network<float>& net, int batch) {
  const std::vector<double>& layers = net.layer_multiply_adds();
  const double forward = net.multiply_adds(), first = *std::find_if(layers.begin(), layers.end(), [](double m) { return m > 0; });
  return 2.0 * batch * (forward + (2 * forward - first) + forward);
}

// GFLOP/s of the networks' matrix product on the largest product of a thesis update: conv1's
// forward over a batch of 32, (32 x 20 x 20 patches) x (6 x 8 x 8) times its (32 x 384) weights.
double gemm_gflops(int runs) {
  const int m = 32 * 400, k = 6 * 64, n = 32;
  nn::AlignedVector<float> a(static_cast<std::size_t>(m) * k, 0.5f), b(static_cast<std::size_t>(n) * k, 0.25f), c(static_cast<std::size_t>(m) * n);
  auto product = [&] {
    nn::multiply<float>({a.data(), a.size(), m, k}, nn::Transpose::No, {b.data(), b.size(), n, k}, nn::Transpose::Yes, {c.data(), c.size(), m, n}, nn::Accumulate::No);
  };
  product();  // warm
  std::vector<double> seconds;
  for (int r = 0; r < runs; ++r) {
    const auto t = Clock::now();
    product();
    seconds.push_back(seconds_since(t));
  }
  return 2.0 * m * n * k / median(seconds) / 1e9;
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
    const double update = update_ms(learner, runs);
    j["dqn_update_ms"] = update;
    j["dqn_update_gflops"] = update_flops(learner.network(), dqn::DqnOptions{}.batch) / (update / 1e3) / 1e9;
    j["gemm_gflops"] = gemm_gflops(runs);
    j["dqn_select_ms"] = select_ms(learner, runs);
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
    const auto filled = filled_learner(nn::compact_architecture(actions), 2000);
    j["compact_select_ms"] = select_ms(*filled, runs);
  }
  {
    // the strided design, batch 32, for docs/benchmarks.md's comparison
    const auto owner = filled_learner(nn::strided_architecture(actions), 2000);
    owner->train_batch();  // warm
    j["strided_update_ms"] = update_ms(*owner, runs);
  }
  j["threads"] = threads;
  j["kernels"] = nn::kernel_variant();
  j["runs"] = runs;
  return j;
}

}  // namespace ta::cli
