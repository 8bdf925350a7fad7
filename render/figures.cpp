#include "figures.hpp"

#include "algebra.hpp"
#include "boolean_table.hpp"
#include "evf_algebra.hpp"
#include "exact_solver.hpp"
#include "map_catalog.hpp"
#include "map_tasks.hpp"

namespace ta::render {

void draw_panel_row(ImDrawList* dl, const Style& st, ImVec2 size, const std::string& title, const std::vector<Panel>& panels,
                    const Scale& scale, const std::string& bar_label) {
  const float pad = st.size(12), bar = st.size(90), head = st.size(st.title) * 1.6f, sub = st.size(st.text) * 1.5f;
  draw_text(dl, st, {size.x / 2, pad * 0.5f}, st.title, kInk, title, 0.5f);
  const auto n = static_cast<float>(panels.size());
  const float w = (size.x - 2 * pad - bar - pad * (n - 1)) / n;
  const float top = pad + head, bottom = size.y - pad;
  for (std::size_t i = 0; i < panels.size(); ++i) {
    const float x = pad + static_cast<float>(i) * (w + pad);
    draw_text(dl, st, {x + w / 2, top}, st.text, kInk, panels[i].title, 0.5f);
    const GridLayout g = layout_grid({x, top + sub}, {x + w, bottom}, panels[i].grid.rows, panels[i].grid.cols);
    draw_grid(dl, st, g, panels[i].grid, scale);
    if (!panels[i].arrows.empty()) draw_policy(dl, st, g, panels[i].arrows);
  }
  draw_colorbar(dl, st, {size.x - bar, top + sub}, {size.x - pad, bottom}, scale, bar_label);
}

namespace {

// Four Rooms with T and L, exact EVFs of one class, and the six compositions of Figs. 5.8/5.9.
struct FourRooms {
  GridDomain domain;
  TaskFamily family;
  MapTasks named;
  Evf sup, inf;
  explicit FourRooms(TaskClass c)
      : domain(load_shipped_map("four-rooms")), family(domain, RewardSpec::for_class(c, domain.diameter())),
        named(domain.map(), family.spec()), sup(solve_evf(family, task_sup(4, family.spec()))), inf(solve_evf(family, task_inf(4, family.spec()))) {}
  Evf evf_of(const std::string& expr) const {
    const TaskExpr e = named.parse(expr);
    std::vector<Evf> bases;
    for (const auto& t : named.tasks) bases.push_back(solve_evf(family, t));
    std::vector<const Evf*> ptrs;
    for (const auto& b : bases) ptrs.push_back(&b);
    return compose(e, ptrs, sup, inf);
  }
};

const std::vector<std::pair<std::string, std::string>> kSix = {
    {"L", "L"}, {"T", "T"}, {"L | T", "L ∨ T"}, {"L & T", "L ∧ T"}, {"!L", "¬L"}, {"L ^ T", "L ⊻ T"}};

Figure layout_figure() {
  const GridDomain d(load_shipped_map("four-rooms"));
  CellGrid g = empty_grid(d);
  return {"four-rooms-layout", "The Four Rooms domain: walls, the four goals a-d and the hallways (thesis Fig. 3.4).", 520, 560,
          [g](ImDrawList* dl, const Style& st, ImVec2 size) {
            draw_text(dl, st, {size.x / 2, st.size(8)}, st.title, kInk, "Four Rooms", 0.5f);
            const GridLayout l = layout_grid({st.size(16), st.size(40)}, {size.x - st.size(16), size.y - st.size(16)}, g.rows, g.cols);
            Scale s;
            draw_grid(dl, st, l, g, s);
          }};
}

Figure rewards_boolean() {
  const FourRooms fr(TaskClass::Dsp);
  std::vector<Panel> panels;
  for (const auto& [expr, title] : kSix) panels.push_back({title, goal_rewards(fr.domain, fr.named.task_of(fr.named.parse(expr))), {}});
  std::vector<const CellGrid*> grids;
  for (const auto& p : panels) grids.push_back(&p.grid);
  const Scale scale = scale_of(grids, ColorMap::Viridis);
  return {"rewards-boolean", "Goal rewards of the base tasks L and T and of L ∨ T, L ∧ T, ¬L and L ⊻ T in Four Rooms (thesis Fig. 3.5).",
          1400, 330, [=](ImDrawList* dl, const Style& st, ImVec2 size) {
            draw_panel_row(dl, st, size, "Boolean task algebra: rewards at the goals (DSP)", panels, scale, "goal reward");
          }};
}

Figure rewards_dense() {
  const GridDomain d(load_shipped_map("xy-plane"));
  const RewardSpec spec = RewardSpec::dsp(d.diameter());
  const MapTasks named(d.map(), spec);
  const std::vector<std::pair<std::string, std::string>> six = {
      {"Left_dense", "L"}, {"Down_dense", "D"}, {"Left_dense | Down_dense", "L ∨ D"}, {"Left_dense & Down_dense", "L ∧ D"},
      {"!Left_dense", "¬L"}, {"(Left_dense & !Left_dense) & (Down_dense & !Down_dense)", "(L ∧ ¬L) ∧ (D ∧ ¬D)"}};
  std::vector<Panel> panels;
  for (const auto& [expr, title] : six) panels.push_back({title, goal_rewards(d, named.task_of(named.parse(expr))), {}});
  std::vector<const CellGrid*> grids;
  for (const auto& p : panels) grids.push_back(&p.grid);
  const Scale scale = scale_of(grids, ColorMap::Viridis);
  return {"rewards-dense", "Dense goal rewards on the xy-plane: left, down, their join and meet, ¬left and the contradiction that is not the bottom task (thesis Figs. 3.1-3.2).",
          1400, 330, [=](ImDrawList* dl, const Style& st, ImVec2 size) {
            draw_panel_row(dl, st, size, "De Morgan task algebra: dense rewards on the xy-plane", panels, scale, "goal reward");
          }};
}

Figure evf_figure(TaskClass c) {
  const FourRooms fr(c);
  const Evf evf = fr.evf_of("L");
  const EvfGridData data = evf_grid(fr.domain, evf);
  std::vector<const CellGrid*> grids;
  for (const auto& p : data.panels) grids.push_back(&p.values);
  const double clip = c == TaskClass::Dsp ? fr.family.spec().rbar_min : kNoValue;
  const Scale scale = scale_of(grids, ColorMap::Viridis, clip);
  const std::string cls = class_name(c);
  return {std::string("evf-") + cls,
          "The EVF of L (" + std::string(c == TaskClass::Dsp ? "shortest path" : "discounted") +
              "): one value map V̄(s, g) per goal g, drawn where g is; the white square is the panel's goal (thesis Figs. 4.3a, 4.4a).",
          760, 700, [=](ImDrawList* dl, const Style& st, ImVec2 size) {
            draw_text(dl, st, {size.x / 2, st.size(8)}, st.title, kInk, "EVF of L per goal (" + cls + ")", 0.5f);
            draw_evf_grid(dl, st, {st.size(12), st.size(44)}, {size.x - st.size(120), size.y - st.size(12)}, data, scale);
            draw_colorbar(dl, st, {size.x - st.size(100), st.size(44)}, {size.x - st.size(8), size.y - st.size(12)}, scale, "value");
          }};
}

Figure compose_figure(TaskClass c) {
  const FourRooms fr(c);
  std::vector<Panel> panels;
  for (const auto& [expr, title] : kSix) {
    const PolicyData p = policy_of(fr.domain, fr.evf_of(expr));
    panels.push_back({title, p.values, p.action});
  }
  std::vector<const CellGrid*> grids;
  for (const auto& p : panels) grids.push_back(&p.grid);
  const Scale scale = scale_of(grids, ColorMap::Viridis);
  const std::string cls = class_name(c);
  return {"compose-" + cls,
          "Zero-shot composition of the EVFs of L and T (" + cls + "): values max_g V̄ and greedy actions of L, T, L ∨ T, L ∧ T, ¬L, L ⊻ T (thesis Figs. " +
              (c == TaskClass::Dsp ? "5.8" : "5.9") + ").",
          1400, 330, [=](ImDrawList* dl, const Style& st, ImVec2 size) {
            draw_panel_row(dl, st, size, "Composed EVFs and their policies (" + cls + ")", panels, scale, "value");
          }};
}

Figure policy_figure() {
  const FourRooms fr(TaskClass::Dsp);
  const PolicyData p = policy_of(fr.domain, fr.evf_of("L ^ T"));
  const Scale scale = scale_of({&p.values}, ColorMap::Viridis);
  std::vector<Panel> panels{{"L ⊻ T", p.values, p.action}};
  return {"policy", "Value and greedy policy of L ⊻ T composed from the EVFs of L and T (arrows; a dot for STAY) (thesis Fig. 4.3c).", 640, 600,
          [=](ImDrawList* dl, const Style& st, ImVec2 size) {
            draw_panel_row(dl, st, size, "Value and policy of L ⊻ T (DSP)", panels, scale, "value");
          }};
}

}  // namespace

std::vector<Figure> canonical_figures() {
  return {layout_figure(), rewards_boolean(), rewards_dense(), evf_figure(TaskClass::Dsp), evf_figure(TaskClass::Discounted),
          policy_figure(), compose_figure(TaskClass::Dsp), compose_figure(TaskClass::Discounted)};
}

}  // namespace ta::render
