#pragma once
// The learning experiments' results as plots (thesis Figs. 4.5, 5.17, 5.18), for `figures` and
// the app's Experiments view, which both run the experiments and hand the results here.
#include <vector>

#include "experiments/experiments.hpp"
#include "figure_data.hpp"

namespace ta::figures {

render::PlotData samples_plot(const SampleCounts& counts);
render::PlotData forty_goals_plot(const FortyGoalSamples& samples);
// One box plot per relaxed setting (returns of the 16 composed tasks), and the slip sweep.
std::vector<render::BoxPlotData> relaxed_boxes(const RelaxedResult& result);
render::PlotData slip_plot(const RelaxedResult& result);

}  // namespace ta::figures
