#include "figure_data.hpp"

#include <algorithm>
#include <map>
#include <stdexcept>

namespace ta::render {

Rgba Scale::color(double v) const {
  if (std::isnan(v)) return kUnreachable;
  if (clipped(v)) return kClipped;
  if (centred()) {
    const double m = std::max(-lo, hi);
    return sample(map, 0.5 + 0.5 * v / m);
  }
  return sample(map, hi > lo ? (v - lo) / (hi - lo) : 0.5);
}

ColorMap default_map_for(const std::vector<const CellGrid*>& grids, double clip) {
  const Scale s = scale_of(grids, ColorMap::Viridis, clip);
  return s.lo < 0 && s.hi > 0 ? ColorMap::Diverging : ColorMap::Viridis;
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
  // the colour bar marks clipped values only where some cell has one (a swatch that matches no
  // cell says nothing)
  bool any_clipped = false;
  for (const CellGrid* g : grids)
    for (double v : g->value) any_clipped = any_clipped || (!std::isnan(v) && s.clipped(v));
  s.has_clip = any_clipped;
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

EvfGridData evf_grid(const GridDomain& d, const Evf& evf, const std::vector<std::size_t>& goals) {
  const EvfGridData all = evf_grid(d, evf);
  EvfGridData out;
  const auto n = static_cast<int>(goals.size());
  out.panel_cols = std::max(1, static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n)))));
  out.panel_rows = std::max(1, (n + out.panel_cols - 1) / out.panel_cols);
  for (int i = 0; i < n; ++i) {
    GoalPanel p = all.panels[goals[static_cast<std::size_t>(i)]];
    p.panel_row = i / out.panel_cols;
    p.panel_col = i % out.panel_cols;
    out.panels.push_back(std::move(p));
  }
  return out;
}

std::vector<int> arrows_of(const GridDomain& d, const std::vector<int>& per_state) {
  std::vector<int> out(static_cast<std::size_t>(d.map().rows * d.map().cols), -1);
  for (std::size_t s = 0; s < d.state_count(); ++s) out[static_cast<std::size_t>(d.cell_of(s).row * d.map().cols + d.cell_of(s).col)] = per_state[s];
  return out;
}

PolicyData policy_of(const GridDomain& d, const Evf& evf) { return {state_values(d, evf.values()), arrows_of(d, evf.greedy_policy())}; }

}  // namespace ta::render

namespace ta::render {

std::vector<std::size_t> thesis_goal_order(std::size_t goals) {
  std::vector<std::size_t> order(goals);
  for (std::size_t i = 0; i < goals; ++i) order[i] = goals - 1 - i;
  return order;
}

namespace {

std::vector<bool> in_well_order(const GoalSet& s) {
  std::vector<bool> bits;
  for (std::size_t g : thesis_goal_order(s.universe())) bits.push_back(s.contains(g));
  return bits;
}

// The table's columns (goals in the well order) and its generators' rows.
LatticeData table_head(const GridDomain& d, const TaskLattice& lattice) {
  LatticeData data;
  for (std::size_t g : thesis_goal_order(d.goal_count())) data.goal_labels.push_back(d.map().goal_label(g));
  data.base_names = lattice.bases().names;
  for (const auto& s : lattice.bases().sets) data.base_bits.push_back(in_well_order(s));
  return data;
}

}  // namespace

LatticeData lattice_neighbourhood(const GridDomain& d, const TaskLattice& lattice, const GoalSet& centre, const RewardSpec& spec,
                                  std::size_t max_per_side) {
  const auto ex = lattice.express(centre);
  if (!ex.expressible) throw std::invalid_argument("the chosen task is not generated by these base tasks");
  LatticeData data = table_head(d, lattice);
  auto node = [&](const GoalSet& goals, int rank, const std::string& label) {
    LatticeNode n;
    n.goals = goals;
    if (const auto own = lattice.express(goals); own.expressible) n.composes = print_expr(own.expression->expr, lattice.bases().names, Notation::Unicode);
    n.bits = in_well_order(goals);
    n.rank = rank;
    n.expression = label;
    n.thumbnail = goal_rewards(d, boolean_task(goals, spec));
    return n;
  };
  data.nodes.push_back(node(centre, 1, print_expr(ex.expression->expr, lattice.bases().names, Notation::Unicode)));
  std::size_t lower = 0, upper = 0;
  for (const GoalSet& cls : lattice.class_goals()) {
    const bool inside = cls.subset_of(centre);
    std::size_t& count = inside ? lower : upper;
    if (count++ >= max_per_side) {
      ++(inside ? data.hidden_lower : data.hidden_upper);
      continue;
    }
    const GoalSet other = inside ? (centre & cls.complement()) : (centre | cls);
    // the goals added or dropped named by their class's minimal expression, not as a list of cells
    const auto named = lattice.express(cls);
    std::string label = inside ? "− " : "+ ";
    if (named.expressible) {
      label += print_expr(named.expression->expr, lattice.bases().names, Notation::Unicode);
    } else {
      for (auto g : cls.members()) label += d.map().goal_label(g) + " ";
      label.pop_back();
    }
    data.nodes.push_back(node(other, inside ? 0 : 2, label));
    const std::size_t i = data.nodes.size() - 1;
    data.edges.push_back(inside ? std::pair<std::size_t, std::size_t>{i, 0} : std::pair<std::size_t, std::size_t>{0, i});
  }
  return data;
}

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

LatticeData lattice_table(const GridDomain& d, const TaskLattice& lattice, const RewardSpec& spec,
                          const std::function<CellGrid(const GeneratedTask&)>& thumbnail, std::size_t max_log2) {
  LatticeData data = table_head(d, lattice);
  const auto tasks = lattice.enumerate(max_log2);
  // the table's rows in the thesis's order: by bit string, 0000 first (Fig. 3.6a)
  std::vector<std::size_t> row(tasks.size());
  for (std::size_t i = 0; i < row.size(); ++i) row[i] = i;
  std::vector<std::vector<bool>> bits;
  for (const auto& t : tasks) bits.push_back(in_well_order(t.goals));
  std::stable_sort(row.begin(), row.end(), [&](std::size_t a, std::size_t b) { return bits[a] < bits[b]; });
  std::vector<std::size_t> at(tasks.size());
  for (std::size_t r = 0; r < row.size(); ++r) {
    const auto& t = tasks[row[r]];
    at[row[r]] = r;
    LatticeNode node;
    node.goals = t.goals;
    node.bits = bits[row[r]];
    node.rank = static_cast<int>(t.goals.count());
    node.expression = print_expr(t.expression.expr, lattice.bases().names, Notation::Unicode);
    node.composes = node.expression;
    node.thumbnail = thumbnail ? thumbnail(t) : goal_rewards(d, boolean_task(t.goals, spec));
    data.nodes.push_back(std::move(node));
  }
  for (const auto& [lower, upper] : lattice.covers(tasks)) data.edges.emplace_back(at[lower], at[upper]);
  return data;
}

LatticeData poset_lattice(const Poset& p) {
  LatticeData out;
  for (std::size_t i = 0; i < p.size(); ++i) out.nodes.push_back({GoalSet(), {}, p.labels[i], "", {}, p.rank[i], false});
  out.edges = p.covers;
  return out;
}

}  // namespace ta::render
