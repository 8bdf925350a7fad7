#include "app.hpp"

#include <imgui_internal.h>

#include <array>
#include <filesystem>

#include "evf_file.hpp"
#include "model_set.hpp"
#include "learning.hpp"
#include "map_catalog.hpp"
#include "map_tasks.hpp"
#include "npz.hpp"

namespace fs = std::filesystem;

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
  LearnOptions opt;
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
void App::ask_open() {
  browser_.open("Open a map or models", FileBrowser::Mode::OpenFile, {".map", ".npz"}, [this](const std::string& p) {
    open_path(p);
    return notice_.starts_with("error") ? notice_ : std::string();
  });
}

void App::ask_save() {
  browser_.open("Save the base EVFs to a folder", FileBrowser::Mode::ChooseFolder, {}, [this](const std::string& p) {
    save_models(p);
    return notice_.starts_with("error") ? notice_ : std::string();
  });
}

void App::ask_export() {
  browser_.open("Export the view as PNG", FileBrowser::Mode::SaveFile, {".png"}, [this](const std::string& p) {
    export_view(p);
    return notice_.starts_with("error") ? notice_ : std::string();
  }, figure().name + ".png");
}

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

void App::open_shipped(const std::string& name) {
  if (name == session_.map_origin()) {
    notice_ = name + " is open already (Edit > Undo takes back edits)";  // re-picking it keeps it as it is
    return;
  }
  const bool had_edits = session_.edited();
  if (!session_.open_shipped_map(name)) {
    notice_ = "error: " + session_.map_problem().message;
    return;
  }
  document_changed();
  notice_ = "opened " + name + (had_edits ? "; Ctrl+Z brings back the edited map" : "");
}

void App::document_changed() {
  settings_edit_ = session_.world()->settings;
  expr_text_ = session_.expression().text;
}

void App::undo() {
  if (session_.undo()) {
    document_changed();
    notice_ = "undone (Ctrl+Shift+Z redoes)";
  }
}

void App::redo() {
  if (session_.redo()) {
    document_changed();
    notice_ = "redone";
  }
}

void App::save_map(const std::string& path) {
  try {
    io::write_file_atomically(path, [&] {
      const std::string text = session_.map_text();
      return std::vector<std::uint8_t>(text.begin(), text.end());
    }());
    notice_ = "saved the map to " + path;
  } catch (const std::exception& e) {
    notice_ = std::string("error: ") + e.what();
  }
}

void App::ask_save_map() {
  const std::string origin = session_.map_origin();
  browser_.open("Save the map as .map", FileBrowser::Mode::SaveFile, {".map"}, [this](const std::string& p) {
    save_map(fs::path(p).extension() == ".map" ? p : p + ".map");
    return notice_.starts_with("error") ? notice_ : std::string();
  }, session_.world()->map().name + ".map");
}

void App::open_path(const std::string& path) {
  const std::string ext = fs::path(path).extension().string();
  if (ext == ".npz") {
    load_models(path);
    return;
  }
  if (session_.open_map_file(path)) {
    document_changed();
    notice_ = "opened " + path;
  } else {
    notice_ = "error: " + session_.map_problem().message;
  }
}

void App::save_models(const std::string& folder) {
  const auto t = session_.trained();
  if (!t) {
    notice_ = "error: nothing trained to save";
    return;
  }
  std::error_code ec;
  fs::create_directories(folder, ec);
  try {
    for (std::size_t i = 0; i < t->bases.size(); ++i) {
      io::EvfModel m;
      m.map_text = session_.map_text();
      m.task_name = t->names[i];
      m.task = t->names[i];
      m.spec = t->world->family.spec();
      m.learner = learner_name(t->learner);
      m.seed = static_cast<std::uint64_t>(seed_);
      m.samples = t->samples;
      m.q = t->bases[i];
      m.sup = t->sup;
      m.inf = t->inf;
      save_evf_model((fs::path(folder) / (t->names[i] + ".npz")).string(), m);
    }
    notice_ = "saved " + std::to_string(t->bases.size()) + " EVFs to " + folder;
  } catch (const std::exception& e) {
    notice_ = std::string("error: ") + e.what();
  }
}

