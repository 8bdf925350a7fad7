#include "draw.hpp"

#include <algorithm>
#include <cmath>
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

bool goal_letters_shown(const CellGrid& grid) {
  // where (nearly) every cell is a goal, as on the xy-plane, frames and letters would only add noise
  std::size_t goals = 0, free = 0;
  for (CellKind k : grid.kind) {
    goals += k == CellKind::Goal;
    free += k != CellKind::Wall;
  }
  return 2 * goals <= free;
}

void draw_grid(ImDrawList* dl, const Style& st, const GridLayout& g, const CellGrid& grid, const Scale& scale, bool letters) {
  for (int r = 0; r < grid.rows; ++r)
    for (int c = 0; c < grid.cols; ++c) {
      const auto i = static_cast<std::size_t>(r * grid.cols + c);
      const ImVec2 a = g.cell_min(r, c), b{a.x + g.cell, a.y + g.cell};
      Rgba fill = grid.kind[i] == CellKind::Wall ? kWall : std::isnan(grid.value[i]) ? Rgba{236, 236, 236, 255} : scale.color(grid.value[i]);
      dl->AddRectFilled(a, b, col(fill));
    }
  // goals: a green frame, and the letter in a contrasting ink
  if (!goal_letters_shown(grid)) return;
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

void draw_policy(ImDrawList* dl, const Style&, const GridLayout& g, const std::vector<int>& action, const CellGrid& grid) {
  const bool letters = !grid.kind.empty() && goal_letters_shown(grid);
  for (int r = 0; r < g.rows; ++r)
    for (int c = 0; c < g.cols; ++c) {
      const auto i = static_cast<std::size_t>(r * g.cols + c);
      const int a = action[i];
      if (a < 0) continue;
      // on a lettered goal the mark moves to the cell's lower right corner, clear of the letter
      const bool corner = letters && grid.kind[i] == CellKind::Goal && grid.label[i];
      const float k = corner ? 0.45f : 1.0f;
      const ImVec2 m = corner ? ImVec2{g.cell_min(r, c).x + g.cell * 0.8f, g.cell_min(r, c).y + g.cell * 0.84f} : g.cell_centre(r, c);
      const float h = g.cell * 0.32f * k;
      const ImU32 ink = col(kInk);
      if (a == kStay) {
        dl->AddCircleFilled(m, std::max(1.5f, g.cell * 0.12f * k), ink);
        continue;
      }
      const float dx[] = {0, 1, 0, -1}, dy[] = {-1, 0, 1, 0};
      const ImVec2 tip{m.x + dx[a] * h, m.y + dy[a] * h}, tail{m.x - dx[a] * h, m.y - dy[a] * h};
      const ImVec2 side{-dy[a] * h * 0.55f, dx[a] * h * 0.55f};
      const ImVec2 base{m.x + dx[a] * h * 0.1f, m.y + dy[a] * h * 0.1f};
      dl->AddLine(tail, base, ink, std::max(1.0f, g.cell * 0.07f * k));
      dl->AddTriangleFilled(tip, {base.x + side.x, base.y + side.y}, {base.x - side.x, base.y - side.y}, ink);
    }
}

void draw_colorbar(ImDrawList* dl, const Style& st, ImVec2 min, ImVec2 max, const Scale& scale, const std::string& label) {
  const float text = st.size(st.text * 0.85f);
  const float width = std::min(max.x - min.x, st.size(16));
  const float clip_box = scale.has_clip ? st.size(22) : 0.0f;
  const float top = min.y + text * 1.6f, bottom = max.y - clip_box - text * 0.6f;
  // labels stand clear of the tick marks, so "2.00" never reads "-2.00"
  const float tick = st.size(5), label_x = min.x + width + tick + st.size(5);
  draw_text(dl, st, {min.x, min.y}, st.text * 0.85f, kInk, label);
  // the gradient, top = high
  const int steps = 64;
  for (int i = 0; i < steps; ++i) {
    const float y0 = top + (bottom - top) * static_cast<float>(i) / steps;
    const float y1 = top + (bottom - top) * static_cast<float>(i + 1) / steps;
    const double t = 1.0 - (i + 0.5) / steps;
    dl->AddRectFilled({min.x, y0}, {min.x + width, y1 + 0.5f}, col(scale.color(scale.lo + t * (scale.hi - scale.lo))));
  }
  dl->AddRect({min.x, top}, {min.x + width, bottom}, col(kInk));
  // a flat range has one value: one label in the middle, not five equal ones
  const bool flat = !(scale.hi - scale.lo > 1e-9 * std::max(std::abs(scale.lo), std::abs(scale.hi)));
  for (int k = flat ? 2 : 0; k <= (flat ? 2 : 4); ++k) {
    const float y = bottom - (bottom - top) * static_cast<float>(k) / 4;
    const double v = scale.lo + (scale.hi - scale.lo) * k / 4;
    dl->AddLine({min.x + width, y}, {min.x + width + tick, y}, col(kInk));
    draw_text(dl, st, {label_x, y - text / 2}, st.text * 0.85f, kInk, tick_text(v));
  }
  if (scale.has_clip) {
    const float y = max.y - clip_box;
    dl->AddRectFilled({min.x, y}, {min.x + width, y + st.size(14)}, col(kClipped));
    dl->AddRect({min.x, y}, {min.x + width, y + st.size(14)}, col(kInk));
    draw_text(dl, st, {label_x, y}, st.text * 0.85f, kInk, "≤ " + tick_text(scale.clip));
  }
}

namespace {
// Each panel's name ("g = a") above it, and one legend line under the panels.
float evf_label_height(const Style& st, const EvfGridData& data) { return st.size(st.text * (data.panel_cols > 6 ? 0.7f : 0.85f)) * 1.25f; }
float evf_legend_height(const Style& st) { return st.size(st.text * 0.8f) * 1.8f; }
}  // namespace

std::vector<GridLayout> layout_evf_grid(const Style& st, ImVec2 min, ImVec2 max, const EvfGridData& data) {
  std::vector<GridLayout> out;
  if (data.panels.empty()) return out;
  const CellGrid& first = data.panels[0].values;
  const float gap = st.size(data.panel_cols > 6 ? 3 : 8), label = evf_label_height(st, data);
  max.y -= evf_legend_height(st);
  const float pw = (max.x - min.x - gap * static_cast<float>(data.panel_cols - 1)) / static_cast<float>(data.panel_cols);
  const float ph = (max.y - min.y - gap * static_cast<float>(data.panel_rows - 1)) / static_cast<float>(data.panel_rows) - label;
  const float side = std::max(4.0f, std::min(pw, ph));
  const float block_w = side * static_cast<float>(data.panel_cols) + gap * static_cast<float>(data.panel_cols - 1);
  const float block_h = (side + label) * static_cast<float>(data.panel_rows) + gap * static_cast<float>(data.panel_rows - 1);
  const float ox = min.x + (max.x - min.x - block_w) / 2;
  const float oy = min.y + (max.y - min.y - block_h) / 2;
  for (const GoalPanel& p : data.panels) {
    const ImVec2 a{ox + static_cast<float>(p.panel_col) * (side + gap), oy + static_cast<float>(p.panel_row) * (side + label + gap) + label};
    out.push_back(layout_grid(a, {a.x + side, a.y + side}, first.rows, first.cols));
  }
  return out;
}

void draw_evf_grid(ImDrawList* dl, const Style& st, ImVec2 min, ImVec2 max, const EvfGridData& data, const Scale& scale) {
  const auto layouts = layout_evf_grid(st, min, max, data);
  const float label = evf_label_height(st, data);
  const float label_px = st.text * (data.panel_cols > 6 ? 0.7f : 0.85f);
  float bottom = min.y;
  for (std::size_t i = 0; i < data.panels.size(); ++i) {
    const GoalPanel& p = data.panels[i];
    const GridLayout& g = layouts[i];
    const float w = g.cell * static_cast<float>(g.cols);
    draw_text(dl, st, {g.origin.x + w / 2, g.origin.y - label}, label_px, kInk, "g = " + p.label, 0.5f);
    draw_grid(dl, st, g, p.values, scale, false);
    // the panel's own goal, outlined in white
    const ImVec2 q = g.cell_min(p.goal.row, p.goal.col);
    dl->AddRect(q, {q.x + g.cell, q.y + g.cell}, col(kBackground), 0, 0, std::max(1.0f, g.cell * 0.15f));
    bottom = std::max(bottom, g.origin.y + g.cell * static_cast<float>(g.rows));
  }
  // what the squares mean
  const float px = st.size(st.text * 0.8f), box = px * 0.9f;
  float x = min.x;
  const float y = bottom + st.size(6);
  dl->AddRectFilled({x, y}, {x + box, y + box}, Rgba{120, 120, 120, 255}.packed());
  dl->AddRect({x, y}, {x + box, y + box}, col(kBackground), 0, 0, std::max(1.5f, box * 0.2f));
  x += box + st.size(5);
  const std::string own = "the panel's own goal g: values of ending there";
  draw_text(dl, st, {x, y - px * 0.1f}, st.text * 0.8f, kInk, own);
  ImFont* font = st.font ? st.font : ImGui::GetFont();
  x += font->CalcTextSizeA(px, FLT_MAX, 0.0f, own.c_str()).x + st.size(18);
  if (!data.panels.empty() && goal_letters_shown(data.panels[0].values)) {
    dl->AddRect({x, y}, {x + box, y + box}, col(kGoal), 0, 0, std::max(1.5f, box * 0.2f));
    x += box + st.size(5);
    draw_text(dl, st, {x, y - px * 0.1f}, st.text * 0.8f, kInk, "the other goals");
  }
}

}  // namespace ta::render

