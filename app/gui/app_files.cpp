// The app's file and document actions: the file dialogs, opening maps and models, saving the
// map, the base EVFs and the composed EVF, PNG export, undo and redo.
#include <filesystem>

#include "app.hpp"
#include "evf_file.hpp"
#include "file_access.hpp"
#include "learning.hpp"
#include "map_tasks.hpp"
#include "model_set.hpp"
#include "network_file.hpp"
#include "npz.hpp"

namespace fs = std::filesystem;

namespace ta::app {

void App::open_dialog(cmd::Dialog d) {
  // each dialog's action reports its error in the dialog, so the user can pick again
  auto keep_open_on_error = [this](auto action) {
    return [this, action](const std::string& p) {
      action(p);
      return notice_.starts_with("error") ? notice_ : std::string();
    };
  };
  switch (d) {
    case cmd::Dialog::Open:
      browser_.open("Open a map or models", FileBrowser::Mode::OpenFile, {".map", ".npz"}, keep_open_on_error([this](const std::string& p) { open_path(p); }));
      break;
    case cmd::Dialog::SaveModels:
      browser_.open("Save the base EVFs to a folder", FileBrowser::Mode::ChooseFolder, {}, keep_open_on_error([this](const std::string& p) { save_models(p); }));
      break;
    case cmd::Dialog::LoadModels:
      browser_.open("Load saved EVFs (.npz)", FileBrowser::Mode::OpenFile, {".npz"}, keep_open_on_error([this](const std::string& p) { load_models(p); }));
      break;
    case cmd::Dialog::Export:
      browser_.open("Export the view as PNG", FileBrowser::Mode::SaveFile, {".png"}, keep_open_on_error([this](const std::string& p) { export_view(p); }),
                    current_figure().name + ".png");
      break;
    case cmd::Dialog::ExportAnimation:
      browser_.open("Export the trajectories as an animated GIF", FileBrowser::Mode::SaveFile, {".gif"},
                    keep_open_on_error([this](const std::string& p) { export_animation(fs::path(p).extension() == ".gif" ? p : p + ".gif"); }), "trajectories.gif");
      break;
    case cmd::Dialog::SaveMap:
      browser_.open("Save the map as .map", FileBrowser::Mode::SaveFile, {".map"},
                    keep_open_on_error([this](const std::string& p) { save_map(fs::path(p).extension() == ".map" ? p : p + ".map"); }),
                    session_.world()->map().name + ".map");
      break;
    case cmd::Dialog::LoadNetwork:
      browser_.open("Load a network of the object game (.npz, from dqn train)", FileBrowser::Mode::OpenFile, {".npz"},
                    keep_open_on_error([this](const std::string& p) { load_network(p); }));
      break;
    case cmd::Dialog::ExportEvf:
      browser_.open("Export the composed EVF", FileBrowser::Mode::SaveFile, {".npz"}, keep_open_on_error([this](const std::string& p) { export_evf(p); }),
                    "composed.npz");
      break;
  }
}

void App::open_shipped(const std::string& name) {
  game_.reset();  // a map takes the game's place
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
  domain_.edit = session_.world()->settings;
  compose_.text = session_.expression().text;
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
    notice_ = "error: " + shown_error(e);
  }
}

void App::open_path(const std::string& path) {
  const std::string ext = fs::path(path).extension().string();
  // while the game is open, a network file joins its set
  if (game_ && ext == ".npz" && io::is_network_file(path)) {
    load_network(path);
    return;
  }
  game_.reset();  // a map or models take the game's place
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

void App::load_network(const std::string& path) {
  if (!game_) {
    notice_ = "error: open the object game first (Domain > Object game)";
    return;
  }
  const std::string error = game_->load(path);
  if (!error.empty()) {
    notice_ = "error: " + error;
    return;
  }
  const auto& nets = game_->networks();
  const auto it = std::find_if(nets.begin(), nets.end(), [&](const NetworkInfo& n) { return n.file == path; });
  notice_ = "loaded " + path + (it != nets.end() ? " as the " + it->task + " network" : std::string());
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
      m.seed = static_cast<std::uint64_t>(tasks_.training.seed);
      m.samples = t->samples;
      m.q = t->bases[i];
      m.sup = t->sup;
      m.inf = t->inf;
      save_evf_model((fs::path(folder) / (t->names[i] + ".npz")).string(), m);
    }
    notice_ = "saved " + std::to_string(t->bases.size()) + " EVFs to " + folder;
  } catch (const std::exception& e) {
    notice_ = "error: " + shown_error(e);
  }
}

