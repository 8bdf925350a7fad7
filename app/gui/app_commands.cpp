// The sync point: what the panels asked for during the frame, applied to the session, the
// workers and the panels' feedback, one command at a time.
#include "app.hpp"

namespace ta::app {
namespace {

template <class... F>
struct Overloaded : F... {
  using F::operator()...;
};
template <class... F>
Overloaded(F...) -> Overloaded<F...>;

}  // namespace

void App::apply_cell_edit(Cell c, bool drag) {
  switch (session_.tool) {
    case EditTool::Wall: session_.toggle_wall(c); break;
    case EditTool::Goal:
      if (!drag) session_.toggle_goal(c);
      break;
    case EditTool::AssignGoals:
      if (const int goal = session_.world()->map().goal_at(c); goal >= 0) session_.toggle_goal_of_base(session_.assign_base, static_cast<std::size_t>(goal));
      break;
    case EditTool::None: break;
  }
  if (!session_.map_problem().empty()) notice_ = "error: " + session_.map_problem().message;
  else if (notice_.starts_with("error")) notice_.clear();  // the map is valid again
}

void App::train_game(const std::string& task, long steps, std::uint64_t seed) {
  if (game_) game_trainer_.start("train " + task, network_training_job(game_->setting(), task, steps, seed, judge_every(game_->setting()), game_trained_));
}

bool App::open_game(game::Setting s) {
  try {
    auto g = std::make_unique<GameSession>(s);
    game_panels_.text = g->expression().text;
    game_panels_.shown = std::size_t{1} << 30;
    game_ = std::move(g);
    return true;
  } catch (const std::exception& e) {
    notice_ = std::string("error: cannot open the object game: ") + e.what();
    return false;
  }
}

void App::apply(const Command& command) {
  std::visit(Overloaded{
                 [&](const cmd::Train& c) { train(c.learner.value_or(trainable_learner(tasks_.training.learner)), c.paused); },
                 [&](const cmd::StepTraining&) { step_training(); },
                 [&](const cmd::PauseTraining&) { trainer_.pause(); },
                 [&](const cmd::ResumeTraining&) { trainer_.resume(); },
                 [&](const cmd::CancelTraining&) { trainer_.cancel(); },
                 [&](const cmd::SetSpeed& c) { set_speed(c.index); },
                 [&](const cmd::Compose& c) {
                   compose_.text = c.text;
                   session_.compose(c.text, c.to_history);
                   if (!c.notice.empty()) notice_ = c.notice;
                 },
                 [&](const cmd::SelectView& c) { view_.select(c.view); },
                 [&](const cmd::CheckLaws&) {
                   if (const auto t = session_.trained()) analyst_.start("laws", laws_job(t, laws_));
                 },
                 [&](const cmd::RunExperiment& c) { analyst_.start(c.name, experiment_job(c.name, c.runs, 1, experiment_)); },
                 [&](const cmd::CancelAnalysis&) { analyst_.cancel(); },
                 [&](const cmd::OpenShipped& c) { open_shipped(c.name); },
                 [&](const cmd::ApplySettings& c) { session_.apply_settings(c.settings); },
                 [&](const cmd::SetTool& c) {
                   session_.tool = c.tool;
                   session_.assign_base = c.base;
                   if (c.tool != EditTool::None) view_.select(View::Map);  // the tools work on the map
                 },
                 [&](const cmd::AddTask& c) {
                   tasks_.problem.clear();
                   if (session_.add_base_task(c.name, &tasks_.problem)) {
                     session_.tool = EditTool::AssignGoals;  // its goals are picked on the map next
                     view_.select(View::Map);
                   }
                 },
                 [&](const cmd::RemoveTask& c) { session_.remove_base_task(c.index); },
                 [&](const cmd::UseGenerators&) { session_.use_generators(); },
                 [&](const cmd::EditCell& c) { apply_cell_edit(c.cell, c.drag); },
                 [&](const cmd::SetPicked& c) { session_.picked() = c.goals; },
                 [&](const cmd::OpenDialog& c) { open_dialog(c.dialog); },
                 [&](const cmd::Undo&) { undo(); },
                 [&](const cmd::Redo&) { redo(); },
                 [&](const cmd::ResetLayout&) { reset_layout(); },
                 [&](const cmd::ShowHelp& c) { show_help_ = c.shown; },
                 [&](const cmd::Quit&) { quit_ = true; },
                 [&](const cmd::OpenGame& c) {
                   game_trainer_.cancel();  // a network of another setting would not fit
                   open_game(c.setting);
                 },
                 [&](const cmd::CloseGame&) {
                   game_trainer_.cancel();
                   game_.reset();
                 },
                 [&](const cmd::GameCompose& c) {
                   game_panels_.text = c.text;
                   if (game_) game_->compose(c.text);
                 },
                 [&](const cmd::GameToggleObject& c) {
                   if (!game_) return;
                   game_->toggle_object(c.object);
                   game_panels_.text = game_->expression().text;
                 },
                 [&](const cmd::GameNewLayout&) {
                   if (game_) game_->new_layout();
                 },
                 [&](const cmd::GameAddStart& c) {
                   if (game_) game_->add_start(c.cell);
                 },
                 [&](const cmd::GameResetStarts&) {
                   if (game_) game_->reset_starts();
                 },
                 [&](const cmd::GameTrain& c) { train_game(c.task, c.steps, c.seed); },
                 [&](const cmd::GameTrainingControl& c) {
                   if (c.what == cmd::GameTraining::Pause) game_trainer_.pause();
                   else if (c.what == cmd::GameTraining::Resume) game_trainer_.resume();
                   else game_trainer_.cancel();
                 },
             },
             command);
}

}  // namespace ta::app
