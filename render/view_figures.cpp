#include "view_figures.hpp"

#include <algorithm>

namespace ta::render {
namespace {

// Figures with one drawing on the left and the colour bar on the right: the drawing's area.
std::pair<ImVec2, ImVec2> area_left_of_bar(const Style& st, ImVec2 size) {
  return {{st.size(12), st.size(44)}, {size.x - st.size(120), size.y - st.size(12)}};
}
void bar_at_right(ImDrawList* dl, const Style& st, ImVec2 size, const Scale& scale, const std::string& label) {
  draw_colorbar(dl, st, {size.x - st.size(100), st.size(44)}, {size.x - st.size(8), size.y - st.size(12)}, scale, label);
}

}  // namespace

std::vector<const CellGrid*> grids_of(const EvfGridData& data) {
  std::vector<const CellGrid*> grids;
  for (const auto& p : data.panels) grids.push_back(&p.values);
  return grids;
}

std::vector<const CellGrid*> thumbnails(const LatticeData& data) {
  std::vector<const CellGrid*> grids;
  for (const auto& n : data.nodes) grids.push_back(&n.thumbnail);
  return grids;
}

Scale actions_scale(const ActionValueData& data, std::optional<ColorMap> map) {
  CellGrid all;  // every action value as one long grid: the scale only reads the values
  all.rows = 1;
  all.cols = static_cast<int>(data.q.size());
  all.value = data.q;
  return value_scale({&all}, map);
}

Scale value_scale(const std::vector<const CellGrid*>& grids, std::optional<ColorMap> map, double clip) {
  return scale_of(grids, map.value_or(default_map_for(grids, clip)), clip);
}

Rgba path_color(std::size_t i) {
  static const Rgba colors[] = {{220, 40, 60, 255}, {250, 140, 20, 255}, {30, 120, 220, 255}, {150, 60, 200, 255}};
  return colors[i % 4];
}

Figure message_figure(const std::string& name, const std::string& text) {
  Figure f;
  f.name = name;
  f.width = 800;
  f.height = 200;
  f.draw = [=](ImDrawList* dl, const Style& st, ImVec2 size) {
    std::vector<std::string> lines;  // one centred line each
    std::size_t start = 0;
    for (std::size_t end; (end = text.find('\n', start)) != std::string::npos; start = end + 1) lines.push_back(text.substr(start, end - start));
    lines.push_back(text.substr(start));
    const float line = st.size(st.title) * 1.6f, top = size.y / 2 - st.size(10) - line * static_cast<float>(lines.size() - 1) / 2;
    for (std::size_t i = 0; i < lines.size(); ++i)
      draw_text(dl, st, {size.x / 2, top + line * static_cast<float>(i)}, st.title, kInk, lines[i], 0.5f, size.x - st.size(16));
  };
  return f;
}

Figure panel_figure(const std::string& name, const std::string& title, Panel panel, const Scale& scale, const std::string& bar_label) {
  Figure f;
  f.name = name;
  const int rows = panel.grid.rows, cols = panel.grid.cols;
  f.width = std::clamp(40 * cols + 120, 560, 1100);
  f.height = std::clamp(40 * rows + 80, 420, 900);
  f.draw = [=](ImDrawList* dl, const Style& st, ImVec2 size) { draw_panel_row(dl, st, size, title, {panel}, scale, bar_label); };
  f.grid = [=](const Style& st, ImVec2 size) { return panel_row_grid(st, size, 1, 0, rows, cols); };
  f.colors = scale;
  return f;
}

Figure evf_figure(const EvfGridData& data, const std::string& task, const Scale& scale) {
  const std::string title = "EVF of " + task + ": V̄(s, g) for each goal g";
  Figure f;
  f.name = "evf";
  f.colors = scale;
  f.width = std::clamp(300 * data.panel_cols + 160, 700, 1600);
  f.height = std::clamp(300 * data.panel_rows + 100, 500, 1100);
  f.draw = [=](ImDrawList* dl, const Style& st, ImVec2 size) {
    draw_title(dl, st, size, title);
    const auto [lo, hi] = area_left_of_bar(st, size);
    draw_evf_grid(dl, st, lo, hi, data, scale);
    bar_at_right(dl, st, size, scale, "V̄(s, g)");
  };
  return f;
}

EvfGoalsShown evf_goals_shown(std::size_t goal_count, const GoalSet& picked, const std::optional<GoalSet>& desired) {
  EvfGoalsShown out;
  const bool chosen = picked.count() > 0, some_desired = desired && desired->count() > 0;
  if (goal_count <= kMostGoalPanels) {
    out.goals = GoalSet(goal_count).complement().members();
    out.which = "every goal";
  } else {
    out.goals = (chosen ? picked : some_desired ? *desired : GoalSet(goal_count).complement()).members();
    out.which = chosen ? "the goals picked" : some_desired ? "its desired goals" : "the goals";
  }
  out.of = out.goals.size();
  if (out.goals.size() > kMostGoalPanels) out.goals.resize(kMostGoalPanels);
  return out;
}

Figure evf_view_figure(const GridDomain& d, const Evf& evf, const std::string& task, const GoalSet& picked, const std::optional<GoalSet>& desired,
                       const std::function<Scale(const EvfGridData&)>& scale) {
  if (d.goal_count() <= kMostGoalPanels) {  // every goal its panel, where it is
    const EvfGridData data = evf_grid(d, evf);
    return evf_figure(data, task, scale(data));
  }
  const EvfGoalsShown sel = evf_goals_shown(d.goal_count(), picked, desired);
  const std::string shown = sel.which + ": " + std::to_string(sel.goals.size()) + (sel.goals.size() < sel.of ? " of " + std::to_string(sel.of) : "") + ", " +
                            std::to_string(d.goal_count()) + " in all; pick goals on the Map view to show others";
  const EvfGridData data = evf_grid(d, evf, sel.goals);
  return evf_figure(data, task + " (" + shown + ")", scale(data));
}

Figure evf_set_figure(const std::string& name, const std::string& title, const std::vector<std::pair<std::string, EvfGridData>>& evfs,
                      const Scale& scale, int cols, int width, int height) {
  Figure f;
  f.name = name;
  f.colors = scale;
  f.width = width;
  f.height = height;
  f.draw = [=](ImDrawList* dl, const Style& st, ImVec2 size) {
    draw_title(dl, st, size, title);
    const auto [lo, hi] = area_left_of_bar(st, size);
    draw_evf_set(dl, st, lo, hi, evfs, scale, cols);
    bar_at_right(dl, st, size, scale, "V̄(s, g)");
  };
  return f;
}

Figure actions_figure(const ActionValueData& data, const std::string& task, const Scale& scale) {
  const std::string title = "Action values Q(s, a) = max_g Q̄(s, g, a) of " + task;
  Figure f;
  f.name = "actions";
  f.colors = scale;
  f.width = std::clamp(40 * data.cols + 180, 600, 1200);
  f.height = std::clamp(40 * data.rows + 100, 460, 1000);
  const int rows = data.rows, cols = data.cols;
  f.grid = [=](const Style& st, ImVec2 size) {
    const auto [lo, hi] = area_left_of_bar(st, size);
    return layout_grid(lo, hi, rows, cols);
  };
  f.draw = [=, grid = f.grid](ImDrawList* dl, const Style& st, ImVec2 size) {
    draw_title(dl, st, size, title);
    draw_action_values(dl, st, grid(st, size), data, scale);
    bar_at_right(dl, st, size, scale, "Q(s, a)");
  };
  return f;
}

Figure policy_figure(const PolicyData& policy, const std::string& task, const Scale& scale) {
  return panel_figure("policy", "Value and greedy policy of " + task, {task, policy.values, policy.action}, scale, "value");
}

Figure trajectories_figure(const PolicyData& policy, std::vector<Path> paths, const std::string& task, const Scale& scale) {
  const std::string title = paths.empty() ? "Greedy trajectories of " + task + ": click cells to start them" : "Greedy trajectories of " + task;
  return panel_figure("trajectories", title, {task, policy.values, {}, std::move(paths)}, scale, "value");
}

std::vector<Path> paths_after(const std::vector<Path>& paths, std::size_t shown) {
  std::vector<Path> out;
  for (const Path& p : paths) {
    const std::size_t n = std::min(p.cells.size(), shown + 1);
    // the stop mark once the whole path is out
    out.push_back({std::vector<Cell>(p.cells.begin(), p.cells.begin() + static_cast<std::ptrdiff_t>(n)), p.stopped && n == p.cells.size(), p.color, true});
  }
  return out;
}

std::vector<Figure> trajectory_frames(const PolicyData& policy, const std::vector<Path>& paths, const std::string& task, const Scale& scale) {
  std::size_t longest = 1;
  for (const Path& p : paths) longest = std::max(longest, p.cells.size());
  std::vector<Figure> frames;
  for (std::size_t t = 0; t < longest; ++t) frames.push_back(trajectories_figure(policy, paths_after(paths, t), task, scale));
  return frames;
}

Figure rewards_figure(const CellGrid& rewards, const std::string& task, const Scale& scale) {
  return panel_figure("rewards", "Goal rewards of " + task, {task, rewards, {}}, scale, "goal reward");
}

Figure table_figure(const LatticeData& data, const std::string& title, const std::string& note) {
  Figure f;
  f.name = "table";
  const float min_w = boolean_table_min_width(data);
  const auto rows = static_cast<int>(data.nodes.size() + data.base_names.size());
  f.width = std::clamp(static_cast<int>(min_w) + 200, 520, 2400);
  f.height = std::clamp(rows * 26 + 140, 400, 1200);
  f.min_width = min_w + 40;
  f.min_height = static_cast<float>(rows + 3) * 16 + 90;
  const float top = note.empty() ? 44 : 66;
  auto area = [top](const Style& st, ImVec2 size) { return std::pair<ImVec2, ImVec2>{{st.size(20), st.size(top)}, {size.x - st.size(20), size.y - st.size(12)}}; };
  f.draw = [=](ImDrawList* dl, const Style& st, ImVec2 size) {
    draw_title(dl, st, size, title);
    if (!note.empty()) draw_text(dl, st, {size.x / 2, st.size(32)}, st.text * 0.85f, kInk, note, 0.5f);
    const auto [lo, hi] = area(st, size);
    draw_boolean_table(dl, st, lo, hi, data);
  };
  f.table_row = [=](const Style& st, ImVec2 size, float y) {
    const auto [lo, hi] = area(st, size);
    return layout_boolean_table(st, lo, hi, data).task_at(y);
  };
  for (const auto& n : data.nodes) f.node_expressions.push_back(n.composes.empty() ? n.expression : n.composes);
  return f;
}

Figure hasse_figure(const LatticeData& data, const std::string& title, const Scale& scale, const std::string& bar_label) {
  Figure f;
  f.name = "hasse";
  f.width = 1300;
  f.height = 900;
  f.colors = scale;
  auto area = [](const Style& st, ImVec2 size) { return std::pair<ImVec2, ImVec2>{{st.size(12), st.size(40)}, {size.x - st.size(110), size.y - st.size(8)}}; };
  f.draw = [=](ImDrawList* dl, const Style& st, ImVec2 size) {
    draw_title(dl, st, size, title);
    const auto [lo, hi] = area(st, size);
    draw_hasse(dl, st, lo, hi, data, scale);
    draw_colorbar(dl, st, {size.x - st.size(95), st.size(60)}, {size.x - st.size(8), st.size(420)}, scale, bar_label);
    // the order the bit strings are written in, as the thesis's well order has it
    if (!data.goal_labels.empty() && data.goal_labels.size() <= 12) {
      std::string order;
      for (const auto& g : data.goal_labels) order += g + " ";
      draw_text(dl, st, {size.x - st.size(95), st.size(440)}, st.text * 0.8f, kInk, "bits: goals");
      draw_text(dl, st, {size.x - st.size(95), st.size(440) + st.size(st.text)}, st.text * 0.8f, kInk, order);
    }
  };
  f.hasse = [=](const Style& st, ImVec2 size) {
    const auto [lo, hi] = area(st, size);
    return layout_hasse(st, lo, hi, data);
  };
  for (const auto& n : data.nodes) f.node_expressions.push_back(n.composes.empty() ? n.expression : n.composes);
  return f;
}

Figure plot_figure(const std::string& name, const PlotData& plot, int width, int height) {
  Figure f;
  f.name = name;
  f.width = width;
  f.height = height;
  f.draw = [=](ImDrawList* dl, const Style& st, ImVec2 size) { draw_plot(dl, st, {st.size(10), st.size(8)}, {size.x - st.size(10), size.y - st.size(4)}, plot); };
  return f;
}

}  // namespace ta::render