namespace ta::render {

void draw_action_values(ImDrawList* dl, const Style&, const GridLayout& g, const ActionValueData& data, const Scale& scale) {
  for (int r = 0; r < data.rows; ++r)
    for (int c = 0; c < data.cols; ++c) {
      const auto i = static_cast<std::size_t>(r * data.cols + c);
      const ImVec2 a = g.cell_min(r, c), b{a.x + g.cell, a.y + g.cell}, m = g.cell_centre(r, c);
      if (data.kind[i] == CellKind::Wall) {
        dl->AddRectFilled(a, b, kWall.packed());
        continue;
      }
      const double* q = &data.q[i * kActions];
      const ImVec2 corner[4] = {a, {b.x, a.y}, b, {a.x, b.y}};  // top-left, top-right, bottom-right, bottom-left
      for (int k = 0; k < 4; ++k)  // wedge k lies between corners k and k+1: UP, RIGHT, DOWN, LEFT
        dl->AddTriangleFilled(m, corner[k], corner[(k + 1) % 4], scale.color(q[k]).packed());
      dl->AddLine(a, b, Rgba{255, 255, 255, 90}.packed());
      dl->AddLine(corner[1], corner[3], Rgba{255, 255, 255, 90}.packed());
      dl->AddCircleFilled(m, g.cell * 0.18f, scale.color(q[kStay]).packed(), 16);
      dl->AddCircle(m, g.cell * 0.18f, Rgba{255, 255, 255, 160}.packed(), 16, 1.0f);
    }
}

void draw_trajectory(ImDrawList* dl, const Style& st, const GridLayout& g, const std::vector<Cell>& path, Rgba color, bool stopped) {
  if (path.empty()) return;
  for (std::size_t i = 0; i + 1 < path.size(); ++i)
    dl->AddLine(g.cell_centre(path[i].row, path[i].col), g.cell_centre(path[i + 1].row, path[i + 1].col), color.packed(), std::max(st.size(2), g.cell * 0.12f));
  dl->AddCircle(g.cell_centre(path.front().row, path.front().col), g.cell * 0.3f, color.packed(), 20, std::max(st.size(2), g.cell * 0.1f));
  if (stopped) dl->AddCircleFilled(g.cell_centre(path.back().row, path.back().col), g.cell * 0.25f, color.packed(), 20);
}

void draw_boxplot(ImDrawList* dl, const Style& st, ImVec2 min, ImVec2 max, const BoxPlotData& plot, double y0, double y1) {
  const float text = st.text * 0.75f;
  draw_text(dl, st, {(min.x + max.x) / 2, min.y}, st.text, kInk, plot.title, 0.5f);
  const ImVec2 a{min.x + st.size(46), min.y + st.size(st.text) * 1.5f + st.size(12)}, b{max.x - st.size(6), max.y - st.size(46)};
  auto py = [&](double y) { return b.y - static_cast<float>((std::clamp(y, y0, y1) - y0) / (y1 - y0)) * (b.y - a.y); };
  dl->AddRect(a, b, kInk.packed());
  for (double y = std::ceil(y0); y <= y1 + 1e-9; y += 1.0) {
    dl->AddLine({a.x, py(y)}, {b.x, py(y)}, Rgba{225, 225, 225, 255}.packed());
    char buf[16];
    std::snprintf(buf, sizeof buf, "%g", y);
    draw_text(dl, st, {a.x - st.size(4), py(y) - st.size(text) / 2}, text, kInk, buf, 1.0f);
  }
  draw_text(dl, st, {min.x, a.y - st.size(text) * 1.5f}, text, kInk, plot.y_label);
  const float w = (b.x - a.x) / static_cast<float>(std::max<std::size_t>(1, plot.boxes.size()));
  for (std::size_t i = 0; i < plot.boxes.size(); ++i) {
    const Box& bx = plot.boxes[i];
    const float cx = a.x + w * (static_cast<float>(i) + 0.5f), hw = w * 0.3f;
    const ImU32 ink = kInk.packed();
    dl->AddLine({cx, py(bx.whisker_low)}, {cx, py(bx.q1)}, ink);
    dl->AddLine({cx, py(bx.q3)}, {cx, py(bx.whisker_high)}, ink);
    dl->AddLine({cx - hw / 2, py(bx.whisker_low)}, {cx + hw / 2, py(bx.whisker_low)}, ink);
    dl->AddLine({cx - hw / 2, py(bx.whisker_high)}, {cx + hw / 2, py(bx.whisker_high)}, ink);
    dl->AddRectFilled({cx - hw, py(bx.q3)}, {cx + hw, py(bx.q1) + 1}, sample(ColorMap::Viridis, 0.55).packed());
    dl->AddRect({cx - hw, py(bx.q3)}, {cx + hw, py(bx.q1) + 1}, ink);
    dl->AddLine({cx - hw, py(bx.median)}, {cx + hw, py(bx.median)}, Rgba{250, 250, 250, 255}.packed(), st.size(2));
    if (bx.has_optimum) {
      const ImVec2 m{cx, py(bx.optimum)};
      const float r = st.size(4);
      dl->AddQuadFilled({m.x, m.y - r}, {m.x + r, m.y}, {m.x, m.y + r}, {m.x - r, m.y}, kGoal.packed());
    }
    if (bx.failures > 0) {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%zu fail", bx.failures);
      draw_text(dl, st, {cx, a.y + st.size(2)}, text * 0.9f, Rgba{200, 30, 30, 255}, buf, 0.5f);
    }
    // the task's expression under the axis, alternating rows so neighbours do not collide
    draw_text(dl, st, {cx, b.y + st.size(4) + (i % 2) * st.size(text) * 1.1f}, text, kInk, bx.label, 0.5f);
  }
}

void draw_plot(ImDrawList* dl, const Style& st, ImVec2 min, ImVec2 max, const PlotData& plot) {
  const float text = st.text * 0.85f;
  double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
  auto ty = [&](double y) { return plot.log_y ? std::log10(std::max(y, 1e-300)) : y; };
  for (const auto& s : plot.series)
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      const double band = s.band.empty() ? 0.0 : s.band[i];
      x0 = std::min(x0, s.x[i]);
      x1 = std::max(x1, s.x[i]);
      y0 = std::min(y0, ty(s.y[i] - band));
      y1 = std::max(y1, ty(s.y[i] + band));
    }
  if (!(x1 > x0)) x1 = x0 + 1;
  if (!(y1 > y0)) y1 = y0 + 1;
  if (!plot.log_y && y0 > 0 && y0 < 0.3 * y1) y0 = 0;
  draw_text(dl, st, {(min.x + max.x) / 2, min.y}, st.title, kInk, plot.title, 0.5f);
  // the legend: rows of entries between the title and the axes, so no line runs through it
  ImFont* font = st.font ? st.font : ImGui::GetFont();
  const float legend_y = min.y + st.size(st.title) * 1.5f, entry_h = st.size(20);
  std::vector<ImVec2> entry_at;
  {
    float x = min.x + st.size(70), y = legend_y;
    for (const auto& s : plot.series) {
      const float w = st.size(34) + font->CalcTextSizeA(st.size(text), FLT_MAX, 0.0f, s.name.c_str()).x + st.size(18);
      if (x + w > max.x && x > min.x + st.size(70)) {
        x = min.x + st.size(70);
        y += entry_h;
      }
      entry_at.push_back({x, y});
      x += w;
    }
  }
  const float legend_h = plot.series.empty() ? 0.0f : entry_at.back().y - legend_y + entry_h;
  const ImVec2 a{min.x + st.size(70), legend_y + legend_h + st.size(st.text) * 1.6f}, b{max.x - st.size(10), max.y - st.size(48)};
  auto px = [&](double x, double y) {
    return ImVec2{a.x + static_cast<float>((x - x0) / (x1 - x0)) * (b.x - a.x), b.y - static_cast<float>((ty(y) - y0) / (y1 - y0)) * (b.y - a.y)};
  };
  dl->AddRect(a, b, kInk.packed());
  // ticks at round steps (1, 2 or 5 times a power of ten), at most about six per axis
  auto step_of = [](double span) {
    const double raw = span / 5, p = std::pow(10.0, std::floor(std::log10(raw)));
    return raw <= p ? p : raw <= 2 * p ? 2 * p : raw <= 5 * p ? 5 * p : 10 * p;
  };
  const double xs = step_of(x1 - x0), ys = step_of(y1 - y0);
  char buf[32];
  for (double xv = std::ceil(x0 / xs - 1e-9) * xs; xv <= x1 + 1e-9 * xs; xv += xs) {
    const float x = px(xv, plot.log_y ? std::pow(10.0, y0) : y0).x;
    dl->AddLine({x, b.y}, {x, b.y + st.size(4)}, kInk.packed());
    std::snprintf(buf, sizeof buf, "%g", std::abs(xv) < 1e-12 * xs ? 0.0 : xv);
    draw_text(dl, st, {x, b.y + st.size(6)}, text, kInk, buf, 0.5f);
  }
  for (double yv = std::ceil(y0 / ys - 1e-9) * ys; yv <= y1 + 1e-9 * ys; yv += ys) {
    const float y = b.y - static_cast<float>((yv - y0) / (y1 - y0)) * (b.y - a.y);
    dl->AddLine({a.x - st.size(4), y}, {a.x, y}, kInk.packed());
    dl->AddLine({a.x, y}, {b.x, y}, Rgba{225, 225, 225, 255}.packed());
    if (std::abs(yv) < 1e-12 * ys) yv = 0;  // no "-0"
    if (plot.log_y) std::snprintf(buf, sizeof buf, "1e%g", yv);
    else std::snprintf(buf, sizeof buf, std::abs(yv) >= 100000 ? "%.3g" : "%g", yv);
    draw_text(dl, st, {a.x - st.size(6), y - st.size(text) / 2}, text, kInk, buf, 1.0f);
  }
  draw_text(dl, st, {(a.x + b.x) / 2, b.y + st.size(26)}, st.text, kInk, plot.x_label, 0.5f);
  draw_text(dl, st, {min.x, a.y - st.size(st.text) * 1.4f}, st.text, kInk, plot.y_label);
  for (const auto& s : plot.series) {
    if (!s.band.empty())
      for (std::size_t i = 0; i + 1 < s.x.size(); ++i) {
        const ImVec2 p0 = px(s.x[i], s.y[i] + s.band[i]), p1 = px(s.x[i + 1], s.y[i + 1] + s.band[i + 1]);
        const ImVec2 q0 = px(s.x[i], s.y[i] - s.band[i]), q1 = px(s.x[i + 1], s.y[i + 1] - s.band[i + 1]);
        Rgba light = s.color;
        light.a = 60;
        dl->AddQuadFilled(p0, p1, q1, q0, light.packed());
      }
    for (std::size_t i = 0; i + 1 < s.x.size(); ++i) dl->AddLine(px(s.x[i], s.y[i]), px(s.x[i + 1], s.y[i + 1]), s.color.packed(), st.size(2));
    for (std::size_t i = 0; i < s.x.size(); ++i) dl->AddCircleFilled(px(s.x[i], s.y[i]), st.size(3), s.color.packed());
  }
  for (std::size_t i = 0; i < plot.series.size(); ++i) {
    const ImVec2 at = entry_at[i];
    dl->AddLine({at.x, at.y + st.size(8)}, {at.x + st.size(26), at.y + st.size(8)}, plot.series[i].color.packed(), st.size(3));
    draw_text(dl, st, {at.x + st.size(32), at.y}, text, kInk, plot.series[i].name);
  }
}

}  // namespace ta::render

