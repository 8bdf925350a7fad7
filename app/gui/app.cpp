// The app's frame: the panels, the sync point where their commands apply, the workers and the
// layout.
#include "app.hpp"

#include <imgui_internal.h>

#include <algorithm>

#include "learning.hpp"

namespace ta::app {

App::App(const AppOptions& opt, ImFont* figure_font) : font_(figure_font), ui_scale_(opt.ui_scale) {
  if (!opt.map_file.empty()) {
    if (!session_.open_map_file(opt.map_file)) notice_ = session_.map_problem().message;
  } else if (opt.map != "four-rooms" && !session_.open_shipped_map(opt.map)) {
    notice_ = session_.map_problem().message;
  }
  WorldSettings ws = session_.world()->settings;
  ws.slip = opt.slip;
  ws.task_class = parse_class(opt.task_class).value_or(TaskClass::Dsp);
  if (!(ws == session_.world()->settings) && !session_.apply_settings(ws)) notice_ = "error: " + session_.map_problem().message;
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
  if (!opt.expr.empty() && opt.game.empty()) session_.compose(opt.expr);  // a bad one shows its error in Compose
  document_changed();
  if (!opt.game.empty()) {
    // the view names the game's view
  } else if (const auto v = parse_view(opt.view)) {
    view_.select(*v);
  } else {
    notice_ = "unknown view '" + opt.view + "'; views: " + view_names();
  }
  if (!opt.game.empty()) {
    const auto s = game::parse_setting(opt.game);
    if (!s) notice_ = "error: unknown game setting '" + opt.game + "' (dsp, discounted, relaxed)";
    else if (open_game(*s)) {
      for (const std::string& f : opt.networks)
        if (const std::string error = game_->load(f); !error.empty()) notice_ = "error: " + error;
      if (!opt.expr.empty()) {
        game_->compose(opt.expr);
        game_panels_.text = opt.expr;
      }
      if (const auto v = parse_game_view(opt.view)) game_panels_.select(*v);
      else if (opt.view != "evf") notice_ = "the object game's views: " + game_view_names();
    }
  }
  if (opt.first_launch && notice_.empty())
    notice_ = "Welcome! Help > Tour explains the algebra in 7 steps; or type an expression in Compose, e.g. (T | L) & !(T & L).";
}

App::~App() {
  // stop the jobs before anything they write into goes away
  game_trainer_.cancel();
  trainer_.cancel();
  analyst_.cancel();
}

bool App::idle() const {
  // the Laws view asks for a check in the frame after finished EVFs arrive: until its results are
  // current (or it failed) the app is not done
  const auto t = session_.trained();
  const auto l = laws_.get();
  const bool laws_wanted = !game_ && view_.view == View::Laws && t && t->finished && !(l && l->world == session_.world() && l->generation == t->generation) &&
                           analyst_.status().state != JobState::Failed;
  return !trainer_.busy() && !analyst_.busy() && !game_trainer_.busy() && seen_trained_ == trained_.version() &&
         seen_game_trained_ == game_trained_.version() && !laws_wanted && (!game_ || game_views_.settled(*game_, game_panels_.view == GameView::Laws));
}

std::optional<Rect> App::rect(const std::string& id) const {
  const auto it = rects_.find(id);
  if (it == rects_.end()) return std::nullopt;
  return it->second;
}

UiContext App::context() {
  return {ui_scale_, font_, trainer_.status(), analyst_.status(), trainer_.parked(), laws_.get(), laws_.version(), experiment_.get(), experiment_.version(),
          notice_, &rects_};
}

void App::train(LearnerKind kind, bool paused) {
  LearnerOptions opt;
  opt.seed = static_cast<std::uint64_t>(tasks_.training.seed);
  opt.max_steps = tasks_.training.max_steps;
  trained_generation_ = session_.generation();
  trainer_.start(std::string("train ") + learner_name(kind),
                 training_job(session_.world(), session_.bases().names, session_.bases().sets, kind, opt, session_.generation(), trained_, rate_), paused);
}

void App::set_speed(int index) {
  auto& t = tasks_.training;
  t.speed = std::clamp(index, 0, static_cast<int>(t.speeds.size()) - 1);
  rate_->store(t.speeds[static_cast<std::size_t>(t.speed)]);  // the running job sees it at its next chunk
}

void App::step_training() {
  // not training: start the chosen learner paused, so the step is the first thing it does
  if (!trainer_.busy()) train(trainable_learner(tasks_.training.learner), true);
  trainer_.step_once();
}

void App::poll_workers() {
  // a network trained live takes its place in the game's set at every report
  if (game_trained_.version() != seen_game_trained_) {
    seen_game_trained_ = game_trained_.version();
    if (const auto snap = game_trained_.get(); snap && game_)
      if (const std::string error = game_->accept(*snap); !error.empty()) notice_ = "error: the trained network cannot join the set: " + error;
  }
  // every new map or set of base tasks gets exact EVFs at once, until the user trains otherwise
  if (trained_generation_ != session_.generation()) {
    train(first_learner_.value_or(LearnerKind::Exact));
    first_learner_.reset();
  }
  if (trained_.version() != seen_trained_) {
    seen_trained_ = trained_.version();
    const auto snap = trained_.get();
    // the learner box shows what produced the EVFs on screen
    if (session_.accept(snap) && snap->learner != shown_learner_) {
      shown_learner_ = snap->learner;
      tasks_.training.learner = trainable_index(snap->learner);
    }
  }
}

bool App::animating() const {
  // a paused job that has parked moves nothing; a snapshot not yet shown, or exact EVFs still to
  // solve for new base tasks, will change the screen
  const bool training = (trainer_.busy() && !trainer_.parked()) || (game_trainer_.busy() && !game_trainer_.parked());
  return training || analyst_.busy() || game_views_.busy() || view_.player.playing || game_panels_.animating() || seen_trained_ != trained_.version() || trained_generation_ != session_.generation();
}

namespace {
const char* const kPanels[] = {"Domain", "Base tasks", "Compose", "View"};
}

std::array<Rect, 4> App::default_layout(ImVec2 display) const {
  const float top = ImGui::GetFrameHeight();
  const float status_h = ImGui::GetFrameHeight() * 1.4f;
  const float left_w = std::floor(std::min(420.0f * ui_scale_, display.x * 0.4f));
  const float h = display.y - top - status_h;
  const float y1 = std::floor(top + h * 0.34f), y2 = std::floor(top + h * 0.68f), bottom = top + h;
  return {Rect{{0, top}, {left_w, y1}}, Rect{{0, y1}, {left_w, y2}}, Rect{{0, y2}, {left_w, bottom}}, Rect{{left_w, top}, {display.x, bottom}}};
}

bool App::layout_fits() const {
  const ImVec2 display = ImGui::GetMainViewport()->Size;
  const float top = ImGui::GetFrameHeight(), status_h = ImGui::GetFrameHeight() * 1.4f;
  std::vector<Rect> seen;
  for (const char* name : kPanels) {
    const ImGuiWindow* w = ImGui::FindWindowByName(name);
    if (!w) continue;
    const Rect r{w->Pos, {w->Pos.x + w->Size.x, w->Pos.y + w->Size.y}};
    // inside the window, between the menu bar and the status bar (a pixel of slack)
    if (r.min.x < -1 || r.min.y < top - 1 || r.max.x > display.x + 1 || r.max.y > display.y - status_h + 1) return false;
    for (const Rect& o : seen) {
      const float ox = std::min(r.max.x, o.max.x) - std::max(r.min.x, o.min.x), oy = std::min(r.max.y, o.max.y) - std::max(r.min.y, o.min.y);
      if (ox > 4 && oy > 4) return false;
    }
    seen.push_back(r);
  }
  return true;
}

void App::frame() {
  rects_.clear();  // what this frame draws
  poll_workers();
  const ImVec2 display = ImGui::GetMainViewport()->Size;
  // panels re-fit the window whenever it changes size, and when a saved layout does not fit it
  if (frames_ > 0 && (display.x != last_display_.x || display.y != last_display_.y)) refit_ = true;
  if (frames_ == 1 && !layout_fits()) refit_ = true;
  last_display_ = display;
  ++frames_;
  Commands out;
  shortcuts(out);
  menu_bar(out);
  const auto layout = default_layout(display);
  const ImGuiCond cond = refit_ ? ImGuiCond_Always : ImGuiCond_FirstUseEver;
  auto place = [&](std::size_t i) {
    ImGui::SetNextWindowPos(layout[i].min, cond);
    ImGui::SetNextWindowSize({layout[i].max.x - layout[i].min.x, layout[i].max.y - layout[i].min.y}, cond);
    if (refit_) ImGui::SetNextWindowCollapsed(false, cond);
  };
  const UiContext ui = context();
  if (game_) {
    place(0);
    game_panels_.draw_domain(*game_, ui, out);
    place(1);
    game_panels_.draw_networks(*game_, ui, game_trainer_.status(), out);
    place(2);
    game_panels_.draw_compose(*game_, ui, out);
    place(3);
    const bool laws = game_panels_.view == GameView::Laws;
    const auto data = game_views_.get(*game_, laws);
    game_panels_.draw_view(*game_, data, data && data->answers(game_->views_key(), game_->starts_key(), laws), game_views_.error(*game_), ui, out);
  } else {
    place(0);
    domain_.draw(session_, ui, out);
    place(1);
    tasks_.draw(session_, ui, out);
    place(2);
    compose_.draw(session_, ui, out);
    place(3);
    view_.draw(session_, ui, out);
  }
  refit_ = false;
  // the sync point: every panel has drawn from the same state; now their requests apply
  for (const Command& c : out.take()) apply(c);
  status_bar();
  help_window();
  browser_.draw();
}

}  // namespace ta::app
