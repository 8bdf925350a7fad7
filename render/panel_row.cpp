#include "panel_row.hpp"

#include <algorithm>
#include <cmath>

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
    for (const Path& p : panels[i].paths) draw_trajectory(dl, st, g, p.cells, p.color, p.stopped, p.head);
  }
  const float bar_x = r.x0 + static_cast<float>(panels.size()) * (r.w + r.pad);
  draw_colorbar(dl, st, {bar_x, r.top + r.sub}, {bar_x + r.bar - r.pad, r.bottom}, scale, bar_label);
}

}  // namespace ta::render
