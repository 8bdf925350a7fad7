#pragma once
// Zero-shot composition of networks (thesis 5.4): the EVF algebra of chapter 5 over the values the
// base networks give a batch of (board, goal) questions. Each base network answers the batch once;
// the expression is then evaluated by the one `evaluate` over QBatchAlgebra, the same max, min and
// Q̄_SUP + Q̄_INF - Q̄ as for tables. Q̄_INF comes from Q̄_SUP (no network learns NOT).
#include <cstdint>
#include <optional>
#include <vector>

#include "algebra/algebra.hpp"
#include "game/game_env.hpp"
#include "dqn/game_inputs.hpp"
#include "nn/network.hpp"

namespace ta::dqn {

// Questions to the networks: per sample a picture of the player's board stacked with a goal
// image, and which actions end the episode at an object other than that goal (where Q̄_INF is
// the wrong-goal reward, as Q̄_SUP is).
struct QueryBatch {
  nn::Tensor<float> input;               // (N, 6, S, S)
  std::vector<std::uint8_t> ends_elsewhere;  // N x actions
  std::vector<std::uint8_t> goals;           // per sample: its goal object
  int actions = 0;
  int size() const { return input.shape.empty() ? 0 : input.shape[0]; }
};
// The fixed layout: every board (the oracle's state order) against every goal, sample s * 6 + g.
QueryBatch fixed_layout_queries(const GameInputs& inputs, game::Setting setting);
// One board (any layout, the objects left) against every goal, sample g.
QueryBatch board_queries(game::Setting setting, const game::Layout& layout, const game::ObjectMask& present, const GameInputs& inputs);

// One board's ends_elsewhere, sample g (as board_queries has it), without the pictures.
std::vector<std::uint8_t> ends_elsewhere_of(game::Setting setting, const game::Layout& layout, const game::ObjectMask& present);

// States[first, first + count) (any layouts, the objects left) against every goal, sample 6 i + g.
QueryBatch states_queries(game::Setting setting, const std::vector<game::GameState>& states, std::size_t first, std::size_t count,
                          const GameInputs& inputs);

// A network and the goal objects it was trained on (its goal buffer at the end).
struct GoalNetwork {
  nn::Network<float>* net = nullptr;
  std::vector<bool> goals = std::vector<bool>(game::kObjects, true);
};
struct BaseNetworks {
  std::vector<GoalNetwork> bases;  // in the expression's base order
  GoalNetwork sup;                 // Q̄_SUP, learned once (task SUP)
  RewardSpec rewards;  // the rewards the values are in (the training's γ, r̄_MIN = its wrong-goal reward)
};

// Q̄(s, g, a) for a goal g that no episode of the task ends at (in the relaxed game a task's
// undesired objects are collected in passing): every path ends elsewhere, paying the step reward r
// per step and r̄_MIN on its last, or runs forever, so with r̄_MIN = r / (1 - γ) each is worth
// r̄_MIN exactly, from every state and action. A network needs no training there (and its goal
// buffer never holds g). nullopt for other rewards, where the value depends on the path.
std::optional<float> unreached_goal_value(const RewardSpec& r);
// Sets the values of every sample of `batch` whose goal is not among `goals` to `value`.
void set_values_outside(std::vector<float>& values, const QueryBatch& batch, const std::vector<bool>& goals, float value);

// Every base network's and Q̄_SUP's values on the batch (N x actions each; at a goal outside a
// network's buffer unreached_goal_value), and Q̄_INF.
struct NetworkValues {
  std::vector<std::vector<float>> bases;
  std::vector<float> sup, inf;
  int actions = 0;
};
NetworkValues network_values(const BaseNetworks& nets, const QueryBatch& batch);

// Q̄_INF from Q̄_SUP (inf_value_from_sup) over a batch; where an action ends at another object
// (ends_elsewhere) both are the wrong-goal reward r̄_MIN.
std::vector<float> inf_values_from_sup(const std::vector<float>& sup, const std::vector<std::uint8_t>& ends_elsewhere, const RewardSpec& r);

// The EVF algebra on a batch's values.
struct QBatchAlgebra {
  using Value = std::vector<float>;
  const NetworkValues* v;
  Value top() const { return v->sup; }
  Value bottom() const { return v->inf; }
  Value base(int i) const { return v->bases.at(static_cast<std::size_t>(i)); }
  Value join(const Value& a, const Value& b) const { return zip(a, b, [](float x, float y) { return std::max(x, y); }); }
  Value meet(const Value& a, const Value& b) const { return zip(a, b, [](float x, float y) { return std::min(x, y); }); }
  Value complement(const Value& a) const {
    Value r(a.size());
    for (std::size_t i = 0; i < a.size(); ++i) r[i] = (v->sup[i] + v->inf[i]) - a[i];
    return r;
  }

 private:
  template <class F>
  static Value zip(const Value& a, const Value& b, F f) {
    Value r(a.size());
    for (std::size_t i = 0; i < a.size(); ++i) r[i] = f(a[i], b[i]);
    return r;
  }
};

inline std::vector<float> compose_values(const TaskExpr& expr, const NetworkValues& v) { return evaluate(expr, QBatchAlgebra{&v}); }

// The GPI action of sample block [first, first + goals): argmax_a max_g Q(s, g, a), the lowest
// action on ties.
int gpi_action(const std::vector<float>& q, int actions, int first, int goals);

}  // namespace ta::dqn
