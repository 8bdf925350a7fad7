#include "dqn/exact_composition.hpp"

#include <array>
#include <map>
#include <memory>
#include <stdexcept>
#include <utility>

#include "game/game_oracle.hpp"
#include "game/objects.hpp"

namespace ta::dqn {
namespace {

constexpr int kMoves = 4;

// The learned tasks' and SUP's exact EVFs of one board, for every player cell at once
// (relaxed_evf's order). A game's player moves far more often than it collects, so a board's EVFs
// are kept from one call to the next while some game still stands on it, and dropped after: the
// memory is that of the boards in play (at most play_relaxed's block of games), floats.
class ExactBoards {
 public:
  using Evfs = std::vector<std::vector<float>>;

  explicit ExactBoards(const NetworkSet& set) : values_(set.value_spec()) {
    for (const std::string& t : set.learned_tasks()) tasks_.push_back(game::desired_objects(game::parse_game_task(t)));
    tasks_.push_back(GoalSet(game::kObjects, true));  // SUP, last
  }

  // Call begin() before the boards of one call's states; boards the last call used and this one
  // does not are dropped.
  void begin() { previous_ = std::exchange(current_, {}); }

  const Evfs& of(const game::Layout& layout, const game::ObjectMask& present) {
    Key key{};
    for (std::size_t o = 0; o < game::kObjects; ++o) {
      key[3 * o] = static_cast<std::int8_t>(layout.objects[o].row);
      key[3 * o + 1] = static_cast<std::int8_t>(layout.objects[o].col);
      key[3 * o + 2] = present[o];
    }
    if (const auto hit = current_.find(key); hit != current_.end()) return hit->second;
    if (auto old = previous_.extract(key)) return current_.insert(std::move(old)).position->second;
    Evfs evfs;
    for (const GoalSet& t : tasks_) {
      const std::vector<double> exact = game::relaxed_evf(layout, present, t, values_);
      evfs.emplace_back(exact.begin(), exact.end());
    }
    return current_.emplace(key, std::move(evfs)).first->second;
  }

 private:
  using Key = std::array<std::int8_t, 3 * game::kObjects>;
  RewardSpec values_;
  std::vector<GoalSet> tasks_;
  std::map<Key, Evfs> current_, previous_;
};

}  // namespace

BatchPolicy exact_composed_policy(const NetworkSet& set, const TaskExpr& expr) {
  if (set.setting() != game::Setting::Relaxed) throw std::invalid_argument("exact composition is played in the relaxed game; dsp and discounted compare with the oracle directly");
  if (!(set.value_spec().gamma < 1.0)) throw std::invalid_argument("exact relaxed values need the networks' gamma below 1 (a goal no path reaches is worth -inf at gamma 1)");
  auto boards = std::make_shared<ExactBoards>(set);
  return [&set, expr, boards](const std::vector<game::GameState>& states) {
    std::vector<int> actions;
    constexpr std::size_t per_cell = game::kObjects * kMoves;
    boards->begin();
    for (const game::GameState& s : states) {
      const ExactBoards::Evfs& evfs = boards->of(s.layout, s.present);
      const std::size_t at = static_cast<std::size_t>(s.layout.player.row * game::kBoardSize + s.layout.player.col) * per_cell;
      auto at_player = [at](const std::vector<float>& evf) { return std::vector<float>(evf.begin() + static_cast<std::ptrdiff_t>(at), evf.begin() + static_cast<std::ptrdiff_t>(at + per_cell)); };
      NetworkValues learned;
      learned.actions = kMoves;
      for (std::size_t t = 0; t + 1 < evfs.size(); ++t) learned.bases.push_back(at_player(evfs[t]));
      learned.sup = at_player(evfs.back());
      learned.inf = inf_values_from_sup(learned.sup, ends_elsewhere_of(game::Setting::Relaxed, s.layout, s.present), set.value_spec());
      actions.push_back(gpi_action(compose_values(expr, set.predicates_of(learned)), kMoves, 0, static_cast<int>(game::kObjects)));
    }
    return actions;
  };
}

}  // namespace ta::dqn
