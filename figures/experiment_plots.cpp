#include "experiment_plots.hpp"

#include "algebra/task_expr.hpp"
#include "support/numbers_text.hpp"

namespace ta::figures {
namespace {

using render::Series;

const render::Rgba kEvfColor = render::sample(render::ColorMap::Viridis, 0.15), kStandardColor{230, 120, 30, 255}, kModelColor{40, 150, 90, 255};

Series cumulative_series(const std::string& name, const std::vector<std::vector<double>>& runs, render::Rgba color) {
  Series s{name, {}, {}, {}, color};
  const auto cum = cumulative(runs);
  for (std::size_t i = 0; i < cum.size(); ++i) {
    s.x.push_back(static_cast<double>(i + 1));
    s.y.push_back(cum[i].mean);
    s.band.push_back(cum[i].sd);
  }
  return s;
}

// "10 seeded runs (the thesis: 100)": the protocol, on the figure
std::string runs_said(std::size_t runs) { return std::to_string(runs) + (runs == 1 ? " seeded run" : " seeded runs") + " (the thesis: 100)"; }


}  // namespace

render::PlotData samples_plot(const SampleCounts& c) {
  render::PlotData plot{"Samples to learn all 16 Four Rooms tasks (thesis Fig. 4.5): mean ± sd of " + runs_said(c.eql.size()), "tasks learned",
                        "cumulative environment steps", false, {}};
  plot.series = {cumulative_series("extended Q-learning (EVFs)", c.eql, kEvfColor), cumulative_series("Q-learning (standard)", c.ql, kStandardColor),
                 cumulative_series("model-based EVFs", c.model, kModelColor)};
  return plot;
}

render::PlotData forty_goals_plot(const FortyGoalSamples& f) {
  render::PlotData plot{"Until every task of the 40-goal map is solvable (thesis Fig. 5.18): mean ± sd of " + runs_said(f.boolean.size()), "tables learned",
                        "cumulative environment steps", false, {}};
  Series b = cumulative_series("Boolean: Q_SUP + 6 generators (eql), then nothing more to learn", f.boolean, kEvfColor);
  for (int x = 8; x <= 40 && !b.y.empty(); ++x) {  // every task is solvable after 7 tables: the curve stays flat
    b.x.push_back(x);
    b.y.push_back(b.y.back());
    b.band.push_back(b.band.back());
  }
  Series d = cumulative_series("Disjunction only: 40 single-goal tasks (ql)", f.disjunctive, kStandardColor);
  const MeanSd st_mean = mean_sd(f.stream), mo_mean = mean_sd(f.model);
  Series st{"the 7 Boolean tables from one stream", {7}, {st_mean.mean}, {st_mean.sd}, render::Rgba{120, 60, 160, 255}};
  Series mo{"the 7 Boolean tables, model-based", {7}, {mo_mean.mean}, {mo_mean.sd}, kModelColor};
  plot.series = {b, d, st, mo};
  return plot;
}

std::vector<render::BoxPlotData> relaxed_boxes(const RelaxedResult& res) {
  std::vector<render::BoxPlotData> plots;
  for (const auto& s : res.settings) {
    const std::size_t starts = s.tasks.empty() ? 0 : s.tasks.front().returns.episodes;
    render::BoxPlotData p{s.name + ": " + thousands(static_cast<long long>(starts)) + " random starts a task" + (starts == 100000 ? ", as the thesis" : " (the thesis: 100,000)"), "return", {}, "fail", 1.0, ""};
    for (const auto& t : s.tasks) {
      std::vector<std::string> names;
      const std::string label = print_expr(parse_expr_open(t.expr, names), names, Notation::Unicode);
      p.boxes.push_back({label, t.returns.q1, t.returns.median, t.returns.q3, t.returns.whisker_low, t.returns.whisker_high, t.returns.episodes,
                         t.returns.failures, t.has_optimum, t.optimal_mean_return});
    }
    plots.push_back(p);
  }
  return plots;
}

render::PlotData slip_plot(const RelaxedResult& res) {
  render::PlotData slip{"Slip: composed vs optimal expected return", "slip probability", "mean return over starts and tasks", false, {}};
  // the optimum dashed on top: where composition is optimal the two lines coincide
  Series c{"composed", {}, {}, {}, kEvfColor}, o{"optimal (dashed, on top)", {}, {}, {}, kModelColor, true};
  for (const auto& p : res.slip) {
    c.x.push_back(p.slip);
    c.y.push_back(p.composed_mean_return);
    o.x.push_back(p.slip);
    o.y.push_back(p.optimal_mean_return);
  }
  slip.series = {o, c};
  return slip;
}

}  // namespace ta::figures
