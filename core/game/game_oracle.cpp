#include "game/game_oracle.hpp"

#include <cmath>
#include <queue>
#include <stdexcept>

#include "evf/exact_solver.hpp"

namespace ta::game {
namespace {

RewardSpec spec_of(Setting s, int diameter) {
  const GameRewards r = rewards_of(s);
  if (s == Setting::Discounted) return RewardSpec::discounted(r.gamma, r.r_full);
  return RewardSpec::dsp(diameter, r.step, r.r_empty, r.r_full);
}

}  // namespace

RewardSpec reward_spec_of(Setting s) {
  static const int diameter = GridDomain(board_map(fixed_layout())).diameter();
  return spec_of(s, diameter);
}

GameOracle::GameOracle(Setting setting) : GameOracle(setting, reward_spec_of(setting)) {}

GameOracle::GameOracle(Setting setting, const RewardSpec& rewards) : setting_(setting), domain_(board_map(fixed_layout())) {
  if (setting == Setting::Relaxed) throw std::invalid_argument("the relaxed game is solved per layout (relaxed_optimal_return)");
  family_ = std::make_unique<TaskFamily>(domain_, rewards);
  for (std::size_t o = 0; o < kObjects; ++o) goal_of_object_.push_back(static_cast<std::size_t>(domain_.map().goal_by_letter(static_cast<char>('a' + o))));
}

std::size_t GameOracle::state_of(Cell player) const {
  const int s = domain_.state_at(player);
  if (s < 0) throw std::out_of_range("the player stands on a free cell");
  return static_cast<std::size_t>(s);
}

GoalSet GameOracle::grid_goals(const GoalSet& objects) const {
  GoalSet grid(kObjects);
  for (std::size_t o : objects.members()) grid.insert(goal_of_object_[o]);
  return grid;
}

Task GameOracle::grid_task(const GoalSet& desired) const { return boolean_task(grid_goals(desired), family_->spec()); }

Evf GameOracle::in_grid_order(const Evf& object_order) const {
  Evf out(object_order.states, object_order.goals);
  for (std::size_t s = 0; s < out.states; ++s)
    for (std::size_t o = 0; o < kObjects; ++o)
      for (std::size_t a = 0; a < kActions; ++a) out.q[(s * kObjects + goal_of_object_[o]) * kActions + a] = object_order.q[(s * kObjects + o) * kActions + a];
  return out;
}

Evf GameOracle::evf(const GoalSet& desired) const {
  const Evf grid = solve_evf(*family_, grid_task(desired));
  Evf out(grid.states, grid.goals);
  for (std::size_t s = 0; s < grid.states; ++s)
    for (std::size_t o = 0; o < kObjects; ++o)
      for (std::size_t a = 0; a < kActions; ++a) out.q[(s * kObjects + o) * kActions + a] = grid.q[(s * kObjects + goal_of_object_[o]) * kActions + a];
  return out;
}

std::vector<double> GameOracle::optimal_values(const GoalSet& desired) const { return values_of_q(solve_q(*family_, grid_task(desired))); }

std::vector<int> board_distances(Cell from) {
  std::vector<int> d(static_cast<std::size_t>(kBoardSize * kBoardSize), -1);
  if (is_wall(from)) return d;
  std::queue<Cell> q;
  q.push(from);
  d[static_cast<std::size_t>(from.row * kBoardSize + from.col)] = 0;
  while (!q.empty()) {
    const Cell c = q.front();
    q.pop();
    for (int a = 0; a < 4; ++a) {
      const Cell n = move_on_board(c, a);
      auto& dn = d[static_cast<std::size_t>(n.row * kBoardSize + n.col)];
      if (dn >= 0) continue;
      dn = d[static_cast<std::size_t>(c.row * kBoardSize + c.col)] + 1;
      q.push(n);
    }
  }
  return d;
}

std::vector<double> relaxed_evf(const Layout& layout, const ObjectMask& present, const GoalSet& desired, const RewardSpec& values) {
  constexpr int kCells = kBoardSize * kBoardSize, kMoves = 4;
  std::vector<int> ends(kCells, -1);  // the desired object that ends the episode on a cell
  for (std::size_t o : desired.members())
    if (present[o]) ends[static_cast<std::size_t>(layout.objects[o].row * kBoardSize + layout.objects[o].col)] = static_cast<int>(o);
  auto index = [](Cell c) { return static_cast<std::size_t>(c.row * kBoardSize + c.col); };
  std::vector<double> q(static_cast<std::size_t>(kCells) * kObjects * kMoves, NAN);
  for (std::size_t g = 0; g < kObjects; ++g) {
    // γ < 1: value iteration from 0, a contraction (to 1e-13); γ = 1: Bellman-Ford from -inf, exact
    // after as many sweeps as the longest shortest path (a step costs, so no cycle pays)
    const bool discounted = values.gamma < 1.0;
    std::vector<double> v(kCells, discounted ? 0.0 : -INFINITY);
    for (int sweep = 0; sweep < 20'000; ++sweep) {
      double change = 0;
      for (int p = 0; p < kCells; ++p) {
        const Cell c{p / kBoardSize, p % kBoardSize};
        if (is_wall(c) || ends[static_cast<std::size_t>(p)] >= 0) continue;
        double best = -INFINITY;
        for (int a = 0; a < kMoves; ++a) {
          const Cell n = move_on_board(c, a);
          const int o = ends[index(n)];
          const double value = o >= 0 ? (static_cast<std::size_t>(o) == g ? values.r_full : values.rbar_min) : values.step_reward + values.gamma * v[index(n)];
          q[(static_cast<std::size_t>(p) * kObjects + g) * kMoves + static_cast<std::size_t>(a)] = value;
          best = std::max(best, value);
        }
        double& old = v[static_cast<std::size_t>(p)];
        change = std::max(change, best == old ? 0.0 : std::isinf(old) ? INFINITY : std::abs(best - old));
        old = best;
      }
      if (change <= (discounted ? 1e-13 : 0.0)) break;
    }
  }
  return q;
}

std::optional<double> relaxed_optimal_return(const Layout& layout, const GoalSet& desired, int step_limit) {
  const GameRewards r = rewards_of(Setting::Relaxed);
  const std::vector<int> d = board_distances(layout.player);
  int best = -1;
  for (std::size_t o : desired.members()) {
    const int k = d[static_cast<std::size_t>(layout.objects[o].row * kBoardSize + layout.objects[o].col)];
    if (k > 0 && (best < 0 || k < best)) best = k;
  }
  if (best < 0 || best > step_limit) return std::nullopt;
  return r.step * (best - 1) + r.r_full;  // entering the object's cell pays r_U instead of a step
}

}  // namespace ta::game
