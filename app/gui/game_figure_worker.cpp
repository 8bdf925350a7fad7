#include "game_figure_worker.hpp"

namespace ta::app {

std::shared_ptr<const GameFigureData> GameFigureWorker::get(const GameContent& g, bool laws) {
  std::shared_ptr<const GameFigureData> have = latest_.get();
  if ((have && have->answers(g.views_key(), g.starts_key(), laws)) || worker_.busy()) return have;
  // a computation that failed for these keys is not tried again until they change
  if (worker_.status().state == JobState::Failed && asked_views_ == g.views_key() && asked_starts_ == g.starts_key()) return have;
  asked_views_ = g.views_key();
  asked_starts_ = g.starts_key();
  worker_.start("game views", [in = g.snapshot(laws), have, this](JobControl& control) {
    auto data = std::make_shared<GameFigureData>(compute_game_figure_data(in, have.get(), [&] { control.check(); }));
    latest_.publish(std::move(data));
  });
  return have;
}

bool GameFigureWorker::settled(const GameContent& g, bool laws) const {
  if (worker_.busy()) return false;
  const auto have = latest_.get();
  return (have && have->answers(g.views_key(), g.starts_key(), laws)) || !error(g).empty();
}

std::string GameFigureWorker::error(const GameContent& g) const {
  const JobStatus s = worker_.status();
  return s.state == JobState::Failed && asked_views_ == g.views_key() && asked_starts_ == g.starts_key() ? s.detail : std::string();
}

}  // namespace ta::app
