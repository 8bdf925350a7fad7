#pragma once
// The desktop app's UI, one ImGui frame at a time: the Domain, Base tasks and Compose panels,
// the view area (every view, the Laws and the Tour) and the status bar. It draws only with ImGui
// and render/, so it runs the same in the window, in the tests and in the frame benchmark; the
// platform (GLFW + OpenGL) supplies the PNG export.
#include <imgui.h>

#include <array>
#include <functional>
#include <map>
#include <optional>
#include <string>

#include "file_browser.hpp"
#include "session.hpp"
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
};

// The learners the Train button offers, by their place in the learner box.
LearnerKind trainable_learner(int index);
int trainable_index(LearnerKind k);

struct Rect {
  ImVec2 min, max;
  ImVec2 centre() const { return {(min.x + max.x) / 2, (min.y + max.y) / 2}; }
};

class App {
 public:
  // figure_font: the TTF font the figures are drawn with (loaded by the platform)
  App(const AppOptions& opt, ImFont* figure_font);
  ~App();

  // Builds the UI of one frame (between ImGui::NewFrame and ImGui::Render).
  void frame();
  // Nothing is being trained or checked: what is on screen is final.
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

  // For tests and the benchmark.
  Session& session() { return session_; }
  View view() const { return view_; }
  void select_view(View v) { view_ = v; select_tab_ = true; }
  std::optional<Rect> rect(const std::string& id) const;
  const std::string& notice() const { return notice_; }
  bool browsing() const { return browser_.is_open(); }
  FileBrowser& browser() { return browser_; }
  int tour_step() const { return tour_step_; }
  bool playing() const { return playing_; }
  std::size_t shown_steps() const { return play_.shown; }
  const ViewFigure& current_figure() { return figure(); }
  // the style the view's figure was last drawn with (its text scale), for mapping clicks
  const render::Style& figure_style() const { return figure_style_; }
  JobStatus training_status() const { return trainer_.status(); }
  void train(LearnerKind kind, bool paused = false);
  // Training controls: the speed (an index into speeds()), one chunk while paused (or a start).
  void set_speed(int index);
  void step_training();
  const std::vector<double>& speeds() const { return speeds_; }
  int learner_index() const { return learner_; }
  void choose_learner(LearnerKind k) { learner_ = trainable_index(k); }
  // The user's file actions (menus, shortcuts, drops); results and errors go to notice().
  void save_models(const std::string& folder);
  void load_models(const std::string& path);
  void export_view(const std::string& path);
  void ask_save();
  void save_map(const std::string& path);  // the map format, atomically
  void open_shipped(const std::string& name);
  void undo();
  void redo();
  void export_evf(const std::string& path);

 private:
  void poll_workers();
  void shortcuts();
  void menu_bar();
  void domain_panel();
  void tasks_panel();
  void compose_panel();
  void training_controls();
  void view_panel();
  void laws_panel(ImVec2 size);
  void evf_state_banner();
  void experiments_panel(ImVec2 size);
  void tour_panel(ImVec2 size);
  void status_bar();
  void toggle_play();
  void ask_open();
  void ask_export();
  void ask_save_map();
  void document_changed();  // the map, settings or bases were replaced: the panels follow
  void help_window();
  void file_dialogs();
  void draw_figure(const ViewFigure& f, ImVec2 avail, bool interactive);
  void figure_input(const ViewFigure& f, const render::Style& st, ImVec2 origin, ImVec2 size);
  float figure_text_scale(ImVec2 avail) const;
  void click_cell(Cell c, bool drag);
  const ViewFigure& figure();
  void remember(const std::string& id);

  std::array<Rect, 4> default_layout(ImVec2 display) const;  // Domain, Base tasks, Compose, View

  Session session_;
  ImFont* font_;
  bool refit_ = false;
  long frames_ = 0;
  ImVec2 last_display_{0, 0};
  float ui_scale_;
  View view_ = View::Evf;
  bool select_tab_ = true;
  bool quit_ = false;
  bool show_help_ = false;

  // declared before the workers, so they outlive the jobs that publish into them
  Latest<TrainingSnapshot> trained_;
  Latest<LawSnapshot> laws_;
  Latest<ExperimentSnapshot> experiment_;
  Worker trainer_;   // training (a new training cancels the old one)
  Worker analyst_;   // laws and experiments, alongside training
  std::uint64_t seen_trained_ = 0;
  std::uint64_t trained_generation_ = ~0ULL;  // the generation training was last started for
  std::optional<LearnerKind> first_learner_;  // --learner: used for the first training only

  // the view cache: rebuilt when anything a view is drawn from changes
  struct FigureKey {
    View view;
    std::uint64_t result, laws, experiment;
    bool experiment_running;
    EditTool tool;
    std::size_t assign_base, law_row, shown;
    GoalSet picked;
    std::vector<std::size_t> starts;
    std::optional<Cell> problem;
    bool operator==(const FigureKey&) const = default;
  };
  FigureKey figure_key() const;
  std::optional<ViewFigure> figure_;
  std::optional<FigureKey> figure_key_;

  // panel state
  std::string expr_text_;
  std::string new_task_name_ = "X";
  std::string task_problem_;
  int learner_ = 0;  // index into the trainable learners (the one that made the current EVFs)
  LearnerKind shown_learner_ = LearnerKind::Exact;  // the learner of the EVFs last shown
  long max_steps_ = 20'000'000;
  int seed_ = 1;
  std::vector<double> speeds_{0, 100'000, 10'000, 1'000};  // steps/s, 0: as fast as it goes
  int speed_ = 0;
  Rate rate_ = make_rate(0);  // shared with the training job: a new speed applies at once
  WorldSettings settings_edit_;
  TrajectoryPlay play_;
  const World* play_world_ = nullptr;  // the world play_.starts belong to
  std::size_t longest_path_ = 0;
  bool playing_ = false;
  double play_clock_ = 0;
  std::size_t law_row_ = 0;
  std::uint64_t laws_checked_ = 0;
  std::uint64_t laws_shown_ = 0;  // the laws snapshot the table last showed
  int experiment_choice_ = 0, experiment_runs_ = 5;
  int tour_step_ = 0;
  std::map<std::string, ViewFigure> tour_figures_;  // the canonical figures the tour has shown, by name
  std::optional<ViewFigure> tour_standard_;
  Cell last_drag_{-1, -1};
  std::string notice_;
  FileBrowser browser_;
  std::map<std::string, Rect> rects_;
  render::Style figure_style_;
};

}  // namespace ta::app
