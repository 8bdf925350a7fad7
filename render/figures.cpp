#include "figures.hpp"

#include "algebra.hpp"
#include "task_lattice.hpp"
#include "evf_algebra.hpp"
#include <memory>
#include <optional>

#include "exact_solver.hpp"
#include "experiments.hpp"
#include "map_catalog.hpp"
#include "map_tasks.hpp"

namespace ta::render {

namespace {

// A row of grid panels and its colour bar, centred together so the bar stays next to the grids.
struct RowGeometry {
  float x0 = 0, w = 0, pad = 0, bar = 0, top = 0, bottom = 0, sub = 0;
};
RowGeometry row_geometry(const Style& st, ImVec2 size, std::size_t panels, int rows, int cols, ImVec2 origin) {
  RowGeometry r;
  r.pad = st.size(12);
  r.bar = st.size(90);
  r.sub = st.size(st.text) * 1.5f;
  const float head = st.size(st.title) * 1.6f;
  const auto n = static_cast<float>(panels);
  const float room = (size.x - 2 * r.pad - r.bar - r.pad * (n - 1)) / n;
  r.top = origin.y + r.pad + head;
  r.bottom = origin.y + size.y - r.pad;
  const GridLayout g = layout_grid({0, r.top + r.sub}, {room, r.bottom}, rows, cols);
  r.w = std::max(1.0f, g.cell * static_cast<float>(cols));
  const float group = n * r.w + (n - 1) * r.pad + r.bar;
  r.x0 = origin.x + std::max(r.pad, std::floor((size.x - group) / 2));
  return r;
}

}  // namespace

GridLayout panel_row_grid(const Style& st, ImVec2 size, std::size_t panels, std::size_t i, int rows, int cols, ImVec2 origin) {
  const RowGeometry r = row_geometry(st, size, panels, rows, cols, origin);
  const float x = r.x0 + static_cast<float>(i) * (r.w + r.pad);
  return layout_grid({x, r.top + r.sub}, {x + r.w, r.bottom}, rows, cols);
}

void draw_panel_row(ImDrawList* dl, const Style& st, ImVec2 size, const std::string& title, const std::vector<Panel>& panels,
                    const Scale& scale, const std::string& bar_label, ImVec2 origin) {
  if (panels.empty()) return;
  const RowGeometry r = row_geometry(st, size, panels.size(), panels[0].grid.rows, panels[0].grid.cols, origin);
  draw_text(dl, st, {origin.x + size.x / 2, origin.y + r.pad * 0.5f}, st.title, kInk, title, 0.5f);
  for (std::size_t i = 0; i < panels.size(); ++i) {
    const GridLayout g = panel_row_grid(st, size, panels.size(), i, panels[i].grid.rows, panels[i].grid.cols, origin);
    draw_text(dl, st, {g.origin.x + static_cast<float>(g.cols) * g.cell / 2, r.top}, st.text, kInk, panels[i].title, 0.5f);
    draw_grid(dl, st, g, panels[i].grid, scale);
    if (!panels[i].arrows.empty()) draw_policy(dl, st, g, panels[i].arrows, panels[i].grid);
    for (const Path& p : panels[i].paths) draw_trajectory(dl, st, g, p.cells, p.color, p.stopped);
  }
  const float bar_x = r.x0 + static_cast<float>(panels.size()) * (r.w + r.pad);
  draw_colorbar(dl, st, {bar_x, r.top + r.sub}, {bar_x + r.bar - r.pad, r.bottom}, scale, bar_label);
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
  // hallways: free cells between two walls on opposite sides, inside the outer wall
  const GridMap& m = d.map();
  std::vector<Cell> hallways;
  for (int r = 1; r + 1 < m.rows; ++r)
    for (int c = 1; c + 1 < m.cols; ++c)
      if (!m.is_wall(r, c) && ((m.is_wall(r - 1, c) && m.is_wall(r + 1, c)) || (m.is_wall(r, c - 1) && m.is_wall(r, c + 1)))) hallways.push_back({r, c});
  return {"four-rooms-layout", "The Four Rooms domain: walls, the four goals a-d (green) and the four hallways (blue) (thesis Fig. 3.4).", 520, 560,
          [g, hallways](ImDrawList* dl, const Style& st, ImVec2 size) {
            draw_text(dl, st, {size.x / 2, st.size(8)}, st.title, kInk, "Four Rooms", 0.5f);
            const GridLayout l = layout_grid({st.size(16), st.size(40)}, {size.x - st.size(16), size.y - st.size(16)}, g.rows, g.cols);
            Scale s;
            draw_grid(dl, st, l, g, s);
            for (const Cell h : hallways) {
              const ImVec2 a = l.cell_min(h.row, h.col);
              dl->AddRectFilled({a.x + l.cell * 0.3f, a.y + l.cell * 0.3f}, {a.x + l.cell * 0.7f, a.y + l.cell * 0.7f}, Rgba{120, 150, 210, 255}.packed());
            }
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
  const Scale scale = scale_of(grids, default_map_for(grids, clip), clip);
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

Figure action_values_figure() {
  const FourRooms fr(TaskClass::Dsp);
  const ActionValueData data = action_values(fr.domain, fr.evf_of("L"));
  CellGrid all = empty_grid(fr.domain);
  all.value = data.q;  // the scale over every action value
  const Scale scale = scale_of({&all}, ColorMap::Viridis);
  return {"action-values", "Action values Q(s, a) = max_g Q̄(s, g, a) of L: four wedges per cell for UP RIGHT DOWN LEFT and a circle for STAY (thesis Fig. 4.3b).",
          700, 620, [=](ImDrawList* dl, const Style& st, ImVec2 size) {
            draw_text(dl, st, {size.x / 2, st.size(8)}, st.title, kInk, "Action values of L (DSP)", 0.5f);
            const GridLayout g = layout_grid({st.size(12), st.size(44)}, {size.x - st.size(120), size.y - st.size(12)}, data.rows, data.cols);
            draw_action_values(dl, st, g, data, scale);
            draw_colorbar(dl, st, {size.x - st.size(100), st.size(44)}, {size.x - st.size(8), size.y - st.size(12)}, scale, "Q(s, a)");
          }};
}

LatticeData lattice_data(const FourRooms& fr, bool evfs) {
  const TaskLattice lattice = map_generators(fr.domain.map()).lattice;
  std::function<CellGrid(const GeneratedTask&)> values;
  if (evfs)
    values = [&](const GeneratedTask& t) { return state_values(fr.domain, fr.evf_of(print_expr(t.expression.expr, lattice.bases().names)).values()); };
  return lattice_table(fr.domain, lattice, fr.family.spec(), values);
}

Figure hasse_neighbourhood_figure() {
  const GridDomain d(load_shipped_map("four-rooms-40"));
  const RewardSpec spec = RewardSpec::dsp(d.diameter());
  const TaskLattice lattice = map_generators(d.map()).lattice;
  const LatticeData data = lattice_neighbourhood(d, lattice, lattice.bases().sets[0], spec);
  std::vector<const CellGrid*> grids;
  for (const auto& n : data.nodes) grids.push_back(&n.thumbnail);
  const Scale scale = scale_of(grids, ColorMap::Viridis);
  return {"hasse-neighbourhood", "Beyond 5 goals the lattice is too large to draw (2^40 tasks here): the neighbourhood of the generator B0 of the 40-goal map, the tasks it covers (below) and those covering it (above).",
          1800, 620, [=](ImDrawList* dl, const Style& st, ImVec2 size) {
            draw_text(dl, st, {size.x / 2, st.size(8)}, st.title, kInk, "Around B0 in the lattice of the 40-goal map", 0.5f);
            draw_hasse(dl, st, {st.size(8), st.size(40)}, {size.x - st.size(8), size.y - st.size(8)}, data, scale);
          }};
}

Figure boolean_table_figure() {
  const FourRooms fr(TaskClass::Dsp);
  const LatticeData data = lattice_data(fr, false);
  return {"boolean-table", "The Boolean table: the goals' bits in the generators T and L, and the bits and minimal expression of all 16 tasks they generate (thesis Figs. 3.6a, 5.10a).",
          520, 640, [=](ImDrawList* dl, const Style& st, ImVec2 size) {
            draw_text(dl, st, {size.x / 2, st.size(8)}, st.title, kInk, "Boolean table of Four Rooms", 0.5f);
            draw_boolean_table(dl, st, {st.size(20), st.size(44)}, {size.x - st.size(20), size.y - st.size(12)}, data);
          }};
}

Figure hasse_figure(bool evfs) {
  const FourRooms fr(TaskClass::Dsp);
  const LatticeData data = lattice_data(fr, evfs);
  std::vector<const CellGrid*> grids;
  for (const auto& n : data.nodes) grids.push_back(&n.thumbnail);
  const Scale scale = scale_of(grids, ColorMap::Viridis);
  return {evfs ? "hasse-evfs" : "hasse-tasks",
          evfs ? "The Hasse diagram of the 16 composed EVFs: each node the value max_g V̄ of a task composed from L and T, with its goal bits and expression (thesis Figs. 5.10b, 5.11b)."
               : "The Hasse diagram of the Boolean task algebra: each node a task's goal rewards, its goal bits and its expression; edges are the cover relation (thesis Fig. 3.6b).",
          1300, 900, [=](ImDrawList* dl, const Style& st, ImVec2 size) {
            draw_text(dl, st, {size.x / 2, st.size(8)}, st.title, kInk, evfs ? "The lattice of composed EVFs (DSP)" : "The lattice of tasks (DSP goal rewards)", 0.5f);
            draw_hasse(dl, st, {st.size(12), st.size(40)}, {size.x - st.size(110), size.y - st.size(8)}, data, scale);
            draw_colorbar(dl, st, {size.x - st.size(95), st.size(60)}, {size.x - st.size(8), st.size(420)}, scale, evfs ? "value" : "goal reward");
          }};
}

Figure avg_vs_min_figure() {
  const GridDomain d(load_shipped_map("xy-plane"));
  const RewardSpec spec = RewardSpec::dsp(d.diameter());
  const MapTasks named(d.map(), spec);
  auto r = [&](const char* n) { return named.task_of(named.parse(n)).goal_reward; };
  const auto L = r("Left_dense"), D = r("Down_dense"), T = r("Top_dense"), R = r("Right_dense");
  auto zip = [](const std::vector<double>& a, const std::vector<double>& b, bool avg) {
    std::vector<double> out(a.size());
    for (std::size_t i = 0; i < a.size(); ++i) out[i] = avg ? 0.5 * (a[i] + b[i]) : std::min(a[i], b[i]);
    return out;
  };
  auto grid = [&](const std::vector<double>& g) { return goal_rewards(d, Task{g}); };
  const auto avgLD = zip(L, D, true), avgTR = zip(T, R, true), minLD = zip(L, D, false), minTR = zip(T, R, false);
  const std::vector<Panel> top{{"½(L + D)", grid(avgLD), {}}, {"½(T + R)", grid(avgTR), {}}, {"½(½(L + D) + ½(T + R))", grid(zip(avgLD, avgTR, true)), {}}};
  const std::vector<Panel> bottom{{"min(L, D)", grid(minLD), {}}, {"min(T, R)", grid(minTR), {}}, {"min(min(L, D), min(T, R))", grid(zip(minLD, minTR, false)), {}}};
  std::vector<const CellGrid*> grids;
  for (const auto& p : top) grids.push_back(&p.grid);
  for (const auto& p : bottom) grids.push_back(&p.grid);
  const Scale scale = scale_of(grids, ColorMap::Viridis);
  return {"avg-vs-min", "Averaging rewards is not conjunction: after three averages every goal is rewarded alike (top), while min keeps the meaning (bottom) (thesis Fig. 3.7).",
          900, 640, [=](ImDrawList* dl, const Style& st, ImVec2 size) {
            draw_panel_row(dl, st, {size.x, size.y / 2}, "Average of rewards", top, scale, "goal reward");
            draw_panel_row(dl, st, {size.x, size.y / 2}, "Minimum of rewards (conjunction)", bottom, scale, "goal reward", {0, size.y / 2});
          }};
}

Figure solvable_figure() {
  PlotData plot{"Tasks solvable without further learning (thesis Fig. 5.5a)", "tasks learned", "log10 tasks solvable", false, {}};
  Series b{"Boolean task algebra", {}, {}, {}, sample(ColorMap::Viridis, 0.15)}, d{"Disjunction only", {}, {}, {}, Rgba{230, 120, 30, 255}},
      n{"No transfer", {}, {}, {}, Rgba{120, 120, 120, 255}};
  for (std::size_t k = 1; k <= 10; ++k) {
    const TaskLattice lattice(std::size_t{1} << k, generators_from_well_order(std::size_t{1} << k));
    const double x = static_cast<double>(k);
    b.x.push_back(x);
    b.y.push_back(static_cast<double>(lattice.log2_task_count()) * std::log10(2.0));
    d.x.push_back(x);
    d.y.push_back(std::log10(std::pow(2.0, x) - 1.0));
    n.x.push_back(x);
    n.y.push_back(std::log10(x));
  }
  plot.series = {b, d, n};
  PlotData need{"Base tasks needed (thesis Fig. 5.5b)", "number of goals", "tasks to learn", false, {}};
  Series nb{"Boolean task algebra", {}, {}, {}, sample(ColorMap::Viridis, 0.15)}, nd{"Disjunction only", {}, {}, {}, Rgba{230, 120, 30, 255}};
  for (std::size_t g = 2; g <= 64; ++g) {
    nb.x.push_back(static_cast<double>(g));
    nb.y.push_back(TaskLattice(g, generators_from_well_order(g)).k());
    nd.x.push_back(static_cast<double>(g));
    nd.y.push_back(static_cast<double>(g));
  }
  need.series = {nb, nd};
  return {"solvable", "Tasks solvable after learning n base tasks, on a log scale (Boolean 2^(2^n), disjunction 2^n - 1, no transfer n), and base tasks needed for |G| goals (thesis Fig. 5.5).",
          1200, 460, [=](ImDrawList* dl, const Style& st, ImVec2 size) {
            draw_plot(dl, st, {st.size(10), st.size(8)}, {size.x / 2 - st.size(10), size.y - st.size(4)}, plot);
            draw_plot(dl, st, {size.x / 2 + st.size(10), st.size(8)}, {size.x - st.size(10), size.y - st.size(4)}, need);
          }};
}

Series cumulative_series(const std::string& name, const std::vector<std::vector<double>>& runs, Rgba color) {
  Series s{name, {}, {}, {}, color};
  const auto cum = cumulative(runs);
  for (std::size_t i = 0; i < cum.size(); ++i) {
    s.x.push_back(static_cast<double>(i + 1));
    s.y.push_back(cum[i].mean);
    s.band.push_back(cum[i].sd);
  }
  return s;
}

const Rgba kEvfColor = sample(ColorMap::Viridis, 0.15), kStandardColor{230, 120, 30, 255}, kModelColor{40, 150, 90, 255};

// Figures whose data need learning runs compute them on first draw, so listing or rendering
// other figures does not pay for them.
template <class T, class Make>
std::function<const T&()> lazily(Make make) {
  auto cache = std::make_shared<std::optional<T>>();
  return [cache, make]() -> const T& {
    if (!*cache) *cache = make();
    return **cache;
  };
}

}  // namespace

PlotData samples_plot(const SampleCounts& c) {
  PlotData plot{"Samples to learn all 16 Four Rooms tasks (thesis Fig. 4.5)", "tasks learned", "cumulative environment steps", false, {}};
  plot.series = {cumulative_series("extended Q-learning (EVFs)", c.eql, kEvfColor), cumulative_series("Q-learning (standard)", c.ql, kStandardColor),
                 cumulative_series("model-based EVFs", c.model, kModelColor)};
  return plot;
}

PlotData forty_goals_plot(const FortyGoalSamples& f) {
  PlotData plot{"Learning until every task of the 40-goal map is solvable (thesis Fig. 5.18)", "tables learned", "cumulative environment steps", false, {}};
  Series b = cumulative_series("Boolean: Q_SUP + 6 generators (eql), then nothing more to learn", f.boolean, kEvfColor);
  for (int x = 8; x <= 40 && !b.y.empty(); ++x) {  // every task is solvable after 7 tables: the curve stays flat
    b.x.push_back(x);
    b.y.push_back(b.y.back());
    b.band.push_back(b.band.back());
  }
  Series d = cumulative_series("Disjunction only: 40 single-goal tasks (ql)", f.disjunctive, kStandardColor);
  const MeanSd st_mean = mean_sd(f.stream), mo_mean = mean_sd(f.model);
  Series st{"the 7 Boolean tables from one stream", {7}, {st_mean.mean}, {st_mean.sd}, Rgba{120, 60, 160, 255}};
  Series mo{"the 7 Boolean tables, model-based", {7}, {mo_mean.mean}, {mo_mean.sd}, kModelColor};
  plot.series = {b, d, st, mo};
  return plot;
}

namespace {

Figure samples_figure() {
  const auto data = lazily<PlotData>([] { return samples_plot(sample_counts(10, 1)); });
  return {"samples", "Cumulative environment steps to learn the 16 Four Rooms tasks to 1e-5 of the exact tables, mean ± sd of 10 seeded runs: EVFs cost more per task than standard value functions, the model-based learner far less (thesis Fig. 4.5).",
          760, 520, [=](ImDrawList* dl, const Style& st, ImVec2 size) { draw_plot(dl, st, {st.size(10), st.size(8)}, {size.x - st.size(10), size.y - st.size(4)}, data()); }};
}

Figure forty_goals_figure() {
  const auto data = lazily<PlotData>([] { return forty_goals_plot(forty_goal_samples(3, 1)); });
  return {"forty-goals", "Cumulative steps, mean ± sd of 3 runs, until all 2^40 tasks of the 40-goal map are solvable: 7 Boolean tables against 40 disjunctive ones, and the same 7 tables from one stream or by the model-based learner (thesis Fig. 5.18).",
          860, 520, [=](ImDrawList* dl, const Style& s, ImVec2 size) { draw_plot(dl, s, {s.size(10), s.size(8)}, {size.x - s.size(10), size.y - s.size(4)}, data()); }};
}

Figure relaxed_figure() {
  struct Data {
    std::vector<BoxPlotData> plots;
    PlotData slip;
  };
  const auto data = lazily<Data>([] {
    const RelaxedResult res = relaxed_experiment(10000, 1);
    std::vector<BoxPlotData> plots;
    for (const auto& s : res.settings) {
      BoxPlotData p{s.name, "return", {}};
      for (const auto& t : s.tasks) {
        std::vector<std::string> names;
        const std::string label = print_expr(parse_expr_open(t.expr, names), names, Notation::Unicode);
        p.boxes.push_back({label, t.returns.q1, t.returns.median, t.returns.q3, t.returns.whisker_low, t.returns.whisker_high, t.returns.episodes,
                           t.returns.failures, t.has_optimum, t.optimal_mean_return});
      }
      plots.push_back(p);
    }
    PlotData slip{"Slip: composed vs optimal expected return", "slip probability", "mean return over starts and tasks", false, {}};
    Series c{"composed", {}, {}, {}, kEvfColor}, o{"optimal", {}, {}, {}, kModelColor};
    for (const auto& p : res.slip) {
      c.x.push_back(p.slip);
      c.y.push_back(p.composed_mean_return);
      o.x.push_back(p.slip);
      o.y.push_back(p.optimal_mean_return);
    }
    slip.series = {o, c};
    return Data{plots, slip};
  });
  return {"relaxed", "Returns of all 16 composed tasks from 10,000 random starts each under four relaxations (box: quartiles; white: median; green diamond: the optimal mean; red: failed episodes), and under slip (thesis Fig. 5.17).",
          1500, 1000, [=](ImDrawList* dl, const Style& st, ImVec2 size) {
            const auto& [plots, slip] = data();
            const float h = (size.y - st.size(10)) / 3;
            for (std::size_t i = 0; i < plots.size(); ++i) {
              const float x = (i % 2) * size.x / 2, y = static_cast<float>(i / 2) * h;
              draw_boxplot(dl, st, {x + st.size(8), y + st.size(6)}, {x + size.x / 2 - st.size(8), y + h}, plots[i], -2.0, 2.0);
            }
            draw_plot(dl, st, {size.x / 4, 2 * h + st.size(10)}, {size.x * 3 / 4, size.y - st.size(4)}, slip);
          }};
}

}  // namespace

std::vector<Figure> canonical_figures() {
  return {layout_figure(),          rewards_boolean(),    rewards_dense(),         boolean_table_figure(),
          hasse_figure(false),      hasse_figure(true),   avg_vs_min_figure(),     evf_figure(TaskClass::Dsp),
          evf_figure(TaskClass::Discounted), action_values_figure(), policy_figure(), compose_figure(TaskClass::Dsp),
          compose_figure(TaskClass::Discounted), solvable_figure(), samples_figure(), forty_goals_figure(), relaxed_figure(),
          hasse_neighbourhood_figure()};
}

}  // namespace ta::render
