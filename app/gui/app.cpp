// The app's frame: layout, workers, shortcuts, menus, status bar and help.
#include "app.hpp"

#include <imgui_internal.h>

#include <array>

#include "learning.hpp"
#include "map_catalog.hpp"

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
  settings_edit_ = session_.world()->settings;
  if (!opt.learner.empty()) {
    first_learner_ = parse_learner(opt.learner);
    if (!first_learner_ || *first_learner_ == LearnerKind::Ql) {
      notice_ = "error: unknown learner '" + opt.learner + "' (exact, eql, stream, model)";
      first_learner_.reset();
    }
  }
  // the speed menu: full speed, three demo speeds, and --speed when it is none of them
  if (opt.speed > 0 && std::find(speeds_.begin(), speeds_.end(), opt.speed) == speeds_.end()) speeds_.push_back(opt.speed);
  speed_ = static_cast<int>(std::find(speeds_.begin(), speeds_.end(), opt.speed) - speeds_.begin());
  rate_->store(speeds_[static_cast<std::size_t>(speed_)]);
  if (!opt.expr.empty()) session_.compose(opt.expr);  // a bad one shows its error in Compose
  expr_text_ = session_.expression().text;
  if (const auto v = parse_view(opt.view)) view_ = *v;
  else notice_ = "unknown view '" + opt.view + "'; views: " + view_names();
  if (opt.first_launch && notice_.empty())
    notice_ = "Welcome! Help > Tour explains the algebra in 7 steps; or type an expression in Compose, e.g. (T | L) & !(T & L).";
}

App::~App() {
  // stop the jobs before anything they write into goes away
  trainer_.cancel();
  analyst_.cancel();
}

bool App::idle() const { return !trainer_.busy() && !analyst_.busy() && seen_trained_ == trained_.version(); }

void App::remember(const std::string& id) { rects_[id] = {ImGui::GetItemRectMin(), ImGui::GetItemRectMax()}; }

std::optional<Rect> App::rect(const std::string& id) const {
  const auto it = rects_.find(id);
  if (it == rects_.end()) return std::nullopt;
  return it->second;
}

void App::train(LearnerKind kind, bool paused) {
  const auto& w = session_.world();
  LearnerOptions opt;
  opt.seed = static_cast<std::uint64_t>(seed_);
  opt.max_steps = max_steps_;
  trained_generation_ = session_.generation();
  trainer_.start(std::string("train ") + learner_name(kind),
                 training_job(w, session_.bases().names, session_.bases().sets, kind, opt, session_.generation(), trained_, rate_), paused);
}

void App::set_speed(int index) {
  speed_ = std::clamp(index, 0, static_cast<int>(speeds_.size()) - 1);
  rate_->store(speeds_[static_cast<std::size_t>(speed_)]);  // the running job sees it at its next chunk
}

void App::step_training() {
  // not training: start the chosen learner paused, so the step is the first thing it does
  if (!trainer_.busy()) train(trainable_learner(learner_), true);
  trainer_.step_once();
}

void App::poll_workers() {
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
      learner_ = trainable_index(snap->learner);
    }
  }
}

bool App::animating() const {
  // a paused job that has parked moves nothing; a snapshot not yet shown, or exact EVFs still to
  // solve for new base tasks, will change the screen
  const bool training = trainer_.busy() && !trainer_.parked();
  return training || analyst_.busy() || playing_ || seen_trained_ != trained_.version() || trained_generation_ != session_.generation();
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
  shortcuts();
  const ImVec2 display = ImGui::GetMainViewport()->Size;
  // panels re-fit the window whenever it changes size, and when a saved layout does not fit it
  if (frames_ > 0 && (display.x != last_display_.x || display.y != last_display_.y)) refit_ = true;
  if (frames_ == 1 && !layout_fits()) refit_ = true;
  last_display_ = display;
  ++frames_;
  menu_bar();
  const auto layout = default_layout(display);
  const ImGuiCond cond = refit_ ? ImGuiCond_Always : ImGuiCond_FirstUseEver;
  auto place = [&](std::size_t i) {
    ImGui::SetNextWindowPos(layout[i].min, cond);
    ImGui::SetNextWindowSize({layout[i].max.x - layout[i].min.x, layout[i].max.y - layout[i].min.y}, cond);
    if (refit_) ImGui::SetNextWindowCollapsed(false, cond);
  };
  place(0);
  domain_panel();
  place(1);
  tasks_panel();
  place(2);
  compose_panel();
  place(3);
  view_panel();
  refit_ = false;
  status_bar();
  help_window();
  file_dialogs();
}

void App::shortcuts() {
  const ImGuiIO& io = ImGui::GetIO();
  if (browser_.is_open()) return;  // the dialog takes its own keys (Esc closes it)
  if (io.KeyCtrl && ImGui::IsKeyPressed('O', false)) {
    ask_open();
  }
  if (io.KeyCtrl && ImGui::IsKeyPressed('S', false)) {
    ask_save();
  }
  if (io.KeyCtrl && ImGui::IsKeyPressed('E', false)) {
    ask_export();
  }
  // undo and redo of the document; a text field keeps Ctrl+Z for its own text
  if (io.KeyCtrl && !io.WantTextInput && ImGui::IsKeyPressed('Z', false)) io.KeyShift ? redo() : undo();
  if (io.KeyCtrl && !io.WantTextInput && ImGui::IsKeyPressed('Y', false)) redo();
  // Space plays whatever has focus, except a text field (GLFW_KEY_SPACE; not a navigation key)
  if (ImGui::IsKeyPressed(32, false) && !io.WantTextInput && view_ == View::Trajectories) toggle_play();
  if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape), false) && show_help_) show_help_ = false;
  // 1.86 has no ImGuiKey for F1: KeysDown is indexed by GLFW's key codes (GLFW_KEY_F1 = 290)
  if (ImGui::IsKeyPressed(290, false)) show_help_ = !show_help_;
}

