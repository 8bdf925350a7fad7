#include "game_session.hpp"

#include "board.hpp"
#include "view_figures.hpp"
#include "network_file.hpp"
#include "network_set_file.hpp"
#include "rng.hpp"

namespace ta::app {

GameSession::GameSession(game::Setting setting, std::vector<std::string> files) : setting_(setting) {
  if (files.empty()) files = io::shipped_network_paths(setting);
  set_ = std::make_unique<dqn::NetworkSet>(io::load_network_set(setting, files));  // checks the files as a set
  values_ = set_->value_spec();
  for (const std::string& f : files) {
    io::SavedNetwork n = io::load_network(f);
    info_.push_back({n.meta.task == "1" ? "SUP" : n.meta.task, f, n.meta.steps, n.meta.log});
    nets_.push_back({n.meta.task, std::move(n.network), n.meta.goals});
  }
  generated_ = set_->generated_tasks();
  layout_ = game::fixed_layout();
  if (setting_ == game::Setting::Relaxed) new_layout();
  reset_starts();
  compose(set_->learned_tasks().empty() ? "Blue" : set_->learned_tasks().front());
}

void GameSession::accept(const NetworkSnapshot& trained) {
  if (trained.setting != setting_) return;
  const std::string task = trained.task == "SUP" ? "1" : trained.task;
  std::size_t i = 0;
  while (i < nets_.size() && nets_[i].task != task) ++i;
  if (i == nets_.size()) {
    nets_.push_back({task, trained.network, trained.goals});
    info_.push_back({});
  } else {
    nets_[i].network = trained.network;
    nets_[i].goals = trained.goals;
  }
  info_[i] = {trained.task, trained.finished ? "trained in the app" : "training in the app", trained.steps, trained.log};
  set_ = std::make_unique<dqn::NetworkSet>(setting_, nets_, values_);
  generated_ = set_->generated_tasks();
  changed();
}

bool GameSession::compose(const std::string& text) {
  expr_.text = text;
  try {
    expr_.expr = set_->parse(text);
    expr_.error = {};
  } catch (const ExprError& e) {
    expr_.error = Problem(e.what(), 1, e.column());
    return false;
  } catch (const std::invalid_argument& e) {
    expr_.error = Problem(e.what());
    return false;
  }
  changed();
  return true;
}

GoalSet GameSession::objects() const { return expr_.expr ? set_->goals_of(*expr_.expr) : GoalSet(game::kObjects); }

void GameSession::toggle_object(std::size_t object) {
  GoalSet want = objects();
  want.contains(object) ? want.erase(object) : want.insert(object);
  for (const std::string& t : generated_)
    if (set_->goals_of(set_->parse(t)) == want) {
      compose(t);
      return;
    }
}

void GameSession::new_layout() {
  Rng rng(++seed_);
  layout_ = game::random_layout(rng);
  reset_starts();
  changed();
}

void GameSession::add_start(Cell c) {
  if (game::is_wall(c)) return;
  if (setting_ == game::Setting::Relaxed && std::find(layout_.objects.begin(), layout_.objects.end(), c) != layout_.objects.end()) return;
  if (starts_.size() >= 6) starts_.erase(starts_.begin());  // the oldest makes room: a readable view
  starts_.push_back(c);
  paths_.reset();
  episodes_.reset();
  ++version_;
}

void GameSession::reset_starts() {
  starts_.clear();
  if (setting_ == game::Setting::Relaxed) {
    starts_.push_back(layout_.player);
  } else {
    const game::GameOracle oracle(setting_);
    for (std::size_t s : oracle.domain().corner_starts()) starts_.push_back(oracle.domain().cell_of(s));
  }
  paths_.reset();
  episodes_.reset();
  ++version_;
}

const figures::GameTaskViews& GameSession::views() {
  if (!views_) views_ = figures::game_task_views(*set_, *expr_.expr, layout_);
  return *views_;
}

const std::vector<dqn::GameEpisode>& GameSession::episodes() {
  if (!episodes_) episodes_ = figures::game_episodes(*set_, *expr_.expr, layout_, starts_);
  return *episodes_;
}

const std::vector<render::Path>& GameSession::paths() {
  if (!paths_) {
    paths_.emplace();
    for (const dqn::GameEpisode& e : episodes()) paths_->push_back(render::path_of(e, render::path_color(paths_->size())));
  }
  return *paths_;
}

void GameSession::changed() {
  views_.reset();
  paths_.reset();
  episodes_.reset();
  ++version_;
}

}  // namespace ta::app
