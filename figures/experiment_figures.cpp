// The learning experiments' figures: the experiments run here, when the figure is asked for.
#include "experiment_plots.hpp"
#include "parts.hpp"
#include "view_figures.hpp"

namespace ta::figures {

render::Figure samples() { return render::plot_figure("samples", samples_plot(sample_counts(10, 1)), 760, 520); }

render::Figure forty_goals() { return render::plot_figure("forty-goals", forty_goals_plot(forty_goal_samples(3, 1)), 860, 520); }

render::Figure relaxed() {
  const RelaxedResult res = relaxed_experiment(100000, 1);  // the thesis's 100,000 starts a task (under a second);
  const std::vector<render::BoxPlotData> plots = relaxed_boxes(res);
  const render::PlotData slip = slip_plot(res);
  render::Figure f;
  f.width = 1500;
  f.height = 1000;
  f.draw = [=](ImDrawList* dl, const render::Style& st, ImVec2 size) {
    const float h = (size.y - st.size(10)) / 3;
    for (std::size_t i = 0; i < plots.size(); ++i) {
      const float x = static_cast<float>(i % 2) * size.x / 2, y = static_cast<float>(i / 2) * h;
      render::draw_boxplot(dl, st, {x + st.size(8), y + st.size(6)}, {x + size.x / 2 - st.size(8), y + h}, plots[i], -2.0, 2.0);
    }
    render::draw_plot(dl, st, {size.x / 4, 2 * h + st.size(10)}, {size.x * 3 / 4, size.y - st.size(4)}, slip);
  };
  return f;
}

}  // namespace ta::figures
