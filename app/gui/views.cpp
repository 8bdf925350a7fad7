#include "views.hpp"

#include <algorithm>
#include <cstdio>
#include <cstring>

#include "experiment_plots.hpp"
#include "evf/rollouts.hpp"
#include "experiments/scenarios.hpp"

namespace ta::app {
namespace {

using render::CellGrid;
using render::Panel;
using render::Scale;
using render::Style;

const char* const kViewNames[] = {"map", "evf", "actions", "policy", "trajectories", "automaton", "rewards", "table", "hasse", "experiments", "laws", "tour"};
const char* const kViewLabels[] = {"Map",     "EVF",           "Action values", "Value + policy", "Trajectories", "Automaton",
                                   "Rewards", "Boolean table", "Hasse diagram", "Experiments",    "Laws",         "Tour"};

double clip_of(const MapContent& s) {
  return s.world()->family.spec().task_class == TaskClass::Dsp ? s.world()->family.spec().rbar_min : render::kNoValue;
}

// The composed EVF's views have none for a temporal formula, or none yet.
ViewFigure needs_evfs(const MapContent& s, const std::string& name) {
  if (s.expression().temporal()) return message_figure(name, "A temporal formula: the planner's episodes are in Trajectories,\nits automaton in Automaton.");
  return message_figure(name, "No EVFs yet: train the base tasks (Base tasks panel).");
}

// The colours of a value view. While the EVFs are still being learned they keep one range, the
// values the task class allows (goal rewards down to the longest path's cost), so the heatmap
// does not re-colour itself at every snapshot; finished EVFs use their own range (`own`).
Scale live_scale(const MapContent& s, const Scale& own) {
  const auto t = s.trained();
  if (!t || t->finished) return own;
  const RewardSpec& sp = s.world()->family.spec();
  Scale sc = own;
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

ViewFigure map_view(const MapContent& s, const MapEditing& editing) {
  const GridDomain& d = s.world()->domain;
  CellGrid g = render::empty_grid(d);
  // the goals of what is being edited or picked, else of the current expression
  std::optional<GoalSet> marked;
  std::string what;
  if (editing.tool == EditTool::AssignGoals && editing.base < s.bases().sets.size()) {
    marked = s.bases().sets[editing.base];
    what = "goals of " + s.bases().names[editing.base];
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
  ViewFigure f = render::panel_figure("map", d.map().name + ": walls, goals, " + what, {d.map().name, g, {}}, sc, "desired");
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

render::EvfGoalsShown evf_goals_shown(const MapContent& s) { return render::evf_goals_shown(s.world()->domain.goal_count(), s.picked(), s.composed_goals()); }

ViewFigure evf_view(const MapContent& s) {
  const Evf* evf = s.composed();
  if (!evf) return needs_evfs(s, "evf");
  return render::evf_view_figure(s.world()->domain, *evf, s.composed_title(), s.picked(), s.composed_goals(), [&](const render::EvfGridData& data) {
    return live_scale(s, render::value_scale(render::grids_of(data), std::nullopt, clip_of(s)));
  });
}

ViewFigure actions_view(const MapContent& s) {
  const Evf* evf = s.composed();
  if (!evf) return needs_evfs(s, "actions");
  const render::ActionValueData data = render::action_values(s.world()->domain, *evf);
  return render::actions_figure(data, s.composed_title(), live_scale(s, render::actions_scale(data)));
}

ViewFigure policy_view(const MapContent& s) {
  const Evf* evf = s.composed();
  if (!evf) return needs_evfs(s, "policy");
  const render::PolicyData p = render::policy_of(s.world()->domain, *evf);
  return render::policy_figure(p, s.composed_title(), live_scale(s, render::value_scale({&p.values})));
}

ViewFigure trajectories_view(const MapContent& s, std::size_t shown, std::size_t* longest, const TemporalSnapshot* temporal) {
  if (s.expression().temporal() && s.trained()) {
    if (!temporal) return message_figure("trajectories", "Judging the formula on the EVFs ...");
    if (!temporal->error.empty()) return message_figure("trajectories", temporal->error);
    const figures::TemporalScene at = figures::scene_at(temporal->view.scene, s.world()->domain, shown, longest);
    return figures::scene_figure("trajectories", temporal->view.title, at);
  }
  const Evf* evf = s.composed();
  if (!evf) return needs_evfs(s, "trajectories");
  const GridDomain& d = s.world()->domain;
  const render::PolicyData p = render::policy_of(d, *evf);
  const auto goals = s.composed_goals();
  const Task task = boolean_task(goals ? *goals : GoalSet(d.goal_count()), s.world()->family.spec());
  const std::vector<int> policy = evf->greedy_policy();
  Rng rng(1);  // the same slips at every redraw
  std::vector<render::Path> paths;
  std::size_t most = 0;
  for (std::size_t i = 0; i < s.starts().size(); ++i) {
    const Trajectory t = rollout(s.world()->family, task, policy, s.starts()[i], static_cast<int>(4 * d.state_count()), &rng);
    most = std::max(most, t.states.size() - 1);
    // shown steps from the start: shown + 1 states
    render::Path path{{}, t.terminated && shown + 1 >= t.states.size(), render::path_color(i)};
    for (std::size_t k = 0; k < t.states.size() && k <= shown; ++k) path.cells.push_back(d.cell_of(t.states[k]));
    paths.push_back(std::move(path));
  }
  if (longest) *longest = most;
  return render::trajectories_figure(p, std::move(paths), s.composed_title(), live_scale(s, render::value_scale({&p.values})));
}

ViewFigure automaton_view(const MapContent& s, const TemporalSnapshot* temporal) {
  const auto& automaton = s.expression().automaton;
  if (!automaton) {
    const std::string example = s.bases().names.size() >= 2 ? s.bases().names[0] + " then " + s.bases().names[1] : "eventually ... then ...";
    return message_figure("automaton", "The automaton of a temporal formula: type one in Compose,\ne.g. " + example + ", or never ... (next, eventually, always, until).");
  }
  if (temporal && temporal->error.empty()) return render::automaton_figure(temporal->view.scene.automaton, temporal->view.title);
  // before the worker's judgement: the automaton without its skills
  std::vector<std::string> goal_names;
  for (std::size_t g = 0; g < s.world()->map().goals.size(); ++g) goal_names.push_back(s.world()->map().goal_label(g));
  return render::automaton_figure(figures::automaton_data(*automaton, s.bases(), goal_names, {}), s.composed_title());
}

ViewFigure rewards_view(const MapContent& s) {
  const auto goals = s.composed_goals();
  if (!goals) return s.expression().temporal() ? needs_evfs(s, "rewards") : message_figure("rewards", "No expression yet.");
  const CellGrid g = render::goal_rewards(s.world()->domain, boolean_task(*goals, s.world()->family.spec()));
  return render::rewards_figure(g, s.composed_title(), render::value_scale({&g}));
}

namespace {

render::LatticeData lattice_for(const MapContent& s, bool* whole) {
  const GridDomain& d = s.world()->domain;
  *whole = s.lattice().log2_task_count() <= 4;
  const auto current = s.composed_goals();
  render::LatticeData data = *whole ? render::lattice_table(d, s.lattice(), s.world()->family.spec())
                                    : render::lattice_neighbourhood(d, s.lattice(), current ? *current : GoalSet(d.goal_count()), s.world()->family.spec());
  // frame the task the expression composes
  for (auto& n : data.nodes) n.highlighted = current && n.goals == *current;
  return data;
}

}  // namespace

ViewFigure table_view(const MapContent& s) {
  bool whole = false;
  const render::LatticeData data = lattice_for(s, &whole);
  const std::string title = whole ? "Boolean table of " + s.world()->map().name + ": click a task to compose it"
                                  : "Boolean table: the base tasks and the tasks next to " + s.composed_title();
  // a lattice too large to list: say what is shown instead
  const std::string note = whole ? "" : "The " + std::to_string(s.lattice().k()) + " base tasks generate 2^" + std::to_string(s.lattice().log2_task_count()) +
                                            " tasks, too many to list: shown are the tasks one goal class away. Click one to compose it.";
  return render::table_figure(data, title, note);
}

ViewFigure hasse_view(const MapContent& s) {
  bool whole = false;
  const render::LatticeData data = lattice_for(s, &whole);
  const std::string title = whole ? "The lattice of tasks: click a task to compose it" : "Around " + s.composed_title() + " in the lattice: click a task to compose it";
  return render::hasse_figure(data, title, render::scale_of(render::thumbnails(data), render::ColorMap::Viridis), "goal reward");
}

ViewFigure laws_map_view(const MapContent& s, const LawReport& report, std::size_t law) {
  if (law >= report.laws.size()) return message_figure("laws", "No law selected.");
  const LawResult& l = report.laws[law];
  if (l.holds()) {  // a round-off residue has no "where": the map is for real violations
    char line[64];
    std::snprintf(line, sizeof line, "%.2g", l.max_error);
    return message_figure("laws", "holds: " + l.name + "\n(largest error " + line + ", round-off)");
  }
  const CellGrid g = render::state_values(s.world()->domain, l.per_state);
  Scale scale = render::scale_of({&g}, render::ColorMap::YlOrRd);
  scale.lo = 0;
  if (scale.hi <= 1e-12) scale.hi = 1e-12;  // an all-zero map stays pale, not saturated
  return render::panel_figure("laws", "Where it is violated: " + l.name, {"largest |error| per state", g, {}}, scale, "|error|");
}

ViewFigure experiment_view(const ExperimentSnapshot& e) {
  return render::plot_figure("experiments", e.name == "samples" ? figures::samples_plot(e.samples) : figures::forty_goals_plot(e.forty), 860, 520);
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
  const SolvedScenario fr("four-rooms", TaskClass::Dsp);
  const StandardVsEvf r = standard_vs_evf(fr);
  const GridDomain& d = fr.domain;
  const CellGrid vs = render::state_values(d, r.standard.values());
  const render::PolicyData pc = render::policy_of(d, r.composed);
  const Scale scale = render::scale_of({&vs, &pc.values}, render::ColorMap::Viridis);
  const auto of = [&](std::size_t n) { return std::to_string(n) + " of " + std::to_string(d.state_count()) + " starts"; };
  // the starts from which acting on min(Q_T, Q_L) falls short of V*
  std::vector<Cell> short_of_optimal;
  for (std::size_t s = 0; s < d.state_count(); ++s)
    if (!is_optimal_return(r.standard_returns.returns[s], r.standard_returns.optimal[s])) short_of_optimal.push_back(d.cell_of(s));
  Panel left{"min(Q_T, Q_L): optimal from " + of(r.standard_returns.optimal_starts) + "; the " + std::to_string(short_of_optimal.size()) + " others framed in red",
             vs, render::arrows_of(d, r.standard_policy)};
  left.marked = short_of_optimal;
  const Panel right{"min of the EVFs: optimal from " + of(r.evf_returns.optimal_starts), pc.values, pc.action};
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
