#include "panel_row.hpp"

#include <algorithm>
#include <cmath>

namespace ta::render {

namespace {

// Panels and their colour bar, centred together so the bar stays next to the grids. The panels
// wrap onto as many lines as makes their cells largest (a tall view: 3 x 2 rather than 6 x 1).
struct RowGeometry {
  float x0 = 0, w = 0, pad = 0, bar = 0, top = 0, bottom = 0, sub = 0, line_h = 0;
  std::size_t per_line = 1, lines = 1;
  // the top and bottom of a line of panels (the last one ends at the figure's bottom)
  float line_top(std::size_t line) const { return top + static_cast<float>(line) * (line_h + pad); }
  float line_bottom(std::size_t line) const { return line + 1 == lines ? bottom : line_top(line) + line_h; }
};
RowGeometry row_geometry(const Style& st, ImVec2 size, std::size_t panels, int rows, int cols, ImVec2 origin) {
  RowGeometry r;
  r.pad = st.size(12);
  r.bar = st.size(90);
  r.sub = st.size(st.text) * 1.5f;
  const float head = st.size(st.title) * 1.6f;
  r.top = origin.y + r.pad + head;
  r.bottom = origin.y + size.y - r.pad;
  float best = -1;
  for (std::size_t lines = 1; lines <= std::max<std::size_t>(1, panels); ++lines) {
    RowGeometry t = r;
    t.lines = lines;
    t.per_line = (std::max<std::size_t>(1, panels) + lines - 1) / lines;
    if (t.per_line * (lines - 1) >= panels) continue;  // a line would be left empty
    const auto n = static_cast<float>(t.per_line);
    const float room = (size.x - 2 * r.pad - r.bar - r.pad * (n - 1)) / n;
    t.line_h = (r.bottom - r.top - r.pad * static_cast<float>(lines - 1)) / static_cast<float>(lines);
    const GridLayout g = layout_grid({0, t.line_top(0) + r.sub}, {room, t.line_bottom(0)}, rows, cols);
    if (g.cell <= best) continue;
    best = g.cell;
    t.w = std::max(1.0f, g.cell * static_cast<float>(cols));
    const float group = n * t.w + (n - 1) * r.pad + r.bar;
    t.x0 = origin.x + std::max(r.pad, std::floor((size.x - group) / 2));
    r = t;
  }
  return r;
}

}  // namespace

GridLayout panel_row_grid(const Style& st, ImVec2 size, std::size_t panels, std::size_t i, int rows, int cols, ImVec2 origin) {
  const RowGeometry r = row_geometry(st, size, panels, rows, cols, origin);
  const std::size_t line = i / r.per_line;
  const float x = r.x0 + static_cast<float>(i % r.per_line) * (r.w + r.pad);
  return layout_grid({x, r.line_top(line) + r.sub}, {x + r.w, r.line_bottom(line)}, rows, cols);
}

void draw_panel_row(ImDrawList* dl, const Style& st, ImVec2 size, const std::string& title, const std::vector<Panel>& panels,
                    const Scale& scale, const std::string& bar_label, ImVec2 origin) {
  if (panels.empty()) return;
  const RowGeometry r = row_geometry(st, size, panels.size(), panels[0].grid.rows, panels[0].grid.cols, origin);
  draw_text(dl, st, {origin.x + size.x / 2, origin.y + r.pad * 0.5f}, st.title, kInk, title, 0.5f);
  for (std::size_t i = 0; i < panels.size(); ++i) {
    const GridLayout g = panel_row_grid(st, size, panels.size(), i, panels[i].grid.rows, panels[i].grid.cols, origin);
    draw_text(dl, st, {g.origin.x + static_cast<float>(g.cols) * g.cell / 2, r.line_top(i / r.per_line)}, st.text, kInk, panels[i].title, 0.5f);
    draw_grid(dl, st, g, panels[i].grid, scale);
    if (!panels[i].arrows.empty()) draw_policy(dl, st, g, panels[i].arrows, panels[i].grid);
    for (const Path& p : panels[i].paths) draw_trajectory(dl, st, g, p.cells, p.color, p.stopped, p.head);
    for (const Cell& c : panels[i].marked) {
      const ImVec2 a = g.cell_min(c.row, c.col);
      const float w = std::max(1.5f, g.cell * 0.1f);
      dl->AddRect({a.x + w / 2, a.y + w / 2}, {a.x + g.cell - w / 2, a.y + g.cell - w / 2}, Rgba{230, 30, 30, 255}.packed(), 0.0f, 0, w);
    }
  }
  const float bar_x = r.x0 + static_cast<float>(r.per_line) * (r.w + r.pad);
  draw_colorbar(dl, st, {bar_x, r.top + r.sub}, {bar_x + r.bar - r.pad, r.bottom}, scale, bar_label);
}

}  // namespace ta::render
