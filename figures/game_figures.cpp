// The object game's figures from the shipped networks (thesis Figs. 1.1, 4.6, 4.7, 5.12-5.15,
// 5.19, 5.20), each beside the exact oracle under the networks' own rewards: no training here.
#include <algorithm>
#include <cmath>

#include "draw_game.hpp"
#include "game/objects.hpp"
#include "game_task_grids.hpp"
#include "io/network_file.hpp"
#include "io/network_set_file.hpp"
#include "parts.hpp"
#include "view_figures.hpp"

namespace ta::figures {

using render::CellGrid;
using render::Style;

namespace {

dqn::NetworkSet shipped(game::Setting s) { return io::load_network_set(s, io::shipped_network_paths(s)); }

// The seeded random layout the relaxed figures show.
game::Layout relaxed_figure_layout() {
  Rng rng(3);
  return game::random_layout(rng);
}

// The setting with the rewards the networks' values are in (the numbers drawn depend on them).
std::string setting_title(const dqn::NetworkSet& set) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%s; values at γ %g, wrong-goal reward %g", game::setting_name(set.setting()), set.value_spec().gamma, set.value_spec().rbar_min);
  return buf;
}

const char* kObjectKey = "a purple-square  b purple-circle  c beige-square  d beige-circle  e blue-square  f blue-circle";

// One task's row: the composed networks' EVF per goal object, their value and policy, their
// greedy episodes, and the exact value (the thesis's panels a-c of Figs. 5.12-5.15).
struct TaskRow {
  std::string title;
  render::EvfGridData goals;  // the networks' V̄(s, g) for each of the six objects, 2 x 3
  std::vector<render::Panel> panels;
};

// The networks' per-goal panels of a task's EVF view (its first row, less the max over goals), 2 x 3.
render::EvfGridData per_goal_panels(const render::EvfGridData& evf) {
  render::EvfGridData out;
  out.legend = false;
  out.panel_rows = 2;
  out.panel_cols = 3;
  for (const render::GoalPanel& p : evf.panels)
    if (p.panel_row == 0 && p.goal.row >= 0) {
      render::GoalPanel q = p;
      const int i = static_cast<int>(out.panels.size());
      q.panel_row = i / 3;
      q.panel_col = i % 3;
      out.panels.push_back(std::move(q));
    }
  return out;
}

TaskRow task_row(dqn::NetworkSet& set, const std::string& task, const game::Layout& relaxed_layout) {
  const TaskExpr expr = set.parse(task);
  GameTaskGrids v = game_task_grids(set, expr, relaxed_layout);
  const std::vector<Cell> starts = set.setting() == game::Setting::Relaxed ? std::vector<Cell>{relaxed_layout.player} : [&] {
    std::vector<Cell> cells;
    for (std::size_t s : v.board.corner_starts()) cells.push_back(v.board.cell_of(s));
    return cells;
  }();
  const std::vector<render::Path> paths = game_paths(set, expr, relaxed_layout, starts);
  // titled as the thesis writes it (∨ ∧ ¬ ⊻), whatever was typed
  return {print_expr(expr, game::predicate_names(), Notation::Unicode), per_goal_panels(v.evf), {{"networks: value, GPI policy", v.learned, v.learned_arrows},
                 {starts.size() > 1 ? "networks: greedy episodes" : "networks: greedy episode", v.learned, {}, paths},
                 {"exact value (same rewards)", v.exact, v.exact_arrows}}};
}

// Rows of tasks sharing one scale (thesis Figs. 5.12-5.15, 5.19, 5.20).
render::Figure task_rows(const std::string& title, const std::vector<TaskRow>& rows) {
  std::vector<const CellGrid*> grids;
  for (const auto& r : rows)
    for (const auto& p : r.panels) grids.push_back(&p.grid);
  const render::Scale scale = render::scale_of(grids, render::ColorMap::Viridis);
  std::vector<const CellGrid*> goal_grids;
  for (const auto& r : rows)
    for (const auto& p : r.goals.panels) goal_grids.push_back(&p.values);
  const render::Scale goal_scale = render::value_scale(goal_grids, render::ColorMap::Viridis);
  render::Figure f;
  f.width = 1900;
  f.height = 80 + 400 * static_cast<int>(rows.size());
  f.draw = [=](ImDrawList* dl, const Style& st, ImVec2 size) {
    render::draw_title(dl, st, size, title);
    render::draw_text(dl, st, {size.x / 2, st.size(30)}, st.text * 0.85f, render::kInk, kObjectKey, 0.5f);
    const float top = st.size(50), h = (size.y - top) / static_cast<float>(rows.size());
    // left: the per-goal panels with their colour bar; right: the row of values and episodes
    const float left = std::floor(size.x * 0.32f), bar = st.size(95);
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const float y = top + h * static_cast<float>(i), head = st.size(st.title) * 1.6f + st.size(st.text) * 1.5f + st.size(12);
      render::draw_text(dl, st, {(left - bar) / 2, y + head - st.size(st.text) * 1.5f}, st.text, render::kInk, "networks: V̄(s, g) per goal object", 0.5f);
      render::draw_evf_grid(dl, st, {st.size(12), y + head}, {left - bar, y + h - st.size(12)}, rows[i].goals, goal_scale);
      render::draw_colorbar(dl, st, {left - bar + st.size(8), y + head}, {left - st.size(8), y + h - st.size(12)}, goal_scale, "V̄(s, g)");
      render::draw_panel_row(dl, st, {size.x - left, h}, rows[i].title, rows[i].panels, scale, "value", {left, y});
    }
  };
  return f;
}

}  // namespace