namespace ta::render {


BooleanTableLayout layout_boolean_table(const Style& st, ImVec2 min, ImVec2 max, const LatticeData& data) {
  BooleanTableLayout l;
  const bool more = data.hidden_lower + data.hidden_upper > 0;
  const auto rows = static_cast<float>(data.nodes.size() + data.base_names.size() + (more ? 1 : 0) + 2);
  l.row = std::min(st.size(26), (max.y - min.y) / rows);
  l.first_task_y = min.y + l.row * static_cast<float>(1 + data.base_names.size()) + l.row * 0.6f;
  l.tasks = data.nodes.size();
  // the goal boxes share the width left after the names and the expressions
  float names = st.size(40);
  ImFont* font = st.font ? st.font : ImGui::GetFont();
  for (const auto& n : data.base_names) names = std::max(names, font->CalcTextSizeA(st.size(st.text), FLT_MAX, 0.0f, n.c_str()).x);
  l.bits_x = min.x + names + st.size(14);
  const float room = max.x - l.bits_x - st.size(180);
  const auto goals = static_cast<float>(std::max<std::size_t>(1, data.goal_labels.size()));
  l.pitch = std::max(st.size(5), std::min(l.row * 0.8f, room / goals));
  l.box = l.pitch * 0.85f;
  return l;
}

int BooleanTableLayout::task_at(float y) const {
  if (row <= 0 || y < first_task_y) return -1;
  const auto i = static_cast<std::size_t>((y - first_task_y) / row);
  return i < tasks ? static_cast<int>(i) : -1;
}

float boolean_table_min_width(const LatticeData& data) {
  // names, a readable box per goal (7 px at scale 1) and room for the expressions
  return 120.0f + 7.0f * static_cast<float>(data.goal_labels.size()) + 200.0f;
}

void draw_boolean_table(ImDrawList* dl, const Style& st, ImVec2 min, ImVec2 max, const LatticeData& data) {
  const BooleanTableLayout l = layout_boolean_table(st, min, max, data);
  const float row = l.row;
  const float box = std::min(l.box, row * 0.75f);
  const float bits_w = static_cast<float>(data.goal_labels.size()) * l.pitch;
  ImFont* font = st.font ? st.font : ImGui::GetFont();
  auto bits_row = [&](float y, const std::vector<bool>& bits) {
    for (std::size_t g = 0; g < bits.size(); ++g) {
      const ImVec2 a{l.bits_x + static_cast<float>(g) * l.pitch, y + (row - box) / 2};
      dl->AddRectFilled(a, {a.x + box, a.y + box}, (bits[g] ? kGoal : Rgba{235, 235, 235, 255}).packed());
      if (box >= 6) dl->AddRect(a, {a.x + box, a.y + box}, kInk.packed());
    }
  };
  float y = min.y;
  // the goals' labels, every k-th one where they would collide
  const float label_px = st.size(st.text * 0.8f);
  float widest = 0;
  for (const auto& g : data.goal_labels) widest = std::max(widest, font->CalcTextSizeA(label_px, FLT_MAX, 0.0f, g.c_str()).x);
  const std::size_t every = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil((widest + st.size(4)) / l.pitch)));
  draw_text(dl, st, {min.x, y}, st.text * 0.8f, kInk, "goals:");
  if (every > 1)
    draw_text(dl, st, {l.bits_x + bits_w + st.size(14), y}, st.text * 0.8f, kInk, "(every " + std::to_string(every) + "th goal named)");
  for (std::size_t g = 0; g < data.goal_labels.size(); g += every)
    draw_text(dl, st, {l.bits_x + (static_cast<float>(g) + 0.5f) * l.pitch, y + st.size(st.text) * 1.1f - label_px}, st.text * 0.8f, kInk, data.goal_labels[g], 0.5f);
  y += row;
  // the generators: one row per base task, its goals' bits
  for (std::size_t b = 0; b < data.base_names.size(); ++b) {
    draw_text(dl, st, {min.x, y + (row - st.size(st.text)) / 2}, st.text, kInk, data.base_names[b]);
    if (b < data.base_bits.size()) bits_row(y, data.base_bits[b]);
    y += row;
  }
  y = l.first_task_y;
  dl->AddLine({min.x, y - row * 0.3f}, {max.x, y - row * 0.3f}, kInk.packed());
  for (const auto& n : data.nodes) {
    if (n.highlighted) dl->AddRectFilled({min.x, y}, {max.x, y + row}, Rgba{253, 226, 190, 255}.packed());
    bits_row(y, n.bits);
    draw_text(dl, st, {l.bits_x + bits_w + st.size(14), y + (row - st.size(st.text)) / 2}, st.text, kInk, n.expression);
    y += row;
  }
  if (data.hidden_lower + data.hidden_upper > 0) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "… and %zu more neighbours (%zu below, %zu above)", data.hidden_lower + data.hidden_upper, data.hidden_lower, data.hidden_upper);
    draw_text(dl, st, {l.bits_x, y + (row - st.size(st.text)) / 2}, st.text * 0.9f, kInk, buf);
  }
}

