// Line plots with ± bands, and box plots of returns.
#include "draw.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <string>

namespace ta::render {


void draw_boxplot(ImDrawList* dl, const Style& st, ImVec2 min, ImVec2 max, const BoxPlotData& plot, double y0, double y1) {
  const float text = st.text * 0.75f;
  draw_text(dl, st, {(min.x + max.x) / 2, min.y}, st.text, kInk, plot.title, 0.5f, max.x - min.x);  // smaller rather than cut off
  const ImVec2 a{min.x + st.size(46), min.y + st.size(st.text) * 1.5f + st.size(12)}, b{max.x - st.size(6), max.y - st.size(46)};
  auto py = [&](double y) { return b.y - static_cast<float>((std::clamp(y, y0, y1) - y0) / (y1 - y0)) * (b.y - a.y); };
  dl->AddRect(a, b, kInk.packed());
  const double tick = plot.tick > 0 ? plot.tick : 1.0;
  for (double y = std::ceil(y0 / tick) * tick; y <= y1 + 1e-9; y += tick) {
    dl->AddLine({a.x, py(y)}, {b.x, py(y)}, Rgba{225, 225, 225, 255}.packed());
    char buf[16];
    std::snprintf(buf, sizeof buf, "%g", y);
    draw_text(dl, st, {a.x - st.size(4), py(y) - st.size(text) / 2}, text, kInk, buf, 1.0f);
  }
  draw_text(dl, st, {min.x, a.y - st.size(text) * 1.5f}, text, kInk, plot.y_label);
  if (!plot.note.empty())
    draw_text(dl, st, {(a.x + b.x) / 2, a.y + (b.y - a.y) * 0.4f}, st.text, Rgba{20, 110, 40, 255}, plot.note, 0.5f, (b.x - a.x) * 0.9f);
  const float w = (b.x - a.x) / static_cast<float>(std::max<std::size_t>(1, plot.boxes.size()));
  // labels wider than a box take turns on up to three rows, so neighbours do not collide
  ImFont* font = st.font ? st.font : ImGui::GetFont();
  auto rows_for = [&](float size, auto label_of) {
    float widest = 0;
    for (const Box& bx : plot.boxes) widest = std::max(widest, font->CalcTextSizeA(st.size(size), FLT_MAX, 0.0f, label_of(bx).c_str()).x);
    return std::clamp(static_cast<int>(std::ceil(widest * 1.15f / w)), 1, 3);
  };
  const int label_rows = rows_for(text, [](const Box& bx) { return bx.label; });
  auto failure_text = [&](const Box& bx, bool short_form) {
    return std::to_string(bx.failures) + (short_form ? std::string() : " " + plot.failure_label);
  };
  // the red counts: "3 off" when two rows give it room, else the count alone
  const bool short_failures = rows_for(text * 0.9f, [&](const Box& bx) { return failure_text(bx, false); }) > 2;
  const int failure_rows = rows_for(text * 0.9f, [&](const Box& bx) { return failure_text(bx, short_failures); });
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
      // just above its box's top whisker, inside the plot
      const float line = st.size(text * 0.9f) * 1.1f, row = static_cast<float>(i % static_cast<std::size_t>(failure_rows)) * line;
      const float y = std::clamp(py(bx.whisker_high) - st.size(4) - line * static_cast<float>(failure_rows) + row, a.y + st.size(2) + row, b.y - line);
      const std::string words = failure_text(bx, short_failures);
      const float half = font->CalcTextSizeA(st.size(text * 0.9f), FLT_MAX, 0.0f, words.c_str()).x / 2 + st.size(2);
      draw_text(dl, st, {std::clamp(cx, a.x + half, std::max(a.x + half, b.x - half)), y}, text * 0.9f, Rgba{200, 30, 30, 255}, words, 0.5f);
    }
    // the task's expression under the axis
    draw_text(dl, st, {cx, b.y + st.size(4) + static_cast<float>(i % static_cast<std::size_t>(label_rows)) * st.size(text) * 1.1f}, text, kInk, bx.label, 0.5f);
  }
}

namespace {

// A dashed line from p to q: dashes and gaps of `dash` pixels.
void dashed_line(ImDrawList* dl, ImVec2 p, ImVec2 q, Rgba colour, float dash, float width) {
  const float len = std::hypot(q.x - p.x, q.y - p.y);
  for (float t = 0; t < len; t += 2 * dash) {
    const float e = std::min(len, t + dash);
    dl->AddLine({p.x + (q.x - p.x) * t / len, p.y + (q.y - p.y) * t / len}, {p.x + (q.x - p.x) * e / len, p.y + (q.y - p.y) * e / len}, colour.packed(), width);
  }
}

// The series' bands, lines and points; dashed references last, on top.
template <class ToPixels>
void draw_series(ImDrawList* dl, const Style& st, const PlotData& plot, const ToPixels& px) {
  std::vector<const Series*> order;
  for (const auto& s : plot.series)
    if (!s.dashed) order.push_back(&s);
  for (const auto& s : plot.series)
    if (s.dashed) order.push_back(&s);
  for (const Series* sp : order) {
    const Series& s = *sp;
    if (s.dashed) {
      for (std::size_t i = 0; i + 1 < s.x.size(); ++i) dashed_line(dl, px(s.x[i], s.y[i]), px(s.x[i + 1], s.y[i + 1]), s.color, st.size(7), st.size(2.5f));
      continue;
    }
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
}

}  // namespace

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
  draw_text(dl, st, {(min.x + max.x) / 2, min.y}, st.title, kInk, plot.title, 0.5f, max.x - min.x);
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
  draw_series(dl, st, plot, px);
  for (std::size_t i = 0; i < plot.series.size(); ++i) {
    const ImVec2 at = entry_at[i];
    if (plot.series[i].dashed) dashed_line(dl, {at.x, at.y + st.size(8)}, {at.x + st.size(26), at.y + st.size(8)}, plot.series[i].color, st.size(5), st.size(2.5f));
    else dl->AddLine({at.x, at.y + st.size(8)}, {at.x + st.size(26), at.y + st.size(8)}, plot.series[i].color.packed(), st.size(3));
    draw_text(dl, st, {at.x + st.size(32), at.y}, text, kInk, plot.series[i].name);
  }
}

}  // namespace ta::render
