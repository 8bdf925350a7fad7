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

void draw_text(ImDrawList* dl, const Style& st, ImVec2 pos, float size, Rgba color, const std::string& text, float align_x, float max_width) {
  ImFont* font = st.font ? st.font : ImGui::GetFont();
  float px = st.size(size);
  // measured only when it matters: most texts (cell letters) are drawn every frame, left-aligned
  if (align_x != 0.0f || max_width > 0) {
    float width = font->CalcTextSizeA(px, FLT_MAX, 0.0f, text.c_str()).x;
    if (max_width > 0 && width > max_width) {
      px *= max_width / width;
      width = max_width;
    }
    pos.x -= width * align_x;
  }
  dl->AddText(font, px, {std::floor(pos.x), std::floor(pos.y)}, col(color), text.c_str());
}

void draw_title(ImDrawList* dl, const Style& st, ImVec2 size, const std::string& title) {
  draw_text(dl, st, {size.x / 2, st.size(8)}, st.title, kInk, title, 0.5f, size.x - st.size(16));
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
    double v = scale.lo + (scale.hi - scale.lo) * k / 4;
    if (std::abs(v) < 1e-9 * std::max(1.0, scale.hi - scale.lo)) v = 0;  // a tick at zero, not its round-off (-6.7e-16)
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
float evf_label_height(const Style& st, const EvfGridData& data) {
  if (!data.panels.empty() && data.panels[0].label.empty()) return 0;  // untitled panels (the xy-plane's 121 goals)
  return st.size(st.text * (data.panel_cols > 6 ? 0.7f : 0.85f)) * 1.25f;
}
float evf_legend_height(const Style& st) { return st.size(st.text * 0.8f) * 1.8f; }
}  // namespace

std::vector<GridLayout> layout_evf_grid(const Style& st, ImVec2 min, ImVec2 max, const EvfGridData& data) {
  std::vector<GridLayout> out;
  if (data.panels.empty()) return out;
  const CellGrid& first = data.panels[0].values;
  const float gap = st.size(data.panel_cols > 6 ? 3 : 8), label = evf_label_height(st, data);
  if (data.legend) max.y -= evf_legend_height(st);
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
  if (!layouts.empty() && layouts[0].cell * static_cast<float>(layouts[0].cols) < st.size(16)) {
    // hundreds of goals: a panel per goal would be a few pixels wide; say so instead
    draw_text(dl, st, {(min.x + max.x) / 2, (min.y + max.y) / 2}, st.text, kInk,
              std::to_string(data.panels.size()) + " goals: too many for one panel each at this size (the policy and rewards views show every goal)", 0.5f);
    return;
  }
  const float label = evf_label_height(st, data);
  const float label_px = st.text * (data.panel_cols > 6 ? 0.7f : 0.85f);
  float bottom = min.y;
  for (std::size_t i = 0; i < data.panels.size(); ++i) {
    const GoalPanel& p = data.panels[i];
    const GridLayout& g = layouts[i];
    const float w = g.cell * static_cast<float>(g.cols);
    // a title a little wider than its panel is drawn smaller; one far wider would be unreadable
    // at its panel's width (hundreds of goals): left out
    const std::string title = "g = " + p.label;
    ImFont* font = st.font ? st.font : ImGui::GetFont();
    if (!p.label.empty() && font->CalcTextSizeA(st.size(label_px), FLT_MAX, 0.0f, title.c_str()).x <= 1.5f * (w + st.size(3)))
      draw_text(dl, st, {g.origin.x + w / 2, g.origin.y - label}, label_px, kInk, title, 0.5f, w + st.size(3));
    draw_grid(dl, st, g, p.values, scale, false);
    // the panel's own goal, outlined in white (a panel over all goals has none)
    if (p.goal.row >= 0) {
      const ImVec2 q = g.cell_min(p.goal.row, p.goal.col);
      dl->AddRect(q, {q.x + g.cell, q.y + g.cell}, col(kBackground), 0, 0, std::max(1.0f, g.cell * 0.15f));
    }
    bottom = std::max(bottom, g.origin.y + g.cell * static_cast<float>(g.rows));
  }
  if (!data.legend) return;
  // what the squares mean
  const float px = st.size(st.text * 0.8f), box = px * 0.9f;
  float x = min.x;
  const float y = bottom + st.size(6);
  // the swatch as the panels draw it: a white frame on a cell of the scale's colours
  dl->AddRectFilled({x - box * 0.25f, y - box * 0.25f}, {x + box * 1.25f, y + box * 1.25f}, col(scale.color(scale.lo + 0.25 * (scale.hi - scale.lo))));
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


void draw_evf_set(ImDrawList* dl, const Style& st, ImVec2 min, ImVec2 max, const std::vector<std::pair<std::string, EvfGridData>>& evfs,
                  const Scale& scale, int cols) {
  if (evfs.empty() || cols <= 0) return;
  const int rows = (static_cast<int>(evfs.size()) + cols - 1) / cols;
  const float w = (max.x - min.x) / static_cast<float>(cols), h = (max.y - min.y) / static_cast<float>(rows);
  const float title = st.size(st.text) * 1.5f;
  for (std::size_t i = 0; i < evfs.size(); ++i) {
    const ImVec2 lo{min.x + w * static_cast<float>(static_cast<int>(i) % cols), min.y + h * static_cast<float>(static_cast<int>(i) / cols)};
    draw_text(dl, st, {lo.x + w / 2, lo.y}, st.text, kInk, evfs[i].first, 0.5f);
    draw_evf_grid(dl, st, {lo.x + st.size(6), lo.y + title}, {lo.x + w - st.size(6), lo.y + h - st.size(6)}, evfs[i].second, scale);
  }
}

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

void draw_trajectory(ImDrawList* dl, const Style& st, const GridLayout& g, const std::vector<Cell>& path, Rgba color, bool stopped, bool head) {
  if (path.empty()) return;
  for (std::size_t i = 0; i + 1 < path.size(); ++i)
    dl->AddLine(g.cell_centre(path[i].row, path[i].col), g.cell_centre(path[i + 1].row, path[i + 1].col), color.packed(), std::max(st.size(2), g.cell * 0.12f));
  dl->AddCircle(g.cell_centre(path.front().row, path.front().col), g.cell * 0.3f, color.packed(), 20, std::max(st.size(2), g.cell * 0.1f));
  if (stopped) dl->AddCircleFilled(g.cell_centre(path.back().row, path.back().col), g.cell * 0.25f, color.packed(), 20);
  if (head && !stopped) {
    const ImVec2 c = g.cell_centre(path.back().row, path.back().col);
    dl->AddCircleFilled(c, g.cell * 0.22f, Rgba{255, 255, 255, 255}.packed(), 20);
    dl->AddCircleFilled(c, g.cell * 0.15f, color.packed(), 20);
  }
}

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
