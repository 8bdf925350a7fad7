#include "draw.hpp"

#include <algorithm>
#include <cstdio>

namespace ta::render {

namespace {
ImU32 col(Rgba c) { return c.packed(); }

std::string tick_text(double v) {
  char buf[32];
  const double a = std::abs(v);
  std::snprintf(buf, sizeof buf, a != 0 && (a < 0.01 || a >= 1000) ? "%.2g" : "%.2f", v);
  return buf;
}
}  // namespace

GridLayout layout_grid(ImVec2 min, ImVec2 max, int rows, int cols) {
  GridLayout g;
  g.rows = rows;
  g.cols = cols;
  g.cell = std::floor(std::min((max.x - min.x) / static_cast<float>(cols), (max.y - min.y) / static_cast<float>(rows)));
  g.origin = {std::floor(min.x + ((max.x - min.x) - g.cell * static_cast<float>(cols)) / 2),
              std::floor(min.y + ((max.y - min.y) - g.cell * static_cast<float>(rows)) / 2)};
  return g;
}

void draw_text(ImDrawList* dl, const Style& st, ImVec2 pos, float size, Rgba color, const std::string& text, float align_x) {
  ImFont* font = st.font ? st.font : ImGui::GetFont();
  const float px = st.size(size);
  if (align_x != 0.0f) pos.x -= font->CalcTextSizeA(px, FLT_MAX, 0.0f, text.c_str()).x * align_x;
  dl->AddText(font, px, {std::floor(pos.x), std::floor(pos.y)}, col(color), text.c_str());
}

void draw_grid(ImDrawList* dl, const Style& st, const GridLayout& g, const CellGrid& grid, const Scale& scale, bool letters) {
  for (int r = 0; r < grid.rows; ++r)
    for (int c = 0; c < grid.cols; ++c) {
      const auto i = static_cast<std::size_t>(r * grid.cols + c);
      const ImVec2 a = g.cell_min(r, c), b{a.x + g.cell, a.y + g.cell};
      Rgba fill = grid.kind[i] == CellKind::Wall ? kWall : std::isnan(grid.value[i]) ? Rgba{236, 236, 236, 255} : scale.color(grid.value[i]);
      dl->AddRectFilled(a, b, col(fill));
    }
  // goals: a green frame, and the letter in a contrasting ink; where (nearly) every cell is a
  // goal, as on the xy-plane, frames would only add noise
  std::size_t goals = 0, free = 0;
  for (CellKind k : grid.kind) {
    goals += k == CellKind::Goal;
    free += k != CellKind::Wall;
  }
  if (2 * goals > free) return;
  for (int r = 0; r < grid.rows; ++r)
    for (int c = 0; c < grid.cols; ++c) {
      const auto i = static_cast<std::size_t>(r * grid.cols + c);
      if (grid.kind[i] != CellKind::Goal) continue;
      const ImVec2 a = g.cell_min(r, c), b{a.x + g.cell, a.y + g.cell};
      const float w = std::max(1.0f, g.cell * 0.08f);
      dl->AddRect({a.x + w / 2, a.y + w / 2}, {b.x - w / 2, b.y - w / 2}, col(kGoal), 0.0f, 0, w);
      if (letters && grid.label[i] && g.cell >= 10) {
        const Rgba f = std::isnan(grid.value[i]) ? Rgba{236, 236, 236, 255} : scale.color(grid.value[i]);
        const bool dark = 0.299 * f.r + 0.587 * f.g + 0.114 * f.b < 128;
        const float size = g.cell * 0.6f / st.scale;
        draw_text(dl, st, {a.x + g.cell / 2, a.y + g.cell * 0.18f}, size, dark ? kBackground : kInk, std::string(1, grid.label[i]), 0.5f);
      }
    }
}

void draw_policy(ImDrawList* dl, const Style&, const GridLayout& g, const std::vector<int>& action) {
  const float h = g.cell * 0.32f;
  for (int r = 0; r < g.rows; ++r)
    for (int c = 0; c < g.cols; ++c) {
      const int a = action[static_cast<std::size_t>(r * g.cols + c)];
      if (a < 0) continue;
      const ImVec2 m = g.cell_centre(r, c);
      const ImU32 ink = col(kInk);
      if (a == kStay) {
        dl->AddCircleFilled(m, std::max(1.5f, g.cell * 0.12f), ink);
        continue;
      }
      const float dx[] = {0, 1, 0, -1}, dy[] = {-1, 0, 1, 0};
      const ImVec2 tip{m.x + dx[a] * h, m.y + dy[a] * h}, tail{m.x - dx[a] * h, m.y - dy[a] * h};
      const ImVec2 side{-dy[a] * h * 0.55f, dx[a] * h * 0.55f};
      const ImVec2 base{m.x + dx[a] * h * 0.1f, m.y + dy[a] * h * 0.1f};
      dl->AddLine(tail, base, ink, std::max(1.0f, g.cell * 0.07f));
      dl->AddTriangleFilled(tip, {base.x + side.x, base.y + side.y}, {base.x - side.x, base.y - side.y}, ink);
    }
}

void draw_colorbar(ImDrawList* dl, const Style& st, ImVec2 min, ImVec2 max, const Scale& scale, const std::string& label) {
  const float text = st.size(st.text * 0.85f);
  const float width = std::min(max.x - min.x, st.size(16));
  const float clip_box = scale.has_clip ? st.size(22) : 0.0f;
  const float top = min.y + text * 1.6f, bottom = max.y - clip_box - text * 0.6f;
  draw_text(dl, st, {min.x, min.y}, st.text * 0.85f, kInk, label);
  // the gradient, top = high
  const int steps = 64;
  for (int i = 0; i < steps; ++i) {
    const float y0 = top + (bottom - top) * static_cast<float>(i) / steps;
    const float y1 = top + (bottom - top) * static_cast<float>(i + 1) / steps;
    const double t = 1.0 - (i + 0.5) / steps;
    dl->AddRectFilled({min.x, y0}, {min.x + width, y1 + 0.5f}, col(sample(scale.map, t)));
  }
  dl->AddRect({min.x, top}, {min.x + width, bottom}, col(kInk));
  for (int k = 0; k <= 4; ++k) {
    const float y = bottom - (bottom - top) * static_cast<float>(k) / 4;
    const double v = scale.lo + (scale.hi - scale.lo) * k / 4;
    dl->AddLine({min.x + width, y}, {min.x + width + st.size(4), y}, col(kInk));
    draw_text(dl, st, {min.x + width + st.size(6), y - text / 2}, st.text * 0.85f, kInk, tick_text(v));
  }
  if (scale.has_clip) {
    const float y = max.y - clip_box;
    dl->AddRectFilled({min.x, y}, {min.x + width, y + st.size(14)}, col(kClipped));
    dl->AddRect({min.x, y}, {min.x + width, y + st.size(14)}, col(kInk));
    draw_text(dl, st, {min.x + width + st.size(6), y}, st.text * 0.85f, kInk, "≤ " + tick_text(scale.clip));
  }
}

std::vector<GridLayout> layout_evf_grid(const Style& st, ImVec2 min, ImVec2 max, const EvfGridData& data) {
  std::vector<GridLayout> out;
  if (data.panels.empty()) return out;
  const CellGrid& first = data.panels[0].values;
  const float gap = st.size(data.panel_cols > 6 ? 2 : 8);
  const float pw = (max.x - min.x - gap * static_cast<float>(data.panel_cols - 1)) / static_cast<float>(data.panel_cols);
  const float ph = (max.y - min.y - gap * static_cast<float>(data.panel_rows - 1)) / static_cast<float>(data.panel_rows);
  const float side = std::min(pw, ph);
  const float ox = min.x + (max.x - min.x - (side * static_cast<float>(data.panel_cols) + gap * static_cast<float>(data.panel_cols - 1))) / 2;
  const float oy = min.y + (max.y - min.y - (side * static_cast<float>(data.panel_rows) + gap * static_cast<float>(data.panel_rows - 1))) / 2;
  for (const GoalPanel& p : data.panels) {
    const ImVec2 a{ox + static_cast<float>(p.panel_col) * (side + gap), oy + static_cast<float>(p.panel_row) * (side + gap)};
    out.push_back(layout_grid(a, {a.x + side, a.y + side}, first.rows, first.cols));
  }
  return out;
}

void draw_evf_grid(ImDrawList* dl, const Style& st, ImVec2 min, ImVec2 max, const EvfGridData& data, const Scale& scale) {
  const auto layouts = layout_evf_grid(st, min, max, data);
  for (std::size_t i = 0; i < data.panels.size(); ++i) {
    const GoalPanel& p = data.panels[i];
    const GridLayout& g = layouts[i];
    draw_grid(dl, st, g, p.values, scale, false);
    // the panel's own goal, outlined in white
    const ImVec2 q = g.cell_min(p.goal.row, p.goal.col);
    dl->AddRect(q, {q.x + g.cell, q.y + g.cell}, col(kBackground), 0, 0, std::max(1.0f, g.cell * 0.15f));
  }
}

}  // namespace ta::render
