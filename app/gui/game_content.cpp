#include "game_content.hpp"

#include "temporal/formula.hpp"
#include "temporal_views.hpp"

#include "game/board.hpp"
#include "algebra/task_expr.hpp"
#include "io/network_file.hpp"
#include "io/network_set_file.hpp"
#include "support/rng.hpp"

#include <filesystem>
#include <sstream>
#include <utility>

namespace ta::app {

namespace {
// Keys drawn from one counter: a key of one document never answers for another.
std::uint64_t next_key() {
  static std::uint64_t counter = 0;  // the UI thread's alone
  return ++counter;
}
std::string shown_task(const std::string& task) { return task == "1" ? "SUP" : task; }
std::string format_number(double x) {
  std::ostringstream out;
  out << x;
  return out.str();
}
}  // namespace

GameContent::GameContent(game::Setting setting, std::vector<std::string> files) : setting_(setting) {
  if (files.empty()) files = io::shipped_network_paths(setting);
  io::LoadedNetworks loaded = io::load_networks(setting, files);
  for (std::size_t i = 0; i < files.size(); ++i) info_.push_back({shown_task(loaded.metas[i].task), files[i], loaded.metas[i].steps, loaded.metas[i].log});
  nets_ = loaded.nets;
  values_ = loaded.values;
  set_ = std::make_unique<dqn::NetworkSet>(io::network_set_of(setting, std::move(loaded)));  // checks the files as a set
  generated_ = set_->generated_tasks();
  layout_ = game::fixed_layout();
  if (setting_ == game::Setting::Relaxed) new_layout();
  reset_starts();
  compose(set_->learned_tasks().empty() ? "Blue" : set_->learned_tasks().front());
}

std::string GameContent::replace(dqn::NamedNetwork net, const RewardSpec& values, NetworkInfo info) {
  if (values.gamma != values_.gamma || values.rbar_min != values_.rbar_min)
    return "its values are in other rewards (gamma " + format_number(values.gamma) + ", wrong-goal reward " + format_number(values.rbar_min) +
           ") than the set's (" + format_number(values_.gamma) + ", " + format_number(values_.rbar_min) + "): they do not compose";
  std::size_t i = 0;
  while (i < nets_.size() && nets_[i].task != net.task) ++i;
  // in place, the old network kept aside should the set refuse the new one: no copy of the others
  std::optional<dqn::NamedNetwork> old;
  if (i == nets_.size()) nets_.push_back(std::move(net));
  else old = std::exchange(nets_[i], std::move(net));
  const std::vector<std::string> tasks_before = set_->learned_tasks();
  try {
    set_ = std::make_unique<dqn::NetworkSet>(setting_, nets_, values_);
  } catch (const std::invalid_argument& e) {
    if (old) nets_[i] = std::move(*old);
    else nets_.pop_back();
    return e.what();
  }
  if (i == info_.size()) info_.emplace_back();
  info_[i] = std::move(info);
  // the minimal expressions depend on the learned tasks alone (5 ms: not at every report of a training)
  if (set_->learned_tasks() != tasks_before) generated_ = set_->generated_tasks();
  // the expression on screen may use a predicate the new set cannot make
  if (expr_.expr) try {
      (void)set_->parse(print_expr(*expr_.expr, game::predicate_names()));
    } catch (const std::exception&) {
      compose(set_->learned_tasks().front());
    }
  changed();
  return {};
}

std::string GameContent::load(const std::string& file) {
  try {
    io::LoadedNetworks loaded = io::load_networks(setting_, {file});
    const io::NetworkMeta& m = loaded.metas[0];
    const std::string error = replace(std::move(loaded.nets[0]), loaded.values, {shown_task(m.task), file, m.steps, m.log});
    return error.empty() ? error : file + ": " + error;
  } catch (const io::NetworkFileError& e) {
    return e.what();
  }
}

std::string GameContent::accept(const NetworkSnapshot& trained) {
  if (trained.setting != setting_) return "a network of the " + std::string(game::setting_name(trained.setting)) + " setting does not fit this one";
  const std::string task = trained.task == "SUP" ? "1" : trained.task;
  return replace({task, trained.network, trained.goals}, trained.values,
                 {trained.task, trained.finished ? "trained in the app" : "training in the app", trained.steps, trained.log});
}

std::string GameContent::restore_shipped(const std::string& task) {
  for (const std::string& file : io::shipped_network_paths(setting_))
    if (std::filesystem::path(file).stem() == task) return load(file);
  return "no shipped " + task + " network in the " + game::setting_name(setting_) + " setting";
}

std::vector<std::string> GameContent::trained_in_app() const {
  std::vector<std::string> out;
  for (const NetworkInfo& n : info_)
    if (n.file.ends_with("in the app")) out.push_back(n.task);
  return out;
}

bool GameContent::compose(const std::string& text) {
  expr_.text = text;
  try {
    expr_.expr = set_->parse(text);
    expr_.automaton.reset();
    expr_.error = {};
  } catch (const ExprError& boolean) {
    if (!compose_temporal(text, boolean)) return false;
  } catch (const std::invalid_argument& e) {
    expr_.error = Problem(e.what());
    return false;
  }
  changed();
  return true;
}

bool GameContent::compose_temporal(const std::string& text, const ExprError& boolean) {
  // not a Boolean task: a temporal formula over the predicates? Its parser's error is shown when it read further
  try {
    const Formula f = parse_formula(text, game::predicate_names());
    if (!is_temporal(f)) throw boolean;
    expr_.automaton = std::make_shared<const Automaton>(compile_automaton(f, game::predicate_goals(), game::kObjects));
    expr_.error = {};
    return true;
  } catch (const ExprError& temporal) {
    const ExprError& e = temporal.column() > boolean.column() ? temporal : boolean;
    expr_.error = Problem(e.what(), 1, e.column());
  } catch (const TemporalTaskError& refused) {
    expr_.error = Problem(refused.what());
  }
  return false;
}

GoalSet GameContent::objects() const { return expr_.expr && !expr_.temporal() ? set_->goals_of(*expr_.expr) : GoalSet(game::kObjects); }

void GameContent::toggle_object(std::size_t object) {
  GoalSet want = objects();
  want.contains(object) ? want.erase(object) : want.insert(object);
  for (const std::string& t : generated_)
    if (set_->goals_of(set_->parse(t)) == want) {
      compose(t);
      return;
    }
}

void GameContent::new_layout() {
  Rng rng(++seed_);
  layout_ = game::random_layout(rng);
  reset_starts();
  changed();
}

void GameContent::add_start(Cell c) {
  if (game::is_wall(c)) return;
  if (setting_ == game::Setting::Relaxed && std::find(layout_.objects.begin(), layout_.objects.end(), c) != layout_.objects.end()) return;
  if (starts_.size() >= 6) starts_.erase(starts_.begin());  // the oldest makes room: a readable view
  starts_.push_back(c);
  starts_changed();
}

void GameContent::reset_starts() {
  starts_.clear();
  if (setting_ == game::Setting::Relaxed) {
    starts_.push_back(layout_.player);
  } else {
    const GridDomain board(game::board_map(layout_));
    for (std::size_t s : board.corner_starts()) starts_.push_back(board.cell_of(s));
  }
  starts_changed();
}

GameSnapshot GameContent::snapshot(bool laws) const {
  // before any expression parsed (none of the set's names did): the empty task
  const std::string task = expr_.expr ? print_expr(*expr_.expr, game::predicate_names()) : "0";
  return {setting_, nets_, values_, task, expr_.temporal() ? expr_.text : "", game_title(*this), layout_, starts_, laws, views_key_, starts_key_};
}

std::string game_title(const GameContent& g) {
  const auto& e = g.expression();
  if (e.temporal()) return figures::with_symbols(e.text) + " (" + game::setting_name(g.setting()) + ")";
  return (e.expr ? print_expr(*e.expr, game::predicate_names(), Notation::Unicode) : std::string("?")) + " (" + game::setting_name(g.setting()) + ")";
}

void GameContent::changed() { views_key_ = next_key(); }

void GameContent::starts_changed() { starts_key_ = next_key(); }

}  // namespace ta::app
