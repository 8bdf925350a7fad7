#pragma once
// The desktop app's UI, one ImGui frame at a time. Each panel (Domain, Base tasks, Compose,
// View) owns its state and draws from the session; what panels ask for is applied after they
// have all drawn, at one sync point (apply()). It draws only with ImGui and render/, so it runs
// the same in the window, in the tests and in the frame benchmark; the platform (GLFW +
// OpenGL) supplies the PNG export.
#include <imgui.h>

#include <array>
#include <functional>
#include <map>
#include <optional>
#include <string>

#include "commands.hpp"
#include "compose_panel.hpp"
#include "domain_panel.hpp"
#include "file_browser.hpp"
#include "game_panels.hpp"
#include "game_view_worker.hpp"
#include "session.hpp"
#include "tasks_panel.hpp"
#include "ui_context.hpp"
#include "view_panel.hpp"
#include "views.hpp"
#include "worker.hpp"

namespace ta::app {

struct AppOptions {
  std::string map = "four-rooms";  // a shipped map
  std::string map_file;            // or a map file
  std::string expr;
  std::string view = "evf";
  float ui_scale = 1.0f;
  double slip = 0.0;
  std::string task_class = "dsp";  // dsp or discounted
  std::string learner;             // train the base tasks with it at start (default: exact)
  double speed = 0;                // steps a second for that training (0: full speed)
  bool first_launch = false;       // no saved layout yet: greet and point to the Tour
  std::string game;                // dsp, discounted or relaxed: open the object game instead of a map
  std::vector<std::string> networks;  // with game: network files, each in place of its task's shipped one
};

class App {
 public:
  // figure_font: the TTF font the figures are drawn with (loaded by the platform)
  App(const AppOptions& opt, ImFont* figure_font);
  ~App();

  // Builds the UI of one frame (between ImGui::NewFrame and ImGui::Render).
  void frame();
  // Nothing is being trained or checked, and no view waits for a check: what is on screen is final.
  bool idle() const;
  // Something on screen moves by itself (training, playing, an experiment): keep drawing.
  bool animating() const;
  // The panels lie inside the window without overlapping: a layout worth saving.
  bool layout_fits() const;
  // Puts the panels back where a new window has them (View > Reset layout).
  void reset_layout() { refit_ = true; }
  bool quit_requested() const { return quit_; }
  // Opens a dropped or chosen file: a .map, or a folder's .npz models.
  void open_path(const std::string& path);

  // Set by the platform: draws a figure into a PNG file; false with a message on failure.
  std::function<bool(const ViewFigure&, const std::string& path, std::string* error)> export_png;

  // Set by the platform: draws figures as the frames of an animated GIF.
  std::function<bool(const std::vector<ViewFigure>&, int delay_cs, const std::string& path, std::string* error)> export_gif;
  // The trajectories view animated (File > Export animation): one frame per state of the longest
  // path, the first with every path at its start; empty on other views.
  std::vector<ViewFigure> animation_frames();
  void export_animation(const std::string& path);

  // For tests and the benchmark.
  Session& session() { return session_; }
  View view() const { return view_.view; }
  void select_view(View v) { view_.select(v); }
  std::optional<Rect> rect(const std::string& id) const;
  const std::string& notice() const { return notice_; }
  bool browsing() const { return browser_.is_open(); }
  FileBrowser& browser() { return browser_; }
  int tour_step() const { return view_.tour.step; }
  bool playing() const { return view_.player.playing; }
  std::size_t shown_steps() const { return view_.player.play.shown; }
  const ViewFigure& current_figure() { return game_ ? game_panels_.figure(*game_, game_views_.last()) : view_.figure(session_, context()); }
  // The object game, while it is open (else nullptr).
  GameSession* game() { return game_.get(); }
  GamePanels& game_panels() { return game_panels_; }
  // What the game's views last drew from (computed on a worker; nullptr before any).
  std::shared_ptr<const GameViewData> game_view_data() const { return game_views_.last(); }
  // Trains a base network of the open game live (Base tasks > Train).
  void train_game(const std::string& task, long steps, std::uint64_t seed);
  // Opens the game in a setting (its shipped networks); false with the notice saying why not.
  bool open_game(game::Setting s);
  // the style the view's figure was last drawn with (its text scale), for mapping clicks
  const render::Style& figure_style() const { return game_ ? game_panels_.figure_style() : view_.figure_style(); }
  JobStatus training_status() const { return trainer_.status(); }
  JobStatus game_training_status() const { return game_trainer_.status(); }
  void train(LearnerKind kind, bool paused = false);
  // Training controls: the speed (an index into speeds()), one chunk while paused (or a start).
  void set_speed(int index);
  void step_training();
  const std::vector<double>& speeds() const { return tasks_.training.speeds; }
  int learner_index() const { return tasks_.training.learner; }
  void choose_learner(LearnerKind k) { tasks_.training.learner = trainable_index(k); }
  // The user's file actions (menus, shortcuts, drops); results and errors go to notice().
  void save_models(const std::string& folder);
  void load_models(const std::string& path);
  void load_network(const std::string& path);  // into the open game's set
  void export_view(const std::string& path);
  void save_map(const std::string& path);  // the map format, atomically
  void open_shipped(const std::string& name);
  void undo();
  void redo();
  void export_evf(const std::string& path);
  // A file dialog (File menu, shortcuts, panel buttons); its action reports errors in it.
  void open_dialog(cmd::Dialog d);

 private:
  UiContext context();
  void apply(const Command& c);  // the sync point: one panel request
  void apply_cell_edit(Cell c, bool drag);
  void poll_workers();
  void shortcuts(Commands& out);
  void menu_bar(Commands& out);
  void status_bar();
  void help_window();
  void document_changed();  // the map, settings or bases were replaced: the panels follow
  std::array<Rect, 4> default_layout(ImVec2 display) const;  // Domain, Base tasks, Compose, View

  Session session_;
  ImFont* font_;
  float ui_scale_;
  bool refit_ = false;
  long frames_ = 0;
  ImVec2 last_display_{0, 0};
  bool quit_ = false;
  bool show_help_ = false;

  // declared before the workers, so they outlive the jobs that publish into them
  Latest<TrainingSnapshot> trained_;
  Latest<LawSnapshot> laws_;
  Latest<ExperimentSnapshot> experiment_;
  Latest<NetworkSnapshot> game_trained_;
  Worker trainer_;   // training (a new training cancels the old one)
  Worker game_trainer_;  // the object game's network trained live
  std::uint64_t seen_game_trained_ = 0;
  Worker analyst_;   // laws and experiments, alongside training
  std::uint64_t seen_trained_ = 0;
  std::uint64_t trained_generation_ = ~0ULL;  // the generation training was last started for
  std::optional<LearnerKind> first_learner_;  // --learner: used for the first training only
  LearnerKind shown_learner_ = LearnerKind::Exact;  // the learner of the EVFs last shown
  Rate rate_ = make_rate(0);  // shared with the training job: a new speed applies at once

  // the panels, each with its own state
  DomainPanel domain_;
  TasksPanel tasks_;
  ComposePanel compose_;
  ViewPanel view_;
  FileBrowser browser_;
  std::unique_ptr<GameSession> game_;  // the object game, in place of the map while open
  GamePanels game_panels_;
  GameViewWorker game_views_;  // the game's views computed off the UI thread
  std::string notice_;
  std::map<std::string, Rect> rects_;
};

}  // namespace ta::app