// Hasse labels are read from across a classroom: nearly body text
constexpr float kHasseLabel = 0.95f;

HasseLayout layout_hasse(const Style& st, ImVec2 min, ImVec2 max, const LatticeData& data) {
  int top_rank = 0;
  for (const auto& n : data.nodes) top_rank = std::max(top_rank, n.rank);
  std::vector<int> per_rank(static_cast<std::size_t>(top_rank + 1), 0), slot(data.nodes.size());
  for (std::size_t i = 0; i < data.nodes.size(); ++i) slot[i] = per_rank[static_cast<std::size_t>(data.nodes[i].rank)]++;
  int widest = 1;
  for (int c : per_rank) widest = std::max(widest, c);
  const float level_h = (max.y - min.y) / static_cast<float>(top_rank + 1);
  // room at the right for "… and N more" when neighbours were left out
  const float right = (data.hidden_lower || data.hidden_upper) ? max.x - st.size(110) : max.x;
  const float text = st.size(st.text * kHasseLabel);
  HasseLayout out;
  out.thumb = std::min((right - min.x) / static_cast<float>(widest) * 0.62f, level_h - text * 3.2f);
  out.centre.resize(data.nodes.size());
  for (std::size_t i = 0; i < data.nodes.size(); ++i) {
    const int r = data.nodes[i].rank, k = per_rank[static_cast<std::size_t>(r)];
    // the top of the lattice on top
    out.centre[i] = {min.x + (right - min.x) * (static_cast<float>(slot[i]) + 0.5f) / static_cast<float>(k),
                     max.y - level_h * (static_cast<float>(r) + 0.5f)};
  }
  return out;
}

