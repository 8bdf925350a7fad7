// Task and reward figures: the Four Rooms layout, Boolean and dense goal rewards, average vs min.
#include "parts.hpp"
#include "experiments/scenarios.hpp"
#include "view_figures.hpp"

namespace ta::figures {

using render::CellGrid;
using render::Panel;
using render::Style;

namespace {

// A row of panels with their shared goal-reward scale.
render::Figure reward_row(const std::string& title, std::vector<Panel> panels, int w, int h) {
  std::vector<const CellGrid*> grids;
  for (const auto& p : panels) grids.push_back(&p.grid);
  const render::Scale scale = render::scale_of(grids, render::ColorMap::Viridis);
  render::Figure f;
  f.width = w;
  f.height = h;
  f.reflows = true;
  f.draw = [=](ImDrawList* dl, const Style& st, ImVec2 size) { render::draw_panel_row(dl, st, size, title, panels, scale, "goal reward"); };
  return f;
}

// Hallways: free cells between two walls on opposite sides, inside the outer wall.
std::vector<Cell> hallways_of(const GridMap& m) {
  std::vector<Cell> out;
  for (int r = 1; r + 1 < m.rows; ++r)
    for (int c = 1; c + 1 < m.cols; ++c)
      if (!m.is_wall(r, c) && ((m.is_wall(r - 1, c) && m.is_wall(r + 1, c)) || (m.is_wall(r, c - 1) && m.is_wall(r, c + 1)))) out.push_back({r, c});
  return out;
}

}  // namespace

render::Figure four_rooms_layout() {
  const Scenario fr("four-rooms", TaskClass::Dsp);
  const CellGrid g = render::empty_grid(fr.domain);
  const std::vector<Cell> hallways = hallways_of(fr.domain.map());
  render::Figure f;
  f.width = 520;
  f.height = 560;
  f.draw = [g, hallways](ImDrawList* dl, const Style& st, ImVec2 size) {
    render::draw_title(dl, st, size, "Four Rooms");
    const render::GridLayout l = render::layout_grid({st.size(16), st.size(40)}, {size.x - st.size(16), size.y - st.size(16)}, g.rows, g.cols);
    render::draw_grid(dl, st, l, g, render::Scale{});
    for (const Cell h : hallways) {
      const ImVec2 a = l.cell_min(h.row, h.col);
      dl->AddRectFilled({a.x + l.cell * 0.3f, a.y + l.cell * 0.3f}, {a.x + l.cell * 0.7f, a.y + l.cell * 0.7f}, render::Rgba{120, 150, 210, 255}.packed());
    }
  };
  return f;
}

namespace {

// The goal rewards of (expression, title) pairs on a shipped map, as one row sharing a scale.
render::Figure reward_row_of(const std::string& map, const std::string& title, const std::vector<std::pair<std::string, std::string>>& exprs) {
  const Scenario sc(map, TaskClass::Dsp);
  std::vector<Panel> panels;
  for (const auto& [expr, name] : exprs) panels.push_back({name, render::goal_rewards(sc.domain, sc.task_of(expr)), {}});
  return reward_row(title, panels, 1400, 330);
}

}  // namespace

render::Figure rewards_boolean() {
  return reward_row_of("four-rooms", "Boolean task algebra: rewards at the goals (DSP)",
                       {{"L", "L"}, {"T", "T"}, {"L | T", "L ∨ T"}, {"L & T", "L ∧ T"}, {"!L", "¬L"}, {"L ^ T", "L ⊻ T"}});
}

render::Figure rewards_dense() {
  return reward_row_of("xy-plane", "De Morgan task algebra: dense rewards on the xy-plane",
                       {{"Left_dense", "L"}, {"Down_dense", "D"}, {"Left_dense | Down_dense", "L ∨ D"}, {"Left_dense & Down_dense", "L ∧ D"},
                        {"!Left_dense", "¬L"}, {"(Left_dense & !Left_dense) & (Down_dense & !Down_dense)", "(L ∧ ¬L) ∧ (D ∧ ¬D)"}});
}

render::Figure rewards_dense_negations() {
  return reward_row_of("xy-plane", "De Morgan task algebra: negations and their compositions, dense rewards on the xy-plane",
                       {{"!Left_dense", "¬L (right)"}, {"!Down_dense", "¬D (top)"}, {"!(Left_dense | Down_dense)", "¬(L ∨ D)"}, {"Left_dense ^ Down_dense", "L ⊻ D"},
                        {"Left_dense | Right_dense | Down_dense | Top_dense", "L ∨ R ∨ D ∨ T"},
                        {"Left_dense & Right_dense & Down_dense & Top_dense", "L ∧ R ∧ D ∧ T"}});
}

render::Figure rewards_boolean_xy() {
  return reward_row_of("xy-plane", "Boolean task algebra: rewards at the goals on the xy-plane (DSP)",
                       {{"Left", "L"}, {"Down", "D"}, {"Left | Down", "L ∨ D"}, {"Left & Down", "L ∧ D"}, {"!Left", "¬L"},
                        {"(Left & !Left) & (Down & !Down)", "(L ∧ ¬L) ∧ (D ∧ ¬D)"}});
}

render::Figure avg_vs_min() {
  const Scenario xy("xy-plane", TaskClass::Dsp);
  auto r = [&](const char* n) { return xy.task_of(n).goal_reward; };
  const auto L = r("Left_dense"), D = r("Down_dense"), T = r("Top_dense"), R = r("Right_dense");
  auto zip = [](const std::vector<double>& a, const std::vector<double>& b, bool avg) {
    std::vector<double> out(a.size());
    for (std::size_t i = 0; i < a.size(); ++i) out[i] = avg ? 0.5 * (a[i] + b[i]) : std::min(a[i], b[i]);
    return out;
  };
  auto grid = [&](const std::vector<double>& g) { return render::goal_rewards(xy.domain, Task{g}); };
  const auto avgLD = zip(L, D, true), avgTR = zip(T, R, true), minLD = zip(L, D, false), minTR = zip(T, R, false);
  const std::vector<Panel> top{{"½(L + D)", grid(avgLD), {}}, {"½(T + R)", grid(avgTR), {}}, {"½(½(L + D) + ½(T + R))", grid(zip(avgLD, avgTR, true)), {}}};
  const std::vector<Panel> bottom{{"min(L, D)", grid(minLD), {}}, {"min(T, R)", grid(minTR), {}}, {"min(min(L, D), min(T, R))", grid(zip(minLD, minTR, false)), {}}};
  std::vector<const CellGrid*> grids;
  for (const auto* row : {&top, &bottom})
    for (const auto& p : *row) grids.push_back(&p.grid);
  const render::Scale scale = render::scale_of(grids, render::ColorMap::Viridis);
  render::Figure f;
  f.width = 900;
  f.height = 640;
  f.draw = [=](ImDrawList* dl, const Style& st, ImVec2 size) {
    render::draw_panel_row(dl, st, {size.x, size.y / 2}, "Average of rewards", top, scale, "goal reward");
    render::draw_panel_row(dl, st, {size.x, size.y / 2}, "Minimum of rewards (conjunction)", bottom, scale, "goal reward", {0, size.y / 2});
  };
  return f;
}

}  // namespace ta::figures
