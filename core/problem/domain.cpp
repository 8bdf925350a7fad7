#include "problem/domain.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace ta {

const char* action_name(int action) {
  static const char* const names[] = {"UP", "RIGHT", "DOWN", "LEFT", "STAY"};
  return action >= 0 && action < 5 ? names[action] : "?";
}

std::string slip_problem(double slip) {
  if (slip >= 0.0 && slip <= kMaxSlip) return "";
  return "slip must be in [0, " + std::to_string(kMaxSlip).substr(0, 4) + "], got " + std::to_string(slip);
}

GridDomain::GridDomain(GridMap map, double slip) : map_(std::move(map)), slip_(slip) {
  if (const std::string why = slip_problem(slip); !why.empty()) throw std::invalid_argument(why);
  state_of_cell_.assign(static_cast<std::size_t>(map_.rows * map_.cols), -1);
  for (int r = 0; r < map_.rows; ++r)
    for (int c = 0; c < map_.cols; ++c)
      if (!map_.is_wall(r, c)) {
        state_of_cell_[static_cast<std::size_t>(r * map_.cols + c)] = static_cast<int>(cells_.size());
        cells_.push_back({r, c});
      }
  goal_of_state_.assign(cells_.size(), -1);
  for (std::size_t g = 0; g < map_.goals.size(); ++g) {
    auto s = static_cast<std::size_t>(state_at(map_.goals[g]));
    goal_states_.push_back(s);
    goal_of_state_[s] = static_cast<int>(g);
  }
  const int dr[] = {-1, 0, 1, 0}, dc[] = {0, 1, 0, -1};
  next_.resize(cells_.size() * kActions);
  for (std::size_t s = 0; s < cells_.size(); ++s) {
    for (int a = 0; a < 4; ++a) {
      int to = state_at({cells_[s].row + dr[a], cells_[s].col + dc[a]});
      next_[s * kActions + static_cast<std::size_t>(a)] = to < 0 ? s : static_cast<std::size_t>(to);
    }
    next_[s * kActions + kStay] = s;
  }
  // one breadth-first search per state, in one reused row: the diameter sets r̄_MIN for DSP (the
  // map loader's kMaxMapStates bounds the |S|^2 time); the rows from goals are kept
  const std::size_t n = cells_.size();
  std::vector<int> row(n);
  std::vector<std::size_t> queue(n);
  goal_dist_.assign(goal_states_.size() * n, -1);
  for (std::size_t from = 0; from < n; ++from) {
    std::fill(row.begin(), row.end(), -1);
    std::size_t head = 0, tail = 0;
    row[from] = 0;
    queue[tail++] = from;
    while (head < tail) {
      const std::size_t s = queue[head++];
      for (int a = 0; a < 4; ++a) {
        const std::size_t t = move(s, a);
        if (row[t] < 0) {
          row[t] = row[s] + 1;
          queue[tail++] = t;
        }
      }
    }
    diameter_ = std::max(diameter_, row[queue[tail - 1]]);  // the last state reached is the farthest
    if (const int g = goal_of_state_[from]; g >= 0) std::copy(row.begin(), row.end(), goal_dist_.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(g) * n));
  }
}

int GridDomain::state_at(Cell cell) const {
  if (cell.row < 0 || cell.col < 0 || cell.row >= map_.rows || cell.col >= map_.cols) return -1;
  return state_of_cell_[static_cast<std::size_t>(cell.row * map_.cols + cell.col)];
}

std::size_t GridDomain::nearest_state(Cell cell) const {
  std::size_t best = 0;
  int best_d = 1 << 30;
  for (std::size_t s = 0; s < cells_.size(); ++s) {
    const int d = std::abs(cells_[s].row - cell.row) + std::abs(cells_[s].col - cell.col);
    if (d < best_d) {
      best_d = d;
      best = s;
    }
  }
  return best;
}

std::vector<std::size_t> GridDomain::corner_starts() const {
  std::vector<std::size_t> out;
  for (Cell corner : {Cell{0, 0}, Cell{0, map_.cols - 1}, Cell{map_.rows - 1, 0}, Cell{map_.rows - 1, map_.cols - 1}}) {
    const std::size_t s = nearest_state(corner);
    if (std::find(out.begin(), out.end(), s) == out.end()) out.push_back(s);
  }
  return out;
}

}  // namespace ta
