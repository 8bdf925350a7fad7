#include "views.hpp"

#include <algorithm>
#include <cstring>

#include "rollouts.hpp"
#include "evf_algebra.hpp"
#include "exact_solver.hpp"
#include "map_catalog.hpp"
#include "map_tasks.hpp"

namespace ta::app {
namespace {

using render::CellGrid;
using render::Panel;
using render::Scale;
using render::Style;

const char* const kViewNames[] = {"map", "evf", "actions", "policy", "trajectories", "rewards", "table", "hasse", "experiments", "laws", "tour"};
const char* const kViewLabels[] = {"Map",   "EVF",          "Action values", "Value + policy", "Trajectories", "Rewards",
                                   "Boolean table", "Hasse diagram", "Experiments", "Laws", "Tour"};

// One grid panel with title and colour bar, clickable cells.
ViewFigure single_panel(const std::string& name, const std::string& title, Panel panel, const Scale& scale, const std::string& bar) {
  ViewFigure f;
  f.name = name;
  const int rows = panel.grid.rows, cols = panel.grid.cols;
  f.width = std::clamp(60 * cols + 130, 560, 1100);
  f.height = std::clamp(60 * rows + 70, 420, 900);
  f.draw = [=](ImDrawList* dl, const Style& st, ImVec2 size) { render::draw_panel_row(dl, st, size, title, {panel}, scale, bar); };
  f.grid = [=](const Style& st, ImVec2 size) { return render::panel_row_grid(st, size, 1, 0, rows, cols); };
  f.colors = scale;
  return f;
}

double clip_of(const Session& s) {
  return s.world()->family.spec().task_class == TaskClass::Dsp ? s.world()->family.spec().rbar_min : render::kNoValue;
}

// A per-state policy as the per-cell arrows the drawers take (-1 on walls).
std::vector<int> arrows_of(const GridDomain& d, const std::vector<int>& per_state) {
  std::vector<int> out(static_cast<std::size_t>(d.map().rows * d.map().cols), -1);
  for (std::size_t st = 0; st < d.state_count(); ++st) out[static_cast<std::size_t>(d.cell_of(st).row * d.map().cols + d.cell_of(st).col)] = per_state[st];
  return out;
}

ViewFigure needs_evfs(const std::string& name) { return message_figure(name, "No EVFs yet: train the base tasks (Base tasks panel)."); }

// The colours of a value view. While the EVFs are still being learned they keep one range, the
// values the task class allows (goal rewards down to the longest path's cost), so the heatmap
// does not re-colour itself at every snapshot; finished EVFs use their own range.
Scale value_scale(const Session& s, const std::vector<const CellGrid*>& grids, double clip = render::kNoValue) {
  const auto t = s.trained();
  if (!t || t->finished) return render::scale_of(grids, render::default_map_for(grids, clip), clip);
  const RewardSpec& sp = s.world()->family.spec();
  Scale sc = render::scale_of({}, render::ColorMap::Viridis, clip);
  sc.hi = sp.r_max();
  sc.lo = sp.task_class == TaskClass::Dsp ? sp.r_min() + sp.step_reward * static_cast<double>(s.world()->domain.diameter()) : std::min(0.0, sp.r_min());
  sc.map = sc.lo < 0 && sc.hi > 0 ? render::ColorMap::Diverging : render::ColorMap::Viridis;
  return sc;
}

}  // namespace

const char* view_name(View v) { return kViewNames[static_cast<int>(v)]; }
const char* view_label(View v) { return kViewLabels[static_cast<int>(v)]; }
std::optional<View> parse_view(const std::string& name) {
  for (View v : kViews)
    if (name == view_name(v)) return v;
  return std::nullopt;
}
std::string view_names() {
  std::string out;
  for (View v : kViews) out += std::string(out.empty() ? "" : ", ") + view_name(v);
  return out;
}

ViewFigure message_figure(const std::string& name, const std::string& text) {
  ViewFigure f;
  f.name = name;
  f.width = 800;
  f.height = 200;
  f.draw = [=](ImDrawList* dl, const Style& st, ImVec2 size) { render::draw_text(dl, st, {size.x / 2, size.y / 2 - st.size(10)}, st.title, render::kInk, text, 0.5f); };
  return f;
}

ViewFigure map_view(const Session& s) {
  const GridDomain& d = s.world()->domain;
  CellGrid g = render::empty_grid(d);
  // the goals of what is being edited or picked, else of the current expression
  std::optional<GoalSet> marked;
  std::string what;
  if (s.tool == EditTool::AssignGoals && s.assign_base < s.bases().sets.size()) {
    marked = s.bases().sets[s.assign_base];
    what = "goals of " + s.bases().names[s.assign_base];
  } else if (!s.picked().empty()) {
    marked = s.picked();
    what = "picked goals";
  } else {
    marked = s.composed_goals();
    what = "goals of " + s.composed_title();
  }
  for (std::size_t k = 0; k < d.goal_count(); ++k) {
    const Cell c = d.map().goals[k];
    g.value[static_cast<std::size_t>(c.row * g.cols + c.col)] = marked && marked->contains(k) ? 1.0 : 0.0;
  }
  Scale sc;
  sc.lo = 0;
  sc.hi = 1;
  sc.map = render::ColorMap::Viridis;
  ViewFigure f = single_panel("map", d.map().name + ": walls, goals, " + what, {d.map().name, g, {}}, sc, "desired");
  // a refused edit: its cell framed in red until the map is valid again
  if (const auto bad = s.map_problem().cell) {
    const auto draw = f.draw;
    const auto grid = f.grid;
    const Cell c = *bad;
    f.draw = [=](ImDrawList* dl, const Style& st, ImVec2 size) {
      draw(dl, st, size);
      const render::GridLayout gl = grid(st, size);
      const ImVec2 a = gl.cell_min(c.row, c.col);
      const float w = std::max(2.0f, gl.cell * 0.12f);
      dl->AddRect({a.x - w / 2, a.y - w / 2}, {a.x + gl.cell + w / 2, a.y + gl.cell + w / 2}, render::Rgba{230, 30, 30, 255}.packed(), 0.0f, 0, w);
    };
  }
  return f;
}

ViewFigure evf_view(const Session& s) {
  const Evf* evf = s.composed();
  if (!evf) return needs_evfs("evf");
  const GridDomain& d = s.world()->domain;
  const render::EvfGridData data = render::evf_grid(d, *evf);
  std::vector<const CellGrid*> grids;
  for (const auto& p : data.panels) grids.push_back(&p.values);
  const double clip = clip_of(s);
  const Scale scale = value_scale(s, grids, clip);
  const std::string title = "EVF of " + s.composed_title() + ": V̄(s, g) for each goal g";
  ViewFigure f;
  f.name = "evf";
  f.colors = scale;
  f.width = std::clamp(150 * data.panel_cols + 130, 700, 1600);
  f.height = std::clamp(150 * data.panel_rows + 60, 500, 1100);
  f.draw = [=](ImDrawList* dl, const Style& st, ImVec2 size) {
    render::draw_text(dl, st, {size.x / 2, st.size(6)}, st.title, render::kInk, title, 0.5f);
    render::draw_evf_grid(dl, st, {st.size(8), st.size(36)}, {size.x - st.size(110), size.y - st.size(8)}, data, scale);
    render::draw_colorbar(dl, st, {size.x - st.size(95), st.size(50)}, {size.x - st.size(8), size.y - st.size(20)}, scale, "V̄(s, g)");
  };
  return f;
}

ViewFigure actions_view(const Session& s) {
  const Evf* evf = s.composed();
  if (!evf) return needs_evfs("actions");
  const GridDomain& d = s.world()->domain;
  const render::ActionValueData data = render::action_values(d, *evf);
  CellGrid all = render::empty_grid(d);
  all.value = data.q;
  const Scale scale = value_scale(s, {&all});
  const std::string title = "Action values Q(s, a) = max_g Q̄(s, g, a) of " + s.composed_title();
  ViewFigure f;
  f.name = "actions";
  f.colors = scale;
  f.width = std::clamp(60 * data.cols + 130, 600, 1200);
  f.height = std::clamp(60 * data.rows + 60, 460, 1000);
  f.draw = [=](ImDrawList* dl, const Style& st, ImVec2 size) {
    render::draw_text(dl, st, {size.x / 2, st.size(8)}, st.title, render::kInk, title, 0.5f);
    const render::GridLayout g = render::layout_grid({st.size(12), st.size(44)}, {size.x - st.size(120), size.y - st.size(12)}, data.rows, data.cols);
    render::draw_action_values(dl, st, g, data, scale);
    render::draw_colorbar(dl, st, {size.x - st.size(100), st.size(44)}, {size.x - st.size(8), size.y - st.size(12)}, scale, "Q(s, a)");
  };
  const int rows = data.rows, cols = data.cols;
  f.grid = [=](const Style& st, ImVec2 size) { return render::layout_grid({st.size(12), st.size(44)}, {size.x - st.size(120), size.y - st.size(12)}, rows, cols); };
  return f;
}

ViewFigure policy_view(const Session& s) {
  const Evf* evf = s.composed();
  if (!evf) return needs_evfs("policy");
  const render::PolicyData p = render::policy_of(s.world()->domain, *evf);
  const Scale scale = value_scale(s, {&p.values});
  return single_panel("policy", "Value and greedy policy of " + s.composed_title(), {s.composed_title(), p.values, p.action}, scale, "value");
}

ViewFigure trajectories_view(const Session& s, const TrajectoryPlay& play, std::size_t* longest) {
  const Evf* evf = s.composed();
  if (!evf) return needs_evfs("trajectories");
  const GridDomain& d = s.world()->domain;
  const render::PolicyData p = render::policy_of(d, *evf);
  const Scale scale = value_scale(s, {&p.values});
  const auto goals = s.composed_goals();
  const Task task = boolean_task(goals ? *goals : GoalSet(d.goal_count()), s.world()->family.spec());
  const render::Rgba colors[] = {{220, 40, 60, 255}, {250, 140, 20, 255}, {30, 120, 220, 255}, {150, 60, 200, 255}};
  Panel panel{s.composed_title(), p.values, {}};
  const std::vector<int> policy = evf->greedy_policy();
  Rng rng(1);
  std::size_t most = 0;
  for (std::size_t i = 0; i < play.starts.size(); ++i) {
    const Trajectory t = rollout(s.world()->family, task, policy, play.starts[i], static_cast<int>(4 * d.state_count()), &rng);
    most = std::max(most, t.states.size());
    render::Path path{{}, t.terminated && play.shown >= t.states.size(), colors[i % 4]};
    for (std::size_t k = 0; k < t.states.size() && k < play.shown; ++k) path.cells.push_back(d.cell_of(t.states[k]));
    panel.paths.push_back(std::move(path));
  }
  if (longest) *longest = most;
  const std::string title = play.starts.empty() ? "Click cells to start greedy trajectories of " + s.composed_title()
                                                : "Greedy trajectories of " + s.composed_title();
  ViewFigure f = single_panel("trajectories", title, panel, scale, "value");
  return f;
}

ViewFigure rewards_view(const Session& s) {
  const auto goals = s.composed_goals();
  if (!goals) return message_figure("rewards", "No expression yet.");
  const CellGrid g = render::goal_rewards(s.world()->domain, boolean_task(*goals, s.world()->family.spec()));
  const Scale scale = render::scale_of({&g}, render::default_map_for({&g}));
  return single_panel("rewards", "Goal rewards of " + s.composed_title(), {s.composed_title(), g, {}}, scale, "goal reward");
}

namespace {

render::LatticeData lattice_for(const Session& s, bool* whole) {
  const GridDomain& d = s.world()->domain;
  *whole = s.lattice().log2_task_count() <= 4;
  const auto current = s.composed_goals();
  render::LatticeData data = *whole ? render::lattice_table(d, s.lattice(), s.world()->family.spec())
                                    : render::lattice_neighbourhood(d, s.lattice(), current ? *current : GoalSet(d.goal_count()), s.world()->family.spec());
  // frame the task the expression composes
  for (auto& n : data.nodes) {
    bool same = current.has_value();
    for (std::size_t g = 0; same && g < n.bits.size(); ++g) same = n.bits[g] == current->contains(g);
    n.highlighted = same;
  }
  return data;
}

}  // namespace

ViewFigure table_view(const Session& s) {
  bool whole = false;
  const render::LatticeData data = lattice_for(s, &whole);
  const std::string title = whole ? "Boolean table of " + s.world()->map().name + ": click a task to compose it"
                                  : "Boolean table: the base tasks and the tasks next to " + s.composed_title();
  // a lattice too large to list: say what is shown instead
  const std::string note = whole ? "" : "The " + std::to_string(s.lattice().k()) + " base tasks generate 2^" + std::to_string(s.lattice().log2_task_count()) +
                                            " tasks, too many to list: shown are the tasks one goal class away. Click one to compose it.";
  ViewFigure f;
  f.name = "table";
  f.width = std::clamp(static_cast<int>(render::boolean_table_min_width(data)) + 200, 520, 2400);
  f.height = std::clamp(static_cast<int>(data.nodes.size() + data.base_names.size()) * 26 + 140, 400, 1200);
  f.min_width = render::boolean_table_min_width(data) + 40;
  f.min_height = static_cast<float>(data.nodes.size() + data.base_names.size() + 3) * 16 + 90;
  const float top = note.empty() ? 44 : 66;
  f.draw = [=](ImDrawList* dl, const Style& st, ImVec2 size) {
    render::draw_text(dl, st, {size.x / 2, st.size(8)}, st.title, render::kInk, title, 0.5f);
    if (!note.empty()) render::draw_text(dl, st, {size.x / 2, st.size(32)}, st.text * 0.85f, render::kInk, note, 0.5f);
    render::draw_boolean_table(dl, st, {st.size(20), st.size(top)}, {size.x - st.size(20), size.y - st.size(12)}, data);
  };
  f.table_row = [=](const Style& st, ImVec2 size, float y) {
    return render::layout_boolean_table(st, {st.size(20), st.size(top)}, {size.x - st.size(20), size.y - st.size(12)}, data).task_at(y);
  };
  for (const auto& n : data.nodes) f.node_expressions.push_back(n.expression);
  return f;
}

ViewFigure hasse_view(const Session& s) {
  bool whole = false;
  const render::LatticeData data = lattice_for(s, &whole);
  std::vector<const CellGrid*> grids;
  for (const auto& n : data.nodes) grids.push_back(&n.thumbnail);
  const Scale scale = render::scale_of(grids, render::ColorMap::Viridis);
  const std::string title = whole ? "The lattice of tasks: click a task to compose it" : "Around " + s.composed_title() + " in the lattice: click a task to compose it";
  ViewFigure f;
  f.name = "hasse";
  f.width = 1300;
  f.height = 900;
  auto area = [](const Style& st, ImVec2 size) { return std::pair<ImVec2, ImVec2>{{st.size(12), st.size(40)}, {size.x - st.size(110), size.y - st.size(8)}}; };
  f.draw = [=](ImDrawList* dl, const Style& st, ImVec2 size) {
    render::draw_text(dl, st, {size.x / 2, st.size(8)}, st.title, render::kInk, title, 0.5f);
    const auto [lo, hi] = area(st, size);
    render::draw_hasse(dl, st, lo, hi, data, scale);
    render::draw_colorbar(dl, st, {size.x - st.size(95), st.size(60)}, {size.x - st.size(8), st.size(420)}, scale, "goal reward");
  };
  f.hasse = [=](const Style& st, ImVec2 size) {
    const auto [lo, hi] = area(st, size);
    return render::layout_hasse(st, lo, hi, data);
  };
  for (const auto& n : data.nodes) f.node_expressions.push_back(n.expression);
  return f;
}

ViewFigure laws_map_view(const Session& s, const LawReport& report, std::size_t law) {
  if (law >= report.laws.size()) return message_figure("laws", "No law selected.");
  const LawResult& l = report.laws[law];
  const CellGrid g = render::state_values(s.world()->domain, l.per_state);
  Scale scale = render::scale_of({&g}, render::ColorMap::YlOrRd);
  scale.lo = 0;
  if (scale.hi <= 1e-12) scale.hi = 1e-12;  // an all-zero map stays pale, not saturated
  return single_panel("laws", "Where it is violated: " + l.name, {"largest |error| per state", g, {}}, scale, "|error|");
}

ViewFigure experiment_view(const ExperimentSnapshot& e) {
  const render::PlotData plot = e.name == "samples" ? render::samples_plot(e.samples) : render::forty_goals_plot(e.forty);
  ViewFigure f;
  f.name = "experiments";
  f.width = 860;
  f.height = 520;
  f.draw = [=](ImDrawList* dl, const Style& st, ImVec2 size) { render::draw_plot(dl, st, {st.size(10), st.size(8)}, {size.x - st.size(10), size.y - st.size(4)}, plot); };
  return f;
}

std::string experiment_caption(const std::string& name) {
  if (name == "samples")
    return "Thesis Fig. 4.5: environment steps to learn each Four Rooms task to the exact values. An EVF costs more steps per task than a "
           "standard Q function (it learns a value for every goal), but only ceil(log2 |G|) + 1 tasks are ever learned: every other "
           "task is composed from them with no further steps.";
  if (name == "forty-goals")
    return "Thesis Fig. 5.18: steps until every task of the 40-goal map can be solved. Boolean composition learns 6 base tasks and "
           "Q̄_SUP and then has all 2^40 tasks; disjunction alone must learn one task per goal (40); stream and model-based learning "
           "share their experience across the tasks.";
  return "";
}

ViewFigure standard_vs_evf_view() {
  // Four Rooms, T ∧ L: min of the standard optimal Q functions vs the min of the EVFs
  const GridDomain d(load_shipped_map("four-rooms"));
  const TaskFamily f(d, RewardSpec::dsp(d.diameter()));
  const MapTasks named(d.map(), f.spec());
  const TaskExpr e = named.parse("T & L");
  Evf qt(d.state_count(), 1), ql(d.state_count(), 1);
  qt.q = solve_q(f, named.tasks[0]);
  ql.q = solve_q(f, named.tasks[1]);
  Evf standard(d.state_count(), 1);
  for (std::size_t i = 0; i < standard.q.size(); ++i) standard.q[i] = std::min(qt.q[i], ql.q[i]);
  const Evf et = solve_evf(f, named.tasks[0]), el = solve_evf(f, named.tasks[1]);
  const Evf sup = solve_evf(f, task_sup(d.goal_count(), f.spec())), inf = solve_evf(f, task_inf(d.goal_count(), f.spec()));
  const Evf composed = compose(e, {&et, &el}, sup, inf);
  const CellGrid vs = render::state_values(d, standard.values());
  const render::PolicyData pc = render::policy_of(d, composed);
  const Task task = named.task_of(e);
  const StartReturns se_std = returns_from_every_start(f, task, greedy_policy_of_q(standard.q), values_of_q(solve_q(f, task)));
  const StartReturns se_evf = returns_from_every_start(f, task, composed.greedy_policy(), values_of_q(solve_q(f, task)));
  const Scale scale = render::scale_of({&vs, &pc.values}, render::ColorMap::Viridis);
  const std::string a = "min(Q_T, Q_L): optimal from " + std::to_string(se_std.optimal_starts) + " of " + std::to_string(d.state_count()) + " starts";
  const std::string b = "min of the EVFs: optimal from " + std::to_string(se_evf.optimal_starts) + " of " + std::to_string(d.state_count()) + " starts";
  const Panel left{a, vs, arrows_of(d, greedy_policy_of_q(standard.q))}, right{b, pc.values, pc.action};
  ViewFigure fig;
  fig.name = "standard-vs-evf";
  fig.width = 1200;
  fig.height = 620;
  fig.draw = [=](ImDrawList* dl, const Style& st, ImVec2 size) {
    render::draw_panel_row(dl, st, size, "T ∧ L: standard value functions vs EVFs", {left, right}, scale, "value");
  };
  return fig;
}

}  // namespace ta::app
