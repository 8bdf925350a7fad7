#include "figure_data.hpp"

#include <algorithm>
#include <map>

namespace ta::render {

Rgba Scale::color(double v) const {
  if (std::isnan(v)) return kUnreachable;
  if (clipped(v)) return kClipped;
  return sample(map, hi > lo ? (v - lo) / (hi - lo) : 0.5);
}

CellGrid empty_grid(const GridDomain& d) {
  const GridMap& m = d.map();
  CellGrid g{m.rows, m.cols, std::vector<double>(static_cast<std::size_t>(m.rows * m.cols), kNoValue),
             std::vector<CellKind>(static_cast<std::size_t>(m.rows * m.cols), CellKind::Free),
             std::vector<char>(static_cast<std::size_t>(m.rows * m.cols), 0)};
  for (int r = 0; r < m.rows; ++r)
    for (int c = 0; c < m.cols; ++c)
      if (m.is_wall(r, c)) g.kind[static_cast<std::size_t>(r * m.cols + c)] = CellKind::Wall;
  for (std::size_t i = 0; i < m.goals.size(); ++i) {
    const auto at = static_cast<std::size_t>(m.goals[i].row * m.cols + m.goals[i].col);
    g.kind[at] = CellKind::Goal;
    g.label[at] = m.goal_letters[i];
  }
  return g;
}

CellGrid state_values(const GridDomain& d, const std::vector<double>& per_state) {
  CellGrid g = empty_grid(d);
  for (std::size_t s = 0; s < d.state_count(); ++s) {
    const Cell c = d.cell_of(s);
    g.value[static_cast<std::size_t>(c.row * g.cols + c.col)] = per_state[s];
  }
  return g;
}

CellGrid goal_rewards(const GridDomain& d, const Task& task) {
  CellGrid g = empty_grid(d);
  for (std::size_t i = 0; i < d.goal_count(); ++i) {
    const Cell c = d.map().goals[i];
    g.value[static_cast<std::size_t>(c.row * g.cols + c.col)] = task.goal_reward[i];
  }
  return g;
}

Scale scale_of(const std::vector<const CellGrid*>& grids, ColorMap map, double clip) {
  Scale s;
  s.map = map;
  s.has_clip = !std::isnan(clip);
  s.clip = s.has_clip ? clip : 0.0;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const CellGrid* g : grids)
    for (double v : g->value) {
      if (std::isnan(v) || s.clipped(v)) continue;
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  if (!std::isfinite(lo)) lo = hi = 0.0;
  s.lo = lo;
  s.hi = hi;
  return s;
}

EvfGridData evf_grid(const GridDomain& d, const Evf& evf) {
  const GridMap& m = d.map();
  std::map<int, int> row_index, col_index;
  for (Cell g : m.goals) {
    row_index[g.row] = 0;
    col_index[g.col] = 0;
  }
  int k = 0;
  for (auto& [r, i] : row_index) i = k++;
  k = 0;
  for (auto& [c, i] : col_index) i = k++;
  EvfGridData out{static_cast<int>(row_index.size()), static_cast<int>(col_index.size()), {}};
  const auto v = evf.goal_values();
  for (std::size_t g = 0; g < d.goal_count(); ++g) {
    std::vector<double> per_state(d.state_count());
    for (std::size_t s = 0; s < d.state_count(); ++s) per_state[s] = v[s * d.goal_count() + g];
    out.panels.push_back({row_index[m.goals[g].row], col_index[m.goals[g].col], m.goal_label(g), m.goals[g], state_values(d, per_state)});
  }
  return out;
}

PolicyData policy_of(const GridDomain& d, const Evf& evf) {
  PolicyData p{state_values(d, evf.values()), {}};
  p.action.assign(static_cast<std::size_t>(p.values.rows * p.values.cols), -1);
  const auto pi = evf.greedy_policy();
  for (std::size_t s = 0; s < d.state_count(); ++s) {
    const Cell c = d.cell_of(s);
    p.action[static_cast<std::size_t>(c.row * p.values.cols + c.col)] = pi[s];
  }
  return p;
}

}  // namespace ta::render

namespace ta::render {

ActionValueData action_values(const GridDomain& d, const Evf& evf) {
  const GridMap& m = d.map();
  ActionValueData out{m.rows, m.cols, std::vector<double>(static_cast<std::size_t>(m.rows * m.cols) * kActions, kNoValue), empty_grid(d).kind};
  const auto q = evf.max_over_goals();
  for (std::size_t s = 0; s < d.state_count(); ++s) {
    const Cell c = d.cell_of(s);
    for (std::size_t a = 0; a < kActions; ++a) out.q[static_cast<std::size_t>(c.row * m.cols + c.col) * kActions + a] = q[s * kActions + a];
  }
  return out;
}

}  // namespace ta::render
