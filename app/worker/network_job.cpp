#include "network_job.hpp"

#include <chrono>

#include "game/objects.hpp"

namespace ta::app {

Worker::Job network_training_job(game::Setting setting, std::string task, long steps, std::uint64_t seed, long report, Latest<NetworkSnapshot>& out) {
  return [=, &out](JobControl& control) {
    const GoalSet goals = task == "SUP" ? GoalSet(game::kObjects, true) : game::desired_objects(game::parse_game_task(task));
    // relaxed: the shipped networks' recipe, so that a network trained here composes with theirs
    dqn::DqnOptions opt = setting == game::Setting::Relaxed ? dqn::DqnOptions::relaxed(steps) : dqn::DqnOptions::cpu(setting);
    opt.seed = seed;
    dqn::DqnTraining run(setting, goals, nn::compact_architecture(static_cast<int>(game::action_count(setting))), opt, steps, report);
    const auto start = std::chrono::steady_clock::now();
    auto publish = [&] {
      auto snap = std::make_shared<NetworkSnapshot>(NetworkSnapshot{setting, task, run.learner().network(), run.learner().goals_seen(), run.learner().value_spec(), run.steps_done(), steps,
                                                                    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), run.log(),
                                                                    run.finished()});
      out.publish(std::move(snap));
    };
    // pieces of a few hundred steps (a few seconds at most), so pause and cancel answer at once
    constexpr long kPiece = 250;
    while (!run.finished()) {
      if (control.wait() == JobControl::Go::Stop) return;
      const std::size_t reports = run.log().size();
      run.advance(kPiece);
      const double fraction = run.log().empty() ? 0.0 : run.log().back().second;
      control.report(static_cast<double>(run.steps_done()) / static_cast<double>(steps), run.steps_done(),
                     task + ": " + std::to_string(run.steps_done()) + " of " + std::to_string(steps) + " steps, last judged " +
                         std::to_string(static_cast<int>(100 * fraction)) + "%");
      if (run.log().size() != reports || run.finished()) publish();
    }
  };
}

}  // namespace ta::app