// The file dialogs; an action's error stays in the dialog, so the user can pick again.
void App::toggle_play() {
  playing_ = !playing_;
  // played to the end (or never animated): start again from the first step
  if (playing_ && play_.shown >= longest_path_) play_.shown = 1;
}

void App::menu_bar() {
  if (!ImGui::BeginMainMenuBar()) return;
  if (ImGui::BeginMenu("File")) {
    if (ImGui::MenuItem("Open map or models...", "Ctrl+O"))
      ask_open();
    if (ImGui::MenuItem("Save base EVFs...", "Ctrl+S", false, session_.has_evfs()))
      ask_save();
    if (ImGui::MenuItem("Export view as PNG...", "Ctrl+E"))
      ask_export();
    if (ImGui::MenuItem("Save map as .map...")) ask_save_map();
    if (ImGui::MenuItem("Export composed EVF as .npz...", nullptr, false, session_.composed() != nullptr))
      browser_.open("Export the composed EVF", FileBrowser::Mode::SaveFile, {".npz"}, [this](const std::string& p) {
        export_evf(p);
        return notice_.starts_with("error") ? notice_ : std::string();
      }, "composed.npz");
    ImGui::Separator();
    if (ImGui::MenuItem("Quit")) quit_ = true;
    ImGui::EndMenu();
  }
  const bool edit_open = ImGui::BeginMenu("Edit");
  remember("menu-edit");
  if (edit_open) {
    if (ImGui::MenuItem("Undo", "Ctrl+Z", false, session_.can_undo())) undo();
    if (ImGui::MenuItem("Redo", "Ctrl+Shift+Z", false, session_.can_redo())) redo();
    ImGui::EndMenu();
  }
  const bool view_open = ImGui::BeginMenu("View");
  remember("menu-view");
  if (view_open) {
    if (ImGui::MenuItem("Reset layout")) reset_layout();
    ImGui::Separator();
    for (View v : kViews)
      if (ImGui::MenuItem(view_label(v), nullptr, view_ == v)) select_view(v);
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Help")) {
    if (ImGui::MenuItem("Shortcuts and syntax", "F1")) show_help_ = true;
    if (ImGui::MenuItem("Tour")) select_view(View::Tour);
    ImGui::EndMenu();
  }
  ImGui::EndMainMenuBar();
}

void App::status_bar() {
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  const float h = ImGui::GetFrameHeight() * 1.4f;
  ImGui::SetNextWindowPos({0, vp->Size.y - h});
  ImGui::SetNextWindowSize({vp->Size.x, h});
  ImGui::Begin("##status", nullptr, ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing);
  const JobStatus st = trainer_.status();
  const auto t = session_.trained();
  std::string evfs = !t ? "no EVFs" : "EVFs: " + t->source + (t->finished ? "" : st.active() ? " (learning)" : " (partly learned)");
  if (st.active()) evfs += "  |  " + st.title + ": " + job_state_name(st.state) + ", " + std::to_string(static_cast<int>(100 * std::max(0.0, st.fraction))) + "% converged";
  else if (st.state == JobState::Failed) evfs += "  |  " + st.title + " failed: " + st.detail;
  ImGui::Text("%s  |  %s", session_.map_source().c_str(), evfs.c_str());
  if (!notice_.empty()) {
    ImGui::SameLine();
    ImGui::TextColored(notice_.starts_with("error") ? ImVec4{0.85f, 0.1f, 0.1f, 1} : ImVec4{0.1f, 0.45f, 0.1f, 1}, "  |  %s", notice_.c_str());
  }
  ImGui::End();
}

void App::help_window() {
  if (!show_help_) return;
  ImGui::SetNextWindowSize({560 * ui_scale_, 460 * ui_scale_}, ImGuiCond_FirstUseEver);
  if (ImGui::Begin("Help", &show_help_)) {
    rects_["help-window"] = {ImGui::GetWindowPos(), {ImGui::GetWindowPos().x + ImGui::GetWindowSize().x, ImGui::GetWindowPos().y + ImGui::GetWindowSize().y}};
    ImGui::TextWrapped(
        "Shortcuts\n"
        "  Ctrl+O  open a map (.map) or saved models (.npz)\n"
        "  Ctrl+S  save the base EVFs (one .npz per task) to a folder\n"
        "  Ctrl+E  export the current view as PNG\n"
        "  Ctrl+Z  undo a map, base-task or settings edit (Ctrl+Shift+Z or Ctrl+Y: redo)\n"
        "  Esc     close a dialog or this help\n"
        "  Space   play / pause trajectories\n"
        "  F1      this help\n"
        "Drop a .map or .npz file on the window to open it.\n\n"
        "Expressions over the base task names\n"
        "  or:  |  ||  or  ∨      and: &  &&  and  ∧\n"
        "  not: !  ~  not  ¬      xor: ^  xor  ⊻\n"
        "  1 (⊤, every goal)  0 (⊥, no goal)\n"
        "  precedence ! > & > ^ > |, left to right; parentheses group.\n\n"
        "The map view: pick a tool in Domain (walls, goals) or in Base tasks (assign goals), then click or drag on the grid. "
        "With no tool, clicking goals picks a goal set; Compose shows its minimal expression.");
  }
  ImGui::End();
}

void App::file_dialogs() { browser_.draw(); }

}  // namespace ta::app
