// A map document's frame: its jobs, its panels and the commands that act on it.
#include "map_document.hpp"

#include <algorithm>

#include "game_document.hpp"
#include "learn/learning.hpp"

namespace ta::app {

MapDocument::MapDocument(std::string& notice, const AppOptions& opt) : Document(notice) {
  if (!opt.map_file.empty()) {
    if (!content_.open_map_file(opt.map_file)) notice_ = content_.map_problem().message;
  } else if (opt.map != "four-rooms" && !content_.open_shipped_map(opt.map)) {
    notice_ = content_.map_problem().message;
  }
  WorldSettings ws = content_.world()->settings;
  ws.slip = opt.slip;
  ws.task_class = parse_class(opt.task_class).value_or(TaskClass::Dsp);
  if (!(ws == content_.world()->settings) && !content_.apply_settings(ws)) notice_ = "error: " + content_.map_problem().message;
  if (!opt.learner.empty()) {
    first_learner_ = parse_learner(opt.learner);
    if (!first_learner_ || *first_learner_ == LearnerKind::Ql) {
      notice_ = "error: unknown learner '" + opt.learner + "' (exact, eql, stream, model)";
      first_learner_.reset();
    }
  }
  // the speed menu: full speed, three demo speeds, and --speed when it is none of them
  auto& speeds = tasks_.training.speeds;
  if (opt.speed > 0 && std::find(speeds.begin(), speeds.end(), opt.speed) == speeds.end()) speeds.push_back(opt.speed);
  set_speed(static_cast<int>(std::find(speeds.begin(), speeds.end(), opt.speed) - speeds.begin()));
  if (!opt.game.empty()) {  // the options are the game's, opened over this map
    content_replaced();
    return;
  }
  if (!opt.expr.empty()) content_.compose(opt.expr);  // a bad one shows its error in Compose
  content_replaced();
  if (const auto v = parse_view(opt.view)) view_.select(*v);
  else notice_ = "unknown view '" + opt.view + "'; views: " + view_names();
}

MapDocument::~MapDocument() {
  // stop the jobs before anything they write into goes away
  trainer_.cancel();
  analyst_.cancel();
  judge_.cancel();
}

UiContext MapDocument::context(const UiContext& base) const {
  UiContext ui = base;
  ui.training = trainer_.status();
  ui.analysis = analyst_.status();
  ui.training_parked = trainer_.parked();
  ui.laws = laws_.get();
  ui.laws_version = laws_.version();
  ui.experiment = experiment_.get();
  ui.experiment_version = experiment_.version();
  if (const auto t = temporal_.get(); t && t->current_for(content_)) ui.temporal = t;
  ui.temporal_version = temporal_.version();
  return ui;
}

void MapDocument::train(LearnerKind kind, bool paused) {
  LearnerOptions opt;
  opt.seed = static_cast<std::uint64_t>(tasks_.training.seed);
  opt.max_steps = tasks_.training.max_steps;
  trained_generation_ = content_.generation();
  trainer_.start(std::string("train ") + learner_name(kind),
                 training_job(content_.world(), content_.bases().names, content_.bases().sets, kind, opt, content_.generation(), trained_, rate_), paused);
}

void MapDocument::set_speed(int index) {
  auto& t = tasks_.training;
  t.speed = std::clamp(index, 0, static_cast<int>(t.speeds.size()) - 1);
  rate_->store(t.speeds[static_cast<std::size_t>(t.speed)]);  // the running job sees it at its next chunk
}

void MapDocument::step_training() {
  // not training: start the chosen learner paused, so the step is the first thing it does
  if (!trainer_.busy()) train(trainable_learner(tasks_.training.learner), true);
  trainer_.step_once();
}

void MapDocument::poll() {
  // every new map or set of base tasks gets exact EVFs at once, until the user trains otherwise
  if (trained_generation_ != content_.generation()) {
    train(first_learner_.value_or(LearnerKind::Exact));
    first_learner_.reset();
  }
  if (trained_.version() != seen_trained_) {
    seen_trained_ = trained_.version();
    const auto snap = trained_.get();
    // the learner box shows what produced the EVFs on screen
    if (content_.accept(snap) && snap->learner != shown_learner_) {
      shown_learner_ = snap->learner;
      tasks_.training.learner = trainable_index(snap->learner);
    }
  }
  // a temporal formula is judged on the worker whenever its EVFs, its text or the starts change
  if (temporal_wanted()) {
    auto request = std::make_tuple(content_.trained(), content_.expression().text, content_.starts());
    if (request != judged_) {
      judged_ = std::move(request);
      judge_.start("judging the formula", temporal_job(content_, temporal_));
    }
  }
}

bool MapDocument::temporal_wanted() const {
  const auto t = temporal_.get();
  return content_.expression().temporal() && content_.trained() && !(t && t->current_for(content_));
}

bool MapDocument::idle() const {
  // the Laws view asks for a check in the frame after finished EVFs arrive: until its results are
  // current (or it failed) the document is not done
  const auto t = content_.trained();
  const auto l = laws_.get();
  const bool laws_wanted = view_.view == View::Laws && t && t->finished && !(l && l->world == content_.world() && l->generation == t->generation) &&
                           analyst_.status().state != JobState::Failed;
  const bool judging = temporal_wanted() && judge_.status().state != JobState::Failed;
  return !trainer_.busy() && !analyst_.busy() && !judge_.busy() && seen_trained_ == trained_.version() && !laws_wanted && !judging;
}

bool MapDocument::animating() const {
  // a paused job that has parked moves nothing; a snapshot not yet shown, or exact EVFs still to
  // solve for new base tasks, will change the screen
  return (trainer_.busy() && !trainer_.parked()) || analyst_.busy() || judge_.busy() || view_.player.playing || seen_trained_ != trained_.version() ||
         trained_generation_ != content_.generation();
}

std::string MapDocument::status() const {
  const JobStatus st = trainer_.status();
  const auto t = content_.trained();
  std::string evfs = !t ? "no EVFs" : "EVFs: " + t->source + (t->finished ? "" : st.active() ? " (learning)" : " (partly learned)");
  if (st.active()) evfs += "  |  " + st.title + ": " + job_state_name(st.state) + ", " + std::to_string(static_cast<int>(100 * std::max(0.0, st.fraction))) + "% converged";
  else if (st.state == JobState::Failed) evfs += "  |  " + st.title + " failed: " + st.detail;
  return content_.map_source() + "  |  " + evfs;
}

void MapDocument::view_menu(Commands& out) const {
  for (View v : kViews)
    if (ImGui::MenuItem(view_label(v), nullptr, view_.view == v)) out.push(cmd::SelectView{v});
}

void MapDocument::draw(const UiContext& base, const std::function<bool(int)>& place, Commands& out) {
  base_ui_ = base;
  const UiContext ui = context(base);
  if (place(0)) domain_.draw(content_, editing_, ui, out);
  if (place(1)) tasks_.draw(content_, editing_, ui, out);
  if (place(2)) compose_.draw(content_, ui, out);
  if (place(3)) view_.draw(content_, editing_, ui, out);
}

void MapDocument::edit_cell(Cell c, bool drag) {
  switch (editing_.tool) {
    case EditTool::Wall: content_.toggle_wall(c); break;
    case EditTool::Goal:
      if (!drag) content_.toggle_goal(c);
      break;
    case EditTool::AssignGoals:
      if (const int goal = content_.world()->map().goal_at(c); goal >= 0) content_.toggle_goal_of_base(editing_.base, static_cast<std::size_t>(goal));
      break;
    case EditTool::None: break;
  }
  if (!content_.map_problem().empty()) notice_ = "error: " + content_.map_problem().message;
  else if (notice_.starts_with("error")) notice_.clear();  // the map is valid again
}

Next MapDocument::apply(const Command& command) {
  Next next;
  std::visit(Overloaded{
                 [&](const cmd::Train& c) { train(c.learner.value_or(trainable_learner(tasks_.training.learner)), c.paused); },
                 [&](const cmd::StepTraining&) { step_training(); },
                 [&](const cmd::PauseTraining&) { trainer_.pause(); },
                 [&](const cmd::ResumeTraining&) { trainer_.resume(); },
                 [&](const cmd::CancelTraining&) { trainer_.cancel(); },
                 [&](const cmd::SetSpeed& c) { set_speed(c.index); },
                 [&](const cmd::Compose& c) {
                   compose_.text = c.text;
                   content_.compose(c.text, c.to_history);
                   // "composed ... from the table" names this expression only: another clears it
                   if (!c.notice.empty()) notice_ = c.notice;
                   else if (!compose_notice_.empty() && notice_ == compose_notice_) notice_.clear();
                   compose_notice_ = c.notice;
                 },
                 [&](const cmd::SelectView& c) { view_.select(c.view); },
                 [&](const cmd::PresentStep& c) { view_.present_step(c.delta); },
                 [&](const cmd::SetPicked& c) { content_.picked() = c.goals; },
                 [&](const cmd::AddStart& c) {
                   if (const int state = content_.world()->domain.state_at(c.cell); state >= 0) {
                     content_.add_start(static_cast<std::size_t>(state));
                     view_.player.replay();
                   }
                 },
                 [&](const cmd::ResetStarts&) {
                   content_.reset_starts();
                   view_.player.show_whole();
                 },
                 [&](const cmd::TogglePlay&) {
                   if (view_.view == View::Trajectories) view_.player.toggle();
                 },
                 [&](const cmd::CheckLaws&) {
                   if (const auto t = content_.trained()) analyst_.start("laws", laws_job(t, laws_));
                 },
                 [&](const cmd::RunExperiment& c) { analyst_.start(c.name, experiment_job(c.name, c.runs, 1, experiment_)); },
                 [&](const cmd::CancelAnalysis&) { analyst_.cancel(); },
                 [&](const cmd::OpenShipped& c) { open_shipped(c.name); },
                 [&](const cmd::ApplySettings& c) { content_.apply_settings(c.settings); },
                 [&](const cmd::SetTool& c) {
                   editing_ = {c.tool, c.base};
                   if (c.tool != EditTool::None) view_.select(View::Map);  // the tools work on the map
                 },
                 [&](const cmd::AddTask& c) {
                   tasks_.problem.clear();
                   if (content_.add_base_task(c.name, &tasks_.problem)) {
                     editing_ = {EditTool::AssignGoals, content_.bases().names.size() - 1};  // its goals are picked on the map next
                     view_.select(View::Map);
                   }
                 },
                 [&](const cmd::RemoveTask& c) {
                   content_.remove_base_task(c.index);
                   editing_.base = 0;
                 },
                 [&](const cmd::UseGenerators&) { content_.use_generators(); },
                 [&](const cmd::EditCell& c) { edit_cell(c.cell, c.drag); },
                 [&](const cmd::Undo&) { undo(); },
                 [&](const cmd::Redo&) { redo(); },
                 [&](const cmd::OpenGame& c) {
                   if (auto g = open_game_document(notice_, c.setting)) next = Next::open(std::move(g));
                 },
                 [](const auto&) {},  // the window's, or another kind's
             },
             command);
  return next;
}

}  // namespace ta::app