int HasseLayout::node_at(ImVec2 p, float label_height) const {
  for (std::size_t i = 0; i < centre.size(); ++i)
    if (std::abs(p.x - centre[i].x) <= thumb / 2 && p.y >= centre[i].y - thumb / 2 && p.y <= centre[i].y + thumb / 2 + label_height)
      return static_cast<int>(i);
  return -1;
}

void draw_hasse(ImDrawList* dl, const Style& st, ImVec2 min, ImVec2 max, const LatticeData& data, const Scale& scale) {
  int top_rank = 0;
  for (const auto& n : data.nodes) top_rank = std::max(top_rank, n.rank);
  const float level_h = (max.y - min.y) / static_cast<float>(top_rank + 1);
  const float text = st.size(st.text * kHasseLabel);
  const HasseLayout layout = layout_hasse(st, min, max, data);
  const auto& centre = layout.centre;
  const float thumb = layout.thumb;
  for (auto [lo, hi] : data.edges)
    dl->AddLine({centre[lo].x, centre[lo].y - thumb / 2 - text * 0.2f}, {centre[hi].x, centre[hi].y + thumb / 2 + text * 2.4f},
                Rgba{120, 120, 130, 255}.packed(), st.size(1.2f));
  for (std::size_t i = 0; i < data.nodes.size(); ++i) {
    const LatticeNode& n = data.nodes[i];
    const ImVec2 c = centre[i];
    const GridLayout g = layout_grid({c.x - thumb / 2, c.y - thumb / 2}, {c.x + thumb / 2, c.y + thumb / 2}, n.thumbnail.rows, n.thumbnail.cols);
    draw_grid(dl, st, g, n.thumbnail, scale, false);
    if (n.highlighted)
      dl->AddRect({c.x - thumb / 2 - st.size(4), c.y - thumb / 2 - st.size(4)}, {c.x + thumb / 2 + st.size(4), c.y + thumb / 2 + st.size(4)},
                  Rgba{230, 120, 20, 255}.packed(), 0.0f, 0, st.size(3));
    std::string bits;
    for (bool b : n.bits) bits += b ? '1' : '0';
    const bool short_bits = n.bits.size() <= 12;  // longer bit strings say nothing at a glance
    if (short_bits) draw_text(dl, st, {c.x, c.y + thumb / 2 + text * 0.2f}, st.text * kHasseLabel, kInk, bits, 0.5f);
    draw_text(dl, st, {c.x, c.y + thumb / 2 + text * (short_bits ? 1.2f : 0.2f)}, st.text * kHasseLabel, kInk, n.expression, 0.5f);
  }
  auto more = [&](std::size_t hidden, int rank) {
    if (!hidden) return;
    char buf[64];
    std::snprintf(buf, sizeof buf, "… and %zu more", hidden);
    draw_text(dl, st, {max.x - st.size(4), max.y - level_h * (static_cast<float>(rank) + 0.5f)}, st.text * kHasseLabel, kInk, buf, 1.0f);
  };
  more(data.hidden_lower, 0);
  more(data.hidden_upper, top_rank);
}

}  // namespace ta::render

