#pragma once
// One base network's training as `dqn train` runs it and the app's worker drives it: extended DQN
// (thesis Algorithm 2) in pieces of any size, judged against the oracle every `report` steps (the
// share of the 58 starts solved optimally; relaxed: the success rate on judge_layouts seeded layouts). The
// same setting, task, options and steps give the same weights however the steps are split.
#include <cstddef>
#include <functional>
#include <memory>
#include <utility>
#include <vector>

#include "dqn/extended_dqn.hpp"
#include "game/game_oracle.hpp"

namespace ta::dqn {

class DqnTraining {
 public:
  static constexpr std::size_t kJudgeLayouts = 200;
  DqnTraining(game::Setting setting, GoalSet task, const nn::Architecture& arch, const DqnOptions& opt, long steps, long report,
              std::size_t judge_layouts = kJudgeLayouts);

  long steps_done() const { return learner_.progress().steps; }
  long total() const { return total_; }
  bool finished() const { return steps_done() >= total_; }
  // At most max_steps steps, stopping at the next report, which is then judged and logged.
  // Throws std::runtime_error when the loss turns NaN or infinite.
  void advance(long max_steps);
  // (steps, optimal fraction or success rate) at every report so far (once finished, the last is at the last step).
  const std::vector<std::pair<long, double>>& log() const { return log_; }
  double evf_error();   // median |Q̄_net - Q̄*| (relaxed: over a twentieth of judge_layouts' boards, at least 1)
  ExtendedDqn& learner() { return learner_; }
  // Relaxed: hears (layouts played, judge_layouts) while a report is judged (a long judging says how far it is).
  std::function<void(std::size_t done, std::size_t total)> judge_progress;

 private:
  double score();  // judged now: optimal fraction (relaxed: success rate); log() keeps each report's
  GoalSet task_;
  ExtendedDqn learner_;
  long total_, report_;
  std::size_t judge_layouts_;
  std::unique_ptr<game::GameOracle> oracle_;  // dsp, discounted: the setting's returns
  Evf exact_;                                 // the exact EVF under the values' rewards
  std::vector<std::pair<long, double>> log_;
};

}  // namespace ta::dqn