render::Figure game_board() {
  const game::FrameCache frames(84);
  const game::Frame board = frames.board(game::fixed_layout().player);
  std::vector<game::Frame> goals;
  for (std::size_t o = 0; o < game::kObjects; ++o) goals.push_back(frames.goal(o));
  render::Figure f;
  f.width = 1100;
  f.height = 560;
  f.draw = [=](ImDrawList* dl, const Style& st, ImVec2 size) {
    render::draw_title(dl, st, size, "The object game at the thesis's 84 x 84 RGB (the shipped networks see it at 40 x 40) and its six goal images");
    const float px = std::floor(st.size(5.5f));
    render::draw_frame(dl, {st.size(20), st.size(50)}, px, board);
    const float gp = std::floor(st.size(2.0f)), x0 = st.size(20) + px * 84 + st.size(40);
    for (std::size_t o = 0; o < goals.size(); ++o) {
      const float x = x0 + static_cast<float>(o / 2) * (gp * 84 + st.size(16)), y = st.size(60) + static_cast<float>(o % 2) * (gp * 84 + st.size(40));
      render::draw_text(dl, st, {x + gp * 42, y - st.size(20)}, st.text * 0.85f, render::kInk, game::object_name(o), 0.5f);
      render::draw_frame(dl, {x, y}, gp, goals[o]);
    }
    render::draw_text(dl, st, {x0, st.size(60) + 2 * (gp * 84 + st.size(40)) + st.size(4)}, st.text * 0.85f, render::kInk,
                      "a goal image is also the terminal observation after collecting that object");
  };
  return f;
}

render::Figure game_evf(game::Setting s) {
  dqn::NetworkSet set = shipped(s);
  const GameTaskGrids v = game_task_grids(set, set.parse("Blue"), relaxed_figure_layout());
  const render::Scale scale = render::value_scale(render::grids_of(v.evf), render::ColorMap::Viridis);
  return render::evf_set_figure("", "The Blue network's values V̄(s, g) over the board (" + setting_title(set) + "): top the network, bottom the exact EVF under its rewards",
                                {{"", v.evf}}, scale, 1, 1500, 560);
}

render::Figure game_tasks(game::Setting s, const std::vector<std::string>& tasks, const std::string& what) {
  dqn::NetworkSet set = shipped(s);
  std::vector<TaskRow> rows;
  const game::Layout layout = relaxed_figure_layout();
  for (const auto& t : tasks) rows.push_back(task_row(set, t, layout));
  return task_rows(what + " (" + setting_title(set) + ")", rows);
}

render::Figure game_returns() {
  dqn::NetworkSet dsp = shipped(game::Setting::Dsp), discounted = shipped(game::Setting::Discounted);
  const std::vector<RangedBoxPlot> plots{game_return_gaps(dsp), game_return_gaps(discounted)};
  render::Figure f;
  f.width = 2000;
  f.height = 900;
  f.draw = [=](ImDrawList* dl, const Style& st, ImVec2 size) {
    const float h = (size.y - st.size(30)) / 2;
    for (std::size_t i = 0; i < plots.size(); ++i)
      render::draw_boxplot(dl, st, {st.size(8), st.size(6) + h * static_cast<float>(i)}, {size.x - st.size(8), h * static_cast<float>(i + 1)}, plots[i].plot, 0.0, plots[i].top);
    render::draw_text(dl, st, {st.size(8), size.y - st.size(22)}, st.text * 0.85f, render::kInk,
                      "each task labelled by the objects it desires, in the order purple-square, purple-circle, beige-square, beige-circle, blue-square, blue-circle; box: quartiles, whiskers: the smallest and largest gap");
  };
  return f;
}

render::Figure game_learning() {
  const game::Setting settings[] = {game::Setting::Dsp, game::Setting::Discounted, game::Setting::Relaxed};
  std::vector<render::PlotData> plots;
  for (const game::Setting s : settings) {
    render::PlotData p{std::string("Shipped networks while training (") + game::setting_name(s) + ")", "environment steps",
                       s == game::Setting::Relaxed ? "success rate (200 layouts)" : "optimal fraction of the 58 starts", false, {}};
    const std::vector<std::string> paths = io::shipped_network_paths(s);
    for (std::size_t i = 0; i < paths.size(); ++i) {
      const io::SavedNetwork n = io::load_network(paths[i]);
      render::Series series{n.meta.task == "1" ? "SUP" : n.meta.task, {0}, {0}, {}, render::path_color(i)};
      for (const auto& [steps, fraction] : n.meta.log) {
        series.x.push_back(static_cast<double>(steps));
        series.y.push_back(fraction);
      }
      series.x.erase(series.x.begin());  // no point at step 0: the log starts at its first report
      series.y.erase(series.y.begin());
      p.series.push_back(std::move(series));
    }
    plots.push_back(std::move(p));
  }
  render::Figure f;
  f.width = 1500;
  f.height = 480;
  f.draw = [=](ImDrawList* dl, const Style& st, ImVec2 size) {
    const float w = size.x / static_cast<float>(plots.size());
    for (std::size_t i = 0; i < plots.size(); ++i)
      render::draw_plot(dl, st, {w * static_cast<float>(i) + st.size(10), st.size(8)}, {w * static_cast<float>(i + 1) - st.size(10), size.y - st.size(4)}, plots[i]);
  };
  return f;
}

}  // namespace ta::figures
