#pragma once
// The object game's document (thesis 4.4.2, 5.4, 5.5.2): its content (GameContent), its four
// panels (GamePanels), the worker that trains one of its networks live and the one that computes
// what its figures draw (GameFigureWorker).
#include <memory>

#include "document.hpp"
#include "game_content.hpp"
#include "game_figure_worker.hpp"
#include "game_panels.hpp"
#include "network_job.hpp"

namespace ta::app {

class GameDocument final : public Document {
 public:
  // The setting's shipped networks, or `files`; throws io::NetworkFileError naming a bad file.
  GameDocument(std::string& notice, game::Setting setting, std::vector<std::string> files = {});
  ~GameDocument() override;

  void poll() override;
  void draw(const UiContext& ui, const std::function<bool(int)>& place, Commands& out) override;
  Next apply(const Command& c) override;
  bool open(const std::string& path) override;  // a network file joins the set
  bool offers(cmd::Dialog d) const override;
  void file_action(cmd::Dialog d, const std::string& path) override;
  void view_menu(Commands& out) const override;
  const ViewFigure& figure() override { return panels_.figure(content_, figures_.last()); }
  const render::Style& figure_style() const override { return panels_.figure_style(); }
  std::vector<ViewFigure> animation_frames() override;
  bool idle() const override;
  bool animating() const override;
  bool playing() const override { return panels_.player.playing; }
  std::string status() const override;

  // --- for the tests
  GameContent& content() { return content_; }
  GamePanels& panels() { return panels_; }
  // What the figures last drew from (computed on a worker; nullptr before any).
  std::shared_ptr<const GameFigureData> figure_data() const { return figures_.last(); }
  JobStatus training_status() const { return trainer_.status(); }
  void train(const std::string& task, long steps, std::uint64_t seed);  // Base tasks > Train
  void load_network(const std::string& path);  // into the set

 private:
  GameContent content_;
  GamePanels panels_;
  Latest<NetworkSnapshot> trained_;  // before trainer_: the job publishes here until it joins
  Worker trainer_;
  std::uint64_t seen_trained_ = 0;
  GameFigureWorker figures_;
};

// The game in a setting, or nullptr with the notice saying why it cannot open.
std::unique_ptr<GameDocument> open_game_document(std::string& notice, game::Setting s, std::vector<std::string> files = {});

}  // namespace ta::app
