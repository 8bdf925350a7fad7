// The Boolean table and Hasse diagrams of the tasks L and T generate, the 40-goal neighbourhood,
// and the counts of solvable tasks (thesis Figs. 3.6, 5.5, 5.10).
#include <cmath>

#include "parts.hpp"
#include "algebra/poset_examples.hpp"
#include "experiments/scenarios.hpp"
#include "algebra/solvable.hpp"
#include "algebra/task_expr.hpp"
#include "algebra/task_lattice.hpp"
#include "view_figures.hpp"

namespace ta::figures {

using render::Style;

namespace {

// The lattice of Four Rooms' generated tasks, thumbnails their goal rewards or composed values.
render::LatticeData four_rooms_lattice(const SolvedScenario& fr, bool evfs) {
  const TaskLattice lattice = map_generators(fr.domain.map()).lattice;
  std::function<render::CellGrid(const GeneratedTask&)> values;
  if (evfs)
    values = [&](const GeneratedTask& t) { return render::state_values(fr.domain, fr.evf_of(print_expr(t.expression.expr, lattice.bases().names)).values()); };
  return render::lattice_table(fr.domain, lattice, fr.family.spec(), values);
}

}  // namespace

render::Figure boolean_table() {
  const SolvedScenario fr("four-rooms", TaskClass::Dsp);
  return render::table_figure(four_rooms_lattice(fr, false), "Boolean table of Four Rooms");
}

render::Figure hasse(bool evfs, TaskClass c) {
  const SolvedScenario fr("four-rooms", c);
  const render::LatticeData data = four_rooms_lattice(fr, evfs);
  const std::string cls = c == TaskClass::Dsp ? "DSP" : "discounted";
  return render::hasse_figure(data, evfs ? "The lattice of composed EVFs (" + cls + ")" : "The lattice of tasks (" + cls + " goal rewards)",
                              render::scale_of(render::thumbnails(data), render::ColorMap::Viridis), evfs ? "value" : "goal reward");
}

render::Figure hasse_neighbourhood() {
  const Scenario forty("four-rooms-40", TaskClass::Dsp);
  const TaskLattice lattice = map_generators(forty.domain.map()).lattice;
  const render::LatticeData data = render::lattice_neighbourhood(forty.domain, lattice, lattice.bases().sets[0], forty.family.spec());
  const render::Scale scale = render::scale_of(render::thumbnails(data), render::ColorMap::Viridis);
  render::Figure f;
  f.width = 1800;
  f.height = 620;
  f.draw = [=](ImDrawList* dl, const Style& st, ImVec2 size) {
    render::draw_title(dl, st, size, "Around B0 in the lattice of the 40-goal map");
    render::draw_hasse(dl, st, {st.size(8), st.size(40)}, {size.x - st.size(8), size.y - st.size(8)}, data, scale);
  };
  return f;
}

render::Figure solvable() {
  const render::Rgba boolean_color = render::sample(render::ColorMap::Viridis, 0.15), disjunction_color{230, 120, 30, 255};
  render::PlotData counts{"Tasks solvable without further learning (thesis Fig. 5.5a)", "tasks learned", "log10 tasks solvable", false, {}};
  render::Series b{"Boolean task algebra", {}, {}, {}, boolean_color}, d{"Disjunction only", {}, {}, {}, disjunction_color},
      n{"No transfer", {}, {}, {}, render::Rgba{120, 120, 120, 255}};
  for (const SolvableCount& c : solvable_after_learning(10)) {
    const auto x = static_cast<double>(c.learned);
    for (const auto& [s, y] : {std::pair{&b, c.boolean_log10}, std::pair{&d, c.disjunction_log10}, std::pair{&n, c.no_transfer_log10}}) {
      s->x.push_back(x);
      s->y.push_back(y);
    }
  }
  counts.series = {b, d, n};
  // the two lines the Boolean one flattens, on a scale of their own (counts, not log10 counts)
  render::PlotData small{"The same without the Boolean line (2^16 tasks at 4 learned), log scale", "tasks learned", "tasks solvable", true, {}};
  for (render::Series s : {d, n}) {
    for (double& y : s.y) y = std::round(std::pow(10.0, y));
    small.series.push_back(std::move(s));
  }
  render::PlotData need{"Base tasks needed (thesis Fig. 5.5b)", "number of goals", "tasks to learn", false, {}};
  render::Series nb{"Boolean task algebra", {}, {}, {}, boolean_color}, nd{"Disjunction only", {}, {}, {}, disjunction_color};
  std::vector<std::size_t> goals;
  for (std::size_t g = 2; g <= 64; ++g) goals.push_back(g);
  for (const BaseTasksNeeded& t : base_tasks_needed(goals)) {
    nb.x.push_back(static_cast<double>(t.goals));
    nb.y.push_back(static_cast<double>(t.boolean));
    nd.x.push_back(static_cast<double>(t.goals));
    nd.y.push_back(static_cast<double>(t.disjunction));
  }
  need.series = {nb, nd};
  render::Figure f;
  f.width = 1800;
  f.height = 460;
  f.draw = [=](ImDrawList* dl, const Style& st, ImVec2 size) {
    const float w = size.x / 3;
    int i = 0;
    for (const render::PlotData* p : {&counts, &small, &need}) {
      render::draw_plot(dl, st, {w * static_cast<float>(i) + st.size(10), st.size(8)}, {w * static_cast<float>(i + 1) - st.size(10), size.y - st.size(4)}, *p);
      ++i;
    }
  };
  return f;
}

render::Figure lattice_examples() {
  struct Example {
    std::string title;
    render::LatticeData data;
    ImVec2 min, max;  // as fractions of the figure
  };
  const std::vector<Example> examples{
      {"(a) a partial order: a single-rooted tree", render::poset_lattice(rooted_tree_of_four()), {0.0f, 0.0f}, {0.2f, 0.5f}},
      {"(b) a well order: the chain a < b < c < d", render::poset_lattice(chain_of_four()), {0.2f, 0.0f}, {0.4f, 0.5f}},
      {"(c) join semi-lattice: subsets of {a,b,c,d} with ≥ 2 elements", render::poset_lattice(subsets_of_at_least_two()), {0.4f, 0.0f}, {1.0f, 0.5f}},
      {"(d) meet semi-lattice: a tree of 10 nodes", render::poset_lattice(tree_of_ten()), {0.0f, 0.5f}, {0.4f, 1.0f}},
      {"(e) lattice: the partitions of {a,b,c,d} by refinement", render::poset_lattice(partitions_of_four()), {0.4f, 0.5f}, {1.0f, 1.0f}},
  };
  render::Figure f;
  f.width = 1500;
  f.height = 900;
  f.draw = [examples](ImDrawList* dl, const Style& st, ImVec2 size) {
    render::draw_title(dl, st, size, "Hasse diagrams: a ≤ b is drawn with a below b, edges are covers");
    const float top = st.size(40);
    for (const Example& e : examples) {
      const ImVec2 lo{size.x * e.min.x + st.size(10), top + (size.y - top) * e.min.y};
      const ImVec2 hi{size.x * e.max.x - st.size(10), top + (size.y - top) * e.max.y - st.size(10)};
      render::draw_text(dl, st, {(lo.x + hi.x) / 2, lo.y}, st.text, render::kInk, e.title, 0.5f);
      render::draw_hasse(dl, st, {lo.x, lo.y + st.size(30)}, hi, e.data, render::Scale{});
    }
  };
  return f;
}

}  // namespace ta::figures
