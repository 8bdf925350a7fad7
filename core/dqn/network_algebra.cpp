#include "dqn/network_algebra.hpp"

#include <algorithm>
#include <cmath>

#include "evf/inf_from_sup.hpp"

namespace ta::dqn {
namespace {

// The object an action collects from the board: PICKUP on it (dsp, discounted) or a move onto it
// (relaxed), or -1.
int collected_by(game::Setting setting, const game::Layout& layout, const game::ObjectMask& present, int action) {
  if (setting == game::Setting::Relaxed) return game::object_on(layout, present, game::move_on_board(layout.player, action));
  return action == game::kPickup ? game::object_on(layout, present, layout.player) : -1;
}

void mark_ends(QueryBatch& q, int sample, game::Setting setting, const game::Layout& layout, const game::ObjectMask& present, std::size_t goal) {
  for (int a = 0; a < q.actions; ++a) {
    const int o = collected_by(setting, layout, present, a);
    q.ends_elsewhere[static_cast<std::size_t>(sample * q.actions + a)] = o >= 0 && static_cast<std::size_t>(o) != goal;
  }
}

}  // namespace

std::vector<std::uint8_t> ends_elsewhere_of(game::Setting setting, const game::Layout& layout, const game::ObjectMask& present) {
  QueryBatch q;
  q.actions = static_cast<int>(game::action_count(setting));
  q.ends_elsewhere.assign(game::kObjects * static_cast<std::size_t>(q.actions), 0);
  for (std::size_t g = 0; g < game::kObjects; ++g) mark_ends(q, static_cast<int>(g), setting, layout, present, g);
  return q.ends_elsewhere;
}

QueryBatch fixed_layout_queries(const GameInputs& inputs, game::Setting setting) {
  QueryBatch q;
  q.actions = static_cast<int>(game::action_count(setting));
  const int n = static_cast<int>(inputs.boards() * game::kObjects);
  q.input = inputs.batch(n);
  q.ends_elsewhere.assign(static_cast<std::size_t>(n * q.actions), 0);
  game::ObjectMask all;
  all.fill(true);
  for (std::size_t s = 0; s < inputs.boards(); ++s) {
    game::Layout layout = game::fixed_layout();
    layout.player = game::free_cells()[s];
    for (std::size_t g = 0; g < game::kObjects; ++g) {
      const int i = static_cast<int>(s * game::kObjects + g);
      inputs.write(q.input, i, s, g);
      mark_ends(q, i, setting, layout, all, g);
      q.goals.push_back(static_cast<std::uint8_t>(g));
    }
  }
  return q;
}

QueryBatch board_queries(game::Setting setting, const game::Layout& layout, const game::ObjectMask& present, const GameInputs& inputs) {
  QueryBatch q;
  q.actions = static_cast<int>(game::action_count(setting));
  const int goals = static_cast<int>(game::kObjects);
  q.input = inputs.batch(goals);
  q.ends_elsewhere = ends_elsewhere_of(setting, layout, present);
  for (int g = 0; g < goals; ++g) {
    inputs.write(q.input, g, layout, present, static_cast<std::size_t>(g));
    q.goals.push_back(static_cast<std::uint8_t>(g));
  }
  return q;
}

QueryBatch states_queries(game::Setting setting, const std::vector<game::GameState>& states, std::size_t first, std::size_t count, const GameInputs& inputs) {
  QueryBatch q;
  q.actions = static_cast<int>(game::action_count(setting));
  q.input = inputs.batch(static_cast<int>(count * game::kObjects));
  for (std::size_t i = 0; i < count; ++i) {
    const game::GameState& s = states[first + i];
    const QueryBatch one = board_queries(setting, s.layout, s.present, inputs);
    std::copy(one.input.data.begin(), one.input.data.end(), q.input.data.begin() + static_cast<std::ptrdiff_t>(i * one.input.data.size()));
    q.ends_elsewhere.insert(q.ends_elsewhere.end(), one.ends_elsewhere.begin(), one.ends_elsewhere.end());
    q.goals.insert(q.goals.end(), one.goals.begin(), one.goals.end());
  }
  return q;
}

std::vector<float> inf_values_from_sup(const std::vector<float>& sup, const std::vector<std::uint8_t>& ends_elsewhere, const RewardSpec& r) {
  std::vector<float> inf(sup.size());
  for (std::size_t i = 0; i < sup.size(); ++i) inf[i] = static_cast<float>(ends_elsewhere[i] ? r.rbar_min : inf_value_from_sup(sup[i], r));
  return inf;
}

std::optional<float> unreached_goal_value(const RewardSpec& r) {
  if (!(r.gamma < 1.0)) return std::nullopt;
  const double c = r.step_reward / (1.0 - r.gamma);
  if (std::abs(r.rbar_min - c) > 1e-9 * std::max(1.0, std::abs(c))) return std::nullopt;
  return static_cast<float>(r.rbar_min);
}

void set_values_outside(std::vector<float>& values, const QueryBatch& batch, const std::vector<bool>& goals, float value) {
  for (std::size_t i = 0; i < values.size(); ++i)
    if (!goals.at(batch.goals.at(i / static_cast<std::size_t>(batch.actions)))) values[i] = value;
}

NetworkValues network_values(const BaseNetworks& nets, const QueryBatch& batch) {
  const std::optional<float> unreached = unreached_goal_value(nets.rewards);
  auto values_of = [&](const GoalNetwork& n) {
    if (n.net->outputs() != batch.actions) throw std::invalid_argument("a network's outputs are not the setting's actions");
    std::vector<float> v = n.net->predict(batch.input);
    if (std::find(n.goals.begin(), n.goals.end(), false) != n.goals.end()) {
      if (!unreached) throw std::invalid_argument("a network without a goal's values, under rewards where they are not constant");
      set_values_outside(v, batch, n.goals, *unreached);
    }
    return v;
  };
  NetworkValues v;
  v.actions = batch.actions;
  for (const GoalNetwork& n : nets.bases) v.bases.push_back(values_of(n));
  v.sup = values_of(nets.sup);
  v.inf = inf_values_from_sup(v.sup, batch.ends_elsewhere, nets.rewards);
  return v;
}

int gpi_action(const std::vector<float>& q, int actions, int first, int goals) {
  int best = 0;
  float value = -INFINITY;
  for (int g = first; g < first + goals; ++g)
    for (int a = 0; a < actions; ++a)
      if (q[static_cast<std::size_t>(g * actions + a)] > value) {
        value = q[static_cast<std::size_t>(g * actions + a)];
        best = a;
      }
  return best;
}

}  // namespace ta::dqn