void App::load_models(const std::string& path) {
  // the models saved together: the chosen file and every .npz beside it that composes with it
  // (core/io's structural rule), in the saved order, each task read from its stored expression
  try {
    io::ModelSet set;
    set.add(path);  // the chosen file itself must load
    std::error_code ec;
    const fs::path folder = fs::path(path).parent_path().empty() ? fs::path(".") : fs::path(path).parent_path();
    std::size_t skipped = 0;
    for (const auto& e : fs::directory_iterator(folder, ec)) {
      if (e.path().extension() != ".npz" || fs::equivalent(e.path(), path, ec)) continue;
      try {
        set.add(e.path().string());  // each file read once
      } catch (const std::exception&) {
        ++skipped;  // not one of this set
      }
    }
    // the saved order: the order of the task lines in the models' map, then by name
    const std::vector<std::string> order = named_boolean_tasks(set.map).names;
    std::vector<std::size_t> by(set.models.size());
    for (std::size_t i = 0; i < by.size(); ++i) by[i] = i;
    auto rank = [&](std::size_t i) { return static_cast<std::size_t>(std::find(order.begin(), order.end(), set.models[i].task_name) - order.begin()); };
    std::stable_sort(by.begin(), by.end(), [&](std::size_t x, std::size_t y) { return rank(x) != rank(y) ? rank(x) < rank(y) : set.models[x].task_name < set.models[y].task_name; });
    if (!set.bounds) throw std::runtime_error(path + ": no file of the set has Q_sup / Q_inf, which composition needs");
    WorldSettings ws = with_rewards_of(session_.world()->settings, set.spec);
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
      const auto goals = desired_goals(set.tasks[i], set.spec);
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
    notice_ = "error: " + shown_error(e);
  }
}

void App::export_view(const std::string& path) {
  std::string error;
  if (!export_png) notice_ = "error: this build cannot export PNG";
  else if (export_png(current_figure(), path, &error)) notice_ = "exported " + path;
  else notice_ = "error: " + error;
}

std::vector<ViewFigure> App::animation_frames() {
  std::vector<ViewFigure> frames;
  if (game_) {
    const auto data = game_views_.last();  // what the view shows
    if (game_panels_.view != GameView::Trajectories || !data) return frames;
    std::size_t longest = 0;
    game_trajectories_view(*data, 0, &longest);
    for (std::size_t t = 0; t <= longest; ++t) frames.push_back(game_trajectories_view(*data, t, nullptr));
    return frames;
  }
  if (view_.view != View::Trajectories || !session_.composed()) return frames;
  TrajectoryPlay play = view_.player.play;
  std::size_t longest = 0;
  trajectories_view(session_, play, &longest);
  for (play.shown = 1; play.shown <= longest; ++play.shown) frames.push_back(trajectories_view(session_, play));
  return frames;
}

void App::export_animation(const std::string& path) {
  const std::vector<ViewFigure> frames = animation_frames();
  std::string error;
  if (frames.empty()) notice_ = "error: the animation is of the Trajectories view: open it first";
  else if (!export_gif) notice_ = "error: this build cannot export GIF";
  else if (export_gif(frames, 25, path, &error)) notice_ = "exported " + path + " (" + std::to_string(frames.size()) + " frames)";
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
    m.seed = static_cast<std::uint64_t>(tasks_.training.seed);
    m.samples = t->samples;
    m.q = *e;
    m.sup = t->sup;
    m.inf = t->inf;
    io::save_evf_model(path, m);
    notice_ = "exported " + path;
  } catch (const std::exception& ex) {
    notice_ = "error: " + shown_error(ex);
  }
}

}  // namespace ta::app