void App::load_models(const std::string& path) {
  // the models saved together: the chosen file and every .npz beside it that composes with it
  // (core/io's structural rule), in the saved order, each task read from its stored expression
  try {
    std::vector<std::string> paths{path};
    (void)io::load_model_set(paths);  // the chosen file itself must load
    std::error_code ec;
    const fs::path folder = fs::path(path).parent_path().empty() ? fs::path(".") : fs::path(path).parent_path();
    std::size_t skipped = 0;
    for (const auto& e : fs::directory_iterator(folder, ec)) {
      if (e.path().extension() != ".npz" || fs::equivalent(e.path(), path, ec)) continue;
      try {
        (void)io::load_model_set({path, e.path().string()});
        paths.push_back(e.path().string());
      } catch (const std::exception&) {
        ++skipped;  // not one of this set
      }
    }
    io::ModelSet set = io::load_model_set(paths);
    // the saved order: the order of the task lines in the models' map, then by name
    const std::vector<std::string> order = named_boolean_tasks(set.map).names;
    std::vector<std::size_t> by(set.models.size());
    for (std::size_t i = 0; i < by.size(); ++i) by[i] = i;
    auto rank = [&](std::size_t i) { return static_cast<std::size_t>(std::find(order.begin(), order.end(), set.models[i].task_name) - order.begin()); };
    std::stable_sort(by.begin(), by.end(), [&](std::size_t x, std::size_t y) { return rank(x) != rank(y) ? rank(x) < rank(y) : set.models[x].task_name < set.models[y].task_name; });
    if (!set.bounds) throw std::runtime_error(path + ": no file of the set has Q_sup / Q_inf, which composition needs");
    WorldSettings ws = session_.world()->settings;
    ws.task_class = set.spec.task_class;
    ws.r_full = set.spec.r_full;
    ws.r_empty = set.spec.r_empty;
    ws.step = set.spec.step_reward;
    if (set.spec.task_class == TaskClass::Discounted) ws.gamma = set.spec.gamma;
    ws.dense_internal = false;
    ws.slip = 0;
    Session next;
    if (!next.open_map_text(set.models.front().map_text, path)) throw std::runtime_error(next.map_problem().message);
    if (!next.apply_settings(ws)) throw std::runtime_error(next.map_problem().message);
    const auto& w = next.world();
    while (!next.bases().names.empty()) next.remove_base_task(0);
    std::string problem;
    auto snap = std::make_shared<TrainingSnapshot>();
    for (std::size_t i : by) {
      const io::EvfModel& m = set.models[i];
      if (m.q.states != w->domain.state_count() || m.q.goals != w->domain.goal_count()) throw std::runtime_error(set.paths[i] + ": the EVF does not fit the map");
      const auto goals = io::goals_of(set.tasks[i], set.spec);
      if (!goals) throw std::runtime_error(set.paths[i] + ": task '" + m.task + "' is dense; base tasks in the app are Boolean");
      if (!next.add_base_task(m.task_name, &problem)) throw std::runtime_error(problem);
      for (std::size_t g : goals->members()) next.toggle_goal_of_base(next.bases().names.size() - 1, g);
      snap->bases.push_back(m.q);
      snap->samples += m.samples;
    }
    const io::EvfModel& bounds = set.models[*set.bounds];
    snap->world = w;
    snap->generation = next.generation();
    snap->learner = parse_learner(bounds.learner).value_or(LearnerKind::Exact);
    snap->names = next.bases().names;
    snap->sets = next.bases().sets;
    snap->sup = *bounds.sup;
    snap->inf = *bounds.inf;
    snap->finished = true;
    snap->converged = true;
    snap->source = "loaded from " + folder.string();
    trainer_.cancel();
    session_ = std::move(next);  // (loading is not an undo step: the loaded set replaces the document)
    trained_generation_ = session_.generation();  // loaded: no automatic exact training
    session_.accept(snap);
    document_changed();
    notice_ = "loaded " + std::to_string(set.models.size()) + " EVFs from " + folder.string() + (skipped ? " (" + std::to_string(skipped) + " other files skipped: another map or rewards)" : "");
  } catch (const std::exception& e) {
    notice_ = std::string("error: ") + e.what();
  }
}

void App::export_view(const std::string& path) {
  std::string error;
  if (!export_png) notice_ = "error: this build cannot export PNG";
  else if (export_png(figure(), path, &error)) notice_ = "exported " + path;
  else notice_ = "error: " + error;
}

void App::export_evf(const std::string& path) {
  const Evf* e = session_.composed();
  const auto t = session_.trained();
  if (!e || !t) {
    notice_ = "error: nothing composed to export";
    return;
  }
  try {
    io::EvfModel m;
    m.map_text = session_.map_text();
    m.task_name = "composed";
    m.task = print_expr(*session_.expression().expr, session_.bases().names);
    m.spec = t->world->family.spec();
    m.learner = learner_name(t->learner);
    m.seed = static_cast<std::uint64_t>(seed_);
    m.samples = t->samples;
    m.q = *e;
    m.sup = t->sup;
    m.inf = t->inf;
    io::save_evf_model(path, m);
    notice_ = "exported " + path;
  } catch (const std::exception& ex) {
    notice_ = std::string("error: ") + ex.what();
  }
}

}  // namespace ta::app
