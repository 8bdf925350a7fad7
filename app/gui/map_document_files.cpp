// A map document's files: opening maps and saved models, saving the map, the base EVFs and the
// composed EVF, undo and redo, and the trajectories' animation.
#include <algorithm>
#include <filesystem>

#include "support/file_access.hpp"
#include "learn/learning.hpp"
#include "map_document.hpp"
#include "io/model_set.hpp"
#include "problem/map_catalog.hpp"

namespace fs = std::filesystem;

namespace ta::app {

bool MapDocument::offers(cmd::Dialog d) const {
  switch (d) {
    case cmd::Dialog::SaveModels: return content_.has_evfs();
    case cmd::Dialog::ExportEvf: return content_.composed() != nullptr;
    case cmd::Dialog::ExportAnimation: return view_.view == View::Trajectories;
    case cmd::Dialog::LoadNetwork: return false;
    default: return true;
  }
}

std::string MapDocument::suggested_name(cmd::Dialog d) const {
  if (d == cmd::Dialog::SaveMap) return content_.world()->map().name + ".map";
  if (d == cmd::Dialog::ExportEvf) return "composed.npz";
  return "";
}

void MapDocument::file_action(cmd::Dialog d, const std::string& path) {
  switch (d) {
    case cmd::Dialog::SaveModels: save_models(path); break;
    case cmd::Dialog::LoadModels: load_models(path); break;
    case cmd::Dialog::SaveMap: save_map(path); break;
    case cmd::Dialog::ExportEvf: export_evf(path); break;
    default: open(path); break;
  }
}

bool MapDocument::open(const std::string& path) {
  if (fs::path(path).extension() == ".npz") {
    load_models(path);
  } else if (content_.open_map_file(path)) {
    content_replaced();
    notice_ = "opened " + path;
  } else {
    notice_ = "error: " + content_.map_problem().message;
  }
  return true;
}

void MapDocument::open_shipped(const std::string& name) {
  if (name == content_.map_origin()) {
    notice_ = name + " is open already (Edit > Undo takes back edits)";  // re-picking it keeps it as it is
    return;
  }
  const bool had_edits = content_.edited();
  if (!content_.open_shipped_map(name)) {
    notice_ = "error: " + content_.map_problem().message;
    return;
  }
  content_replaced();
  notice_ = "opened " + name + (had_edits ? "; Ctrl+Z brings back the edited map" : "");
}

void MapDocument::content_replaced() {
  domain_.edit = content_.world()->settings;
  compose_.text = content_.expression().text;
  view_.player.show_whole();
}

void MapDocument::undo() {
  if (content_.undo()) {
    content_replaced();
    notice_ = "undone (Ctrl+Shift+Z redoes)";
  }
}

void MapDocument::redo() {
  if (content_.redo()) {
    content_replaced();
    notice_ = "redone";
  }
}

void MapDocument::save_map(const std::string& path) {
  try {
    write_file_atomically(path, [&] {
      const std::string text = content_.map_text();
      return std::vector<std::uint8_t>(text.begin(), text.end());
    }());
    notice_ = "saved the map to " + path;
  } catch (const std::exception& e) {
    notice_ = "error: " + shown_error(e);
  }
}

io::EvfModel MapDocument::model_of(const Evf& q, const std::string& name, const std::string& task) const {
  const auto& t = *content_.trained();
  io::EvfModel m;
  m.map_text = content_.map_text();
  m.task_name = name;
  m.task = task;
  m.spec = t.world->family.spec();
  m.learner = learner_name(t.learner);
  m.seed = static_cast<std::uint64_t>(tasks_.training.seed);
  m.samples = t.samples;
  m.q = q;
  m.sup = t.sup;
  m.inf = t.inf;
  return m;
}

void MapDocument::save_models(const std::string& folder) {
  const auto t = content_.trained();
  if (!t) {
    notice_ = "error: nothing trained to save";
    return;
  }
  std::error_code ec;
  fs::create_directories(folder, ec);
  try {
    for (std::size_t i = 0; i < t->bases.size(); ++i) save_evf_model((fs::path(folder) / (t->names[i] + ".npz")).string(), model_of(t->bases[i], t->names[i], t->names[i]));
    notice_ = "saved " + std::to_string(t->bases.size()) + " EVFs to " + folder;
  } catch (const std::exception& e) {
    notice_ = "error: " + shown_error(e);
  }
}

void MapDocument::export_evf(const std::string& path) {
  const Evf* e = content_.composed();
  if (!e || !content_.trained()) {
    notice_ = "error: nothing composed to export";
    return;
  }
  try {
    io::save_evf_model(path, model_of(*e, "composed", print_expr(*content_.expression().expr, content_.bases().names)));
    notice_ = "exported " + path;
  } catch (const std::exception& ex) {
    notice_ = "error: " + shown_error(ex);
  }
}

void MapDocument::load_models(const std::string& path) {
  // the models saved together (core/io's structural rule), in the saved order, each task read
  // from its stored expression
  try {
    std::size_t skipped = 0;
    const io::ModelSet set = io::load_models_beside(path, &skipped);
    if (!set.bounds) throw std::runtime_error(path + ": no file of the set has Q_sup / Q_inf, which composition needs");
    WorldSettings ws = with_rewards_of(content_.world()->settings, set.spec);
    ws.dense_internal = false;
    ws.slip = 0;
    // the saved map and its tasks, built aside first: nothing changes unless every file fits
    MapContent next;
    if (!next.open_map_text(set.models.front().map_text, path)) throw std::runtime_error(next.map_problem().message);
    if (!next.apply_settings(ws)) throw std::runtime_error(next.map_problem().message);
    const auto& w = next.world();
    while (!next.bases().names.empty()) next.remove_base_task(0);
    std::string problem;
    auto snap = std::make_shared<TrainingSnapshot>();
    for (std::size_t i : set.saved_order()) {
      const io::EvfModel& m = set.models[i];
      if (m.q.states != w->domain.state_count() || m.q.goals != w->domain.goal_count()) throw std::runtime_error(set.paths[i] + ": the EVF does not fit the map");
      const auto goals = desired_goals(set.tasks[i], set.spec);
      if (!goals) throw std::runtime_error(set.paths[i] + ": task '" + m.task + "' is dense; base tasks in the app are Boolean");
      if (!next.add_base_task(m.task_name, &problem)) throw std::runtime_error(problem);
      for (std::size_t g : goals->members()) next.toggle_goal_of_base(next.bases().names.size() - 1, g);
      snap->bases.push_back(m.q);
      snap->samples += m.samples;
    }
    const io::EvfModel& bounds = set.models[*set.bounds];
    // a shipped map saved as it ships keeps its name, any other the file it came from (shown
    // with the map's own name); the expression history stays, and the switch is an undo step
    const GridMap& saved = w->map();
    const auto shipped = shipped_map_names();
    const bool as_shipped = std::find(shipped.begin(), shipped.end(), saved.name) != shipped.end() && load_shipped_map(saved.name).cells == saved.cells;
    trainer_.cancel();
    if (!content_.open_saved(set.models.front().map_text, as_shipped ? saved.name : path, ws, next.bases())) throw std::runtime_error(content_.map_problem().message);
    snap->world = content_.world();
    snap->generation = content_.generation();
    snap->learner = parse_learner(bounds.learner).value_or(LearnerKind::Exact);
    snap->names = next.bases().names;
    snap->sets = next.bases().sets;
    snap->sup = *bounds.sup;
    snap->inf = *bounds.inf;
    snap->finished = true;
    snap->converged = true;
    const fs::path folder = fs::path(path).parent_path().empty() ? fs::path(".") : fs::path(path).parent_path();
    snap->source = "loaded from " + folder.string();
    trained_generation_ = content_.generation();  // loaded: no automatic exact training
    content_.accept(snap);
    editing_ = {};
    content_replaced();
    notice_ = "loaded " + std::to_string(set.models.size()) + " EVFs from " + folder.string() + (skipped ? " (" + std::to_string(skipped) + " other files skipped: another map or rewards)" : "");
  } catch (const std::exception& e) {
    notice_ = "error: " + shown_error(e);
  }
}

std::vector<ViewFigure> MapDocument::animation_frames() {
  std::vector<ViewFigure> frames;
  const UiContext ui = context(base_ui_);
  if (view_.view != View::Trajectories || !(content_.composed() || ui.temporal)) return frames;
  std::size_t longest = 0;
  trajectories_view(content_, 0, &longest, ui.temporal.get());
  for (std::size_t shown = 0; shown <= longest; ++shown) frames.push_back(trajectories_view(content_, shown, nullptr, ui.temporal.get()));
  return frames;
}

}  // namespace ta::app
