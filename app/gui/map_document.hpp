#pragma once
// A map document: the map's content (MapContent), its four panels (Domain, Base tasks, Compose,
// View), the training worker that learns its EVFs and the analyst that checks laws and runs
// experiments, with the snapshots they publish.
#include <optional>

#include "app_options.hpp"
#include "compose_panel.hpp"
#include "document.hpp"
#include "io/evf_file.hpp"
#include "domain_panel.hpp"
#include "map_content.hpp"
#include "map_editing.hpp"
#include "tasks_panel.hpp"
#include "temporal_job.hpp"
#include "view_panel.hpp"
#include "worker.hpp"

namespace ta::app {

class MapDocument final : public Document {
 public:
  // The map, settings, learner, speed, expression and view of `opt` (problems go to the notice).
  MapDocument(std::string& notice, const AppOptions& opt);
  ~MapDocument() override;

  void poll() override;
  void draw(const UiContext& ui, const std::function<bool(int)>& place, Commands& out) override;
  Next apply(const Command& c) override;
  bool open(const std::string& path) override;  // a .map, or a folder's .npz models
  bool offers(cmd::Dialog d) const override;
  std::string suggested_name(cmd::Dialog d) const override;
  void file_action(cmd::Dialog d, const std::string& path) override;
  bool can_undo() const override { return content_.can_undo(); }
  bool can_redo() const override { return content_.can_redo(); }
  void view_menu(Commands& out) const override;
  const ViewFigure& figure() override { return view_.figure(content_, editing_, context(base_ui_)); }
  const render::Style& figure_style() const override { return view_.figure_style(); }
  std::vector<ViewFigure> animation_frames() override;
  bool idle() const override;
  bool animating() const override;
  bool playing() const override { return view_.player.playing; }
  std::string status() const override;

  // --- the actions behind the panels and menus (also for the tests and the benchmark)
  MapContent& content() { return content_; }
  MapEditing& editing() { return editing_; }
  View view() const { return view_.view; }
  void select_view(View v) { view_.select(v); }
  int tour_step() const { return view_.tour.step; }
  std::size_t shown_steps() const { return view_.player.shown; }
  JobStatus training_status() const { return trainer_.status(); }
  void train(LearnerKind kind, bool paused = false);
  void set_speed(int index);  // an index into speeds()
  void step_training();       // one chunk while paused (or a paused start)
  const std::vector<double>& speeds() const { return tasks_.training.speeds; }
  int learner_index() const { return tasks_.training.learner; }
  void choose_learner(LearnerKind k) { tasks_.training.learner = trainable_index(k); }
  void open_shipped(const std::string& name);
  void undo();
  void redo();
  void save_map(const std::string& path);  // the map format, atomically
  void save_models(const std::string& folder);
  void load_models(const std::string& path);
  void export_evf(const std::string& path);

 private:
  UiContext context(const UiContext& base) const;  // the window's, with this document's jobs
  void edit_cell(Cell c, bool drag);
  void content_replaced();  // the map, settings or bases were replaced: the panels follow
  bool temporal_wanted() const;  // a temporal formula with EVFs whose judgement is not current
  io::EvfModel model_of(const Evf& q, const std::string& name, const std::string& task) const;

  MapContent content_;
  MapEditing editing_;
  UiContext base_ui_;  // the window's context of the last frame (for figure() between frames)
  // declared before the workers, so they outlive the jobs that publish into them
  Latest<TrainingSnapshot> trained_;
  Latest<LawSnapshot> laws_;
  Latest<ExperimentSnapshot> experiment_;
  Latest<TemporalSnapshot> temporal_;
  Rate rate_ = make_rate(0);  // shared with the training job: a new speed applies at once
  Worker trainer_;  // training (a new training cancels the old one)
  Worker analyst_;  // laws and experiments, alongside training
  Worker judge_;    // a temporal formula on the EVFs (a newer formula, EVFs or starts cancel it)
  // what judge_ was last started for: the EVFs, the formula and the starts
  std::tuple<std::shared_ptr<const TrainingSnapshot>, std::string, std::vector<std::size_t>> judged_;
  std::uint64_t seen_trained_ = 0;
  std::uint64_t trained_generation_ = ~0ULL;  // the generation training was last started for
  std::optional<LearnerKind> first_learner_;  // --learner: used for the first training only
  LearnerKind shown_learner_ = LearnerKind::Exact;  // the learner of the EVFs last shown
  std::string compose_notice_;  // the notice the last composition set ("composed ... from the table"), if any
  DomainPanel domain_;
  TasksPanel tasks_;
  ComposePanel compose_;
  ViewPanel view_;
};

}  // namespace ta::app