namespace ta::render {

void draw_at(ImDrawList* dl, const Style& st, ImVec2 origin, ImVec2 size, const DrawFn& draw) {
  const int first_vtx = dl->VtxBuffer.Size;
  const int first_cmd = dl->CmdBuffer.Size;
  // unclipped while drawing at (0, 0), so text outside the window's rectangle is not culled
  dl->PushClipRect({-1e6f, -1e6f}, {1e6f, 1e6f}, false);
  draw(dl, st, size);
  dl->PopClipRect();
  for (int i = first_vtx; i < dl->VtxBuffer.Size; ++i) {
    dl->VtxBuffer[i].pos.x += origin.x;
    dl->VtxBuffer[i].pos.y += origin.y;
  }
  // the commands drawn above get the figure's own rectangle, within the window's
  const ImVec4 win = dl->GetClipRectMin().x <= dl->GetClipRectMax().x
                         ? ImVec4(dl->GetClipRectMin().x, dl->GetClipRectMin().y, dl->GetClipRectMax().x, dl->GetClipRectMax().y)
                         : ImVec4(origin.x, origin.y, origin.x + size.x, origin.y + size.y);
  const ImVec4 clip(std::max(win.x, origin.x), std::max(win.y, origin.y), std::min(win.z, origin.x + size.x), std::min(win.w, origin.y + size.y));
  for (int i = std::max(0, first_cmd - 1); i < dl->CmdBuffer.Size; ++i)
    if (dl->CmdBuffer[i].ClipRect.x <= -1e5f) dl->CmdBuffer[i].ClipRect = clip;
}

}  // namespace ta::render
