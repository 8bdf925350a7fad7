#include "dqn/dqn_training.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "dqn/dqn_eval.hpp"

namespace ta::dqn {
namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

}  // namespace

DqnTraining::DqnTraining(game::Setting setting, GoalSet task, const nn::Architecture& arch, const DqnOptions& opt, long steps, long report,
                         std::size_t judge_layouts)
    : task_(task), learner_(setting, std::move(task), arch, opt), total_(steps), report_(std::max(1L, report)), judge_layouts_(std::max<std::size_t>(1, judge_layouts)) {
  if (setting != game::Setting::Relaxed) {
    oracle_ = std::make_unique<game::GameOracle>(setting);
    exact_ = game::GameOracle(setting, learner_.value_spec()).evf(task_);
  }
}

void DqnTraining::advance(long max_steps) {
  const long done = steps_done();
  const long next_report = std::min(total_, (done / report_ + 1) * report_);
  const DqnProgress p = learner_.step(std::max(0L, std::min(max_steps, next_report - done)));
  if (p.diverged) throw std::runtime_error("training diverged (a NaN or infinity in the loss) after " + std::to_string(p.steps) + " steps");
  if (steps_done() == next_report) log_.push_back({steps_done(), score()});
}

double DqnTraining::score() {
  const game::Setting s = learner_.setting();
  if (!oracle_) return play_relaxed(task_, network_policy(learner_.network(), learner_.inputs(), s, learner_.goals_seen()), judge_layouts_, 12345, judge_progress).success_rate();
  return score_policy(*oracle_, task_, network_evf(learner_.network(), learner_.inputs()).greedy_policy()).optimal_fraction();
}

double DqnTraining::evf_error() {
  if (!oracle_) return median(relaxed_evf_errors(learner_.network(), learner_.goals_seen(), learner_.inputs(), task_, learner_.value_spec(),
                                       std::max<std::size_t>(1, judge_layouts_ / 20), 12345));
  const Evf learned = network_evf(learner_.network(), learner_.inputs());
  std::vector<double> errors;
  for (std::size_t i = 0; i < exact_.q.size(); ++i) errors.push_back(std::abs(learned.q[i] - exact_.q[i]));
  return median(errors);
}

}  // namespace ta::dqn
