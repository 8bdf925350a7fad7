#pragma once
// The object game document's content (thesis 4.4.2, 5.4, 5.5.2): a setting, its base networks
// (the shipped ones or files), the expression and the views of its zero-shot composition, the
// random layout shown in relaxed, and the starts of the trajectories. No drawing, no threads:
// its views' data is computed from snapshot() (game_figure_data).
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "game_figure_data.hpp"
#include "network_job.hpp"
#include "map_content.hpp"

namespace ta::app {

// A network of the set, as its file says.
struct NetworkInfo {
  std::string task, file;
  long steps = 0;
  std::vector<std::pair<long, double>> log;  // (steps, optimal fraction or success rate)
};

class GameContent {
 public:
  // Loads the setting's shipped networks, or `files`; throws io::NetworkFileError naming a bad file.
  explicit GameContent(game::Setting setting, std::vector<std::string> files = {});

  game::Setting setting() const { return setting_; }
  const std::vector<NetworkInfo>& networks() const { return info_; }
  const dqn::NetworkSet& network_set() const { return *set_; }
  const std::vector<dqn::NamedNetwork>& named_networks() const { return nets_; }

  // A network file (of this setting, in the set's rewards) takes the place of the set's network
  // of its task, or joins the set; "" or why it was refused (the set then stays as it was).
  std::string load(const std::string& file);
  // The same for a network trained in the app (at every report): the views follow it.
  std::string accept(const NetworkSnapshot& trained);
  // The setting's shipped network of a task (Blue, ..., SUP) back in its place; "" or why not.
  std::string restore_shipped(const std::string& task);
  // The networks trained (or being trained) in the app, by task.
  std::vector<std::string> trained_in_app() const;

  // --- the expression (over Blue, Purple, Beige, Square, Circle), or a temporal formula over them
  bool compose(const std::string& text);
  const ExpressionState& expression() const { return expr_; }
  GoalSet objects() const;  // what the expression desires (empty before one parses)
  // Adds or removes an object and composes the minimal expression of the result.
  void toggle_object(std::size_t object);
  // Every task the networks generate, as minimal expressions (for the picker).
  const std::vector<std::string>& generated() const { return generated_; }

  // --- the board
  const game::Layout& layout() const { return layout_; }
  std::uint64_t layout_seed() const { return seed_; }
  void new_layout();  // relaxed: the next seeded random layout
  // Trajectory starts (cells); default: the corners, relaxed: the layout's start.
  const std::vector<Cell>& starts() const { return starts_; }
  void add_start(Cell c);
  void reset_starts();

  // --- what the views draw is computed elsewhere (a worker) from this copy of the content
  GameSnapshot snapshot(bool laws) const;
  // views_key: changes with the networks, the expression or the layout (unique across documents);
  // starts_key: with the starts
  std::uint64_t views_key() const { return views_key_; }
  std::uint64_t starts_key() const { return starts_key_; }

 private:
  std::string replace(dqn::NamedNetwork net, const RewardSpec& values, NetworkInfo info);  // refuses values in other rewards
  bool compose_temporal(const std::string& text, const ExprError& boolean);  // into expr_, or its error
  void changed();
  void starts_changed();
  game::Setting setting_;
  std::vector<dqn::NamedNetwork> nets_;  // the set's networks, kept to rebuild it
  RewardSpec values_;
  std::unique_ptr<dqn::NetworkSet> set_;
  std::vector<NetworkInfo> info_;
  std::vector<std::string> generated_;
  ExpressionState expr_;
  game::Layout layout_;
  std::uint64_t seed_ = 1;
  std::vector<Cell> starts_;
  std::uint64_t views_key_ = 0, starts_key_ = 0;
};

// The task's name as the views title it.
std::string game_title(const GameContent& g);

}  // namespace ta::app
