// The object game's frame: its jobs, its panels and the commands that act on it.
#include "game_document.hpp"

#include <imgui.h>

#include <algorithm>
#include <filesystem>

#include "io/network_file.hpp"

namespace ta::app {

GameDocument::GameDocument(std::string& notice, game::Setting setting, std::vector<std::string> files)
    : Document(notice), content_(setting, std::move(files)) {
  panels_.text = content_.expression().text;
}

GameDocument::~GameDocument() { trainer_.cancel(); }

std::unique_ptr<GameDocument> open_game_document(std::string& notice, game::Setting s, std::vector<std::string> files) {
  try {
    return std::make_unique<GameDocument>(notice, s, std::move(files));
  } catch (const std::exception& e) {
    notice = std::string("error: cannot open the object game: ") + e.what();
    return nullptr;
  }
}

void GameDocument::train(const std::string& task, long steps, std::uint64_t seed) {
  trainer_.start("train " + task, network_training_job(content_.setting(), task, steps, seed, judge_every(content_.setting()), trained_));
}

void GameDocument::poll() {
  // a network trained live takes its place in the set at every report
  if (trained_.version() == seen_trained_) return;
  seen_trained_ = trained_.version();
  if (const auto snap = trained_.get())
    if (const std::string error = content_.accept(*snap); !error.empty()) notice_ = "error: the trained network cannot join the set: " + error;
}

void GameDocument::draw(const UiContext& ui, const std::function<bool(int)>& place, Commands& out) {
  if (place(0)) panels_.draw_domain(content_, ui, out);
  if (place(1)) panels_.draw_networks(content_, ui, trainer_.status(), out);
  if (place(2)) panels_.draw_compose(content_, ui, out);
  if (!place(3)) return;
  const bool laws = panels_.view == GameView::Laws;
  const auto data = figures_.get(content_, laws);
  panels_.draw_view(content_, data, data && data->answers(content_.views_key(), content_.starts_key(), laws), figures_.error(content_), ui, out);
}

Next GameDocument::apply(const Command& command) {
  Next next;
  std::visit(Overloaded{
                 [&](const cmd::TrainNetwork& c) { train(c.task, c.steps, c.seed); },
                 [&](const cmd::RestoreShipped& c) {
                   if (trainer_.busy()) return;  // a training in progress would put its network back at once
                   const std::string error = content_.restore_shipped(c.task);
                   notice_ = error.empty() ? "the shipped " + c.task + " network is back in the set" : "error: " + error;
                 },
                 [&](const cmd::PauseTraining&) { trainer_.pause(); },
                 [&](const cmd::ResumeTraining&) { trainer_.resume(); },
                 [&](const cmd::CancelTraining&) { trainer_.cancel(); },
                 [&](const cmd::Compose& c) {
                   panels_.text = c.text;
                   content_.compose(c.text);
                 },
                 [&](const cmd::ToggleObject& c) {
                   content_.toggle_object(c.object);
                   panels_.text = content_.expression().text;
                 },
                 [&](const cmd::SelectGameView& c) { panels_.select(c.view); },
                 [&](const cmd::PresentStep& c) { panels_.present_step(c.delta); },
                 [&](const cmd::NewLayout&) { content_.new_layout(); },
                 [&](const cmd::AddStart& c) {
                   content_.add_start(c.cell);
                   panels_.player.replay();
                 },
                 [&](const cmd::ResetStarts&) {
                   content_.reset_starts();
                   panels_.player.show_whole();
                 },
                 [&](const cmd::TogglePlay&) {
                   if (panels_.view == GameView::Trajectories) panels_.player.toggle();
                 },
                 [&](const cmd::OpenGame& c) {
                   if (c.setting == content_.setting()) return;
                   notice_.clear();  // what this setting said does not stay in the next
                   if (auto g = open_game_document(notice_, c.setting)) next = Next::replace(std::move(g));
                 },
                 [&](const cmd::CloseGame&) { next = Next::close(); },
                 [](const auto&) {},  // the window's, or another kind's
             },
             command);
  return next;
}

bool GameDocument::open(const std::string& path) {
  if (std::filesystem::path(path).extension() != ".npz" || !io::is_network_file(path)) return false;
  load_network(path);
  return true;
}

void GameDocument::load_network(const std::string& path) {
  if (const std::string error = content_.load(path); !error.empty()) {
    notice_ = "error: " + error;
    return;
  }
  const auto& nets = content_.networks();
  const auto it = std::find_if(nets.begin(), nets.end(), [&](const NetworkInfo& n) { return n.file == path; });
  notice_ = "loaded " + path + (it != nets.end() ? " as the " + it->task + " network" : std::string());
}

bool GameDocument::offers(cmd::Dialog d) const {
  switch (d) {
    case cmd::Dialog::Open:
    case cmd::Dialog::Export:
    case cmd::Dialog::LoadNetwork: return true;
    case cmd::Dialog::ExportAnimation: return panels_.view == GameView::Trajectories;
    default: return false;
  }
}

void GameDocument::file_action(cmd::Dialog d, const std::string& path) {
  if (d == cmd::Dialog::LoadNetwork) load_network(path);
}

void GameDocument::view_menu(Commands& out) const {
  for (GameView v : kGameViews)
    if (ImGui::MenuItem(game_view_label(v), nullptr, panels_.view == v)) out.push(cmd::SelectGameView{v});
}

std::vector<ViewFigure> GameDocument::animation_frames() {
  std::vector<ViewFigure> frames;
  const auto data = figures_.last();  // what the view shows
  if (panels_.view != GameView::Trajectories || !data) return frames;
  std::size_t longest = 0;
  game_trajectories_view(*data, 0, &longest);
  for (std::size_t t = 0; t <= longest; ++t) frames.push_back(game_trajectories_view(*data, t, nullptr));
  return frames;
}

bool GameDocument::idle() const {
  return !trainer_.busy() && seen_trained_ == trained_.version() && figures_.settled(content_, panels_.view == GameView::Laws);
}

bool GameDocument::animating() const {
  return (trainer_.busy() && !trainer_.parked()) || figures_.busy() || panels_.player.playing;
}

std::string GameDocument::status() const {
  return std::string("object game (") + game::setting_name(content_.setting()) + ")  |  " + std::to_string(content_.networks().size()) + " base networks";
}

}  // namespace ta::app
