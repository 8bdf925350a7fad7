#include "draw_automaton.hpp"

#include <algorithm>
#include <cmath>
#include <deque>

namespace ta::render {
namespace {

constexpr Rgba kAccept{40, 160, 70, 255}, kReject{210, 40, 50, 255}, kLabelBack{255, 255, 255, 225};

float length(ImVec2 v) { return std::sqrt(v.x * v.x + v.y * v.y); }

// Columns by distance from the initial state; within a column the open states first, then the
// accepting, then the rejecting ones.
std::vector<ImVec2> state_positions(ImVec2 min, ImVec2 max, const AutomatonData& d) {
  std::vector<int> depth(d.states, -1);
  std::deque<std::size_t> queue{d.initial};
  depth[d.initial] = 0;
  while (!queue.empty()) {
    const std::size_t q = queue.front();
    queue.pop_front();
    for (const AutomatonEdge& e : d.edges)
      if (e.from == q && depth[e.to] < 0) depth[e.to] = depth[q] + 1, queue.push_back(e.to);
  }
  int columns = 1;
  for (int& x : depth) columns = std::max(columns, (x = std::max(x, 0)) + 1);
  std::vector<std::vector<std::size_t>> column(static_cast<std::size_t>(columns));
  auto rank = [&d](std::size_t q) { return d.rejecting[q] ? 2 : d.accepting[q] ? 1 : 0; };
  for (int r = 0; r < 3; ++r)
    for (std::size_t q = 0; q < d.states; ++q)
      if (rank(q) == r) column[static_cast<std::size_t>(depth[q])].push_back(q);
  std::vector<ImVec2> at(d.states);
  const float w = (max.x - min.x) / static_cast<float>(columns);
  for (std::size_t c = 0; c < column.size(); ++c) {
    const float h = (max.y - min.y) / static_cast<float>(column[c].size());
    for (std::size_t i = 0; i < column[c].size(); ++i)
      at[column[c][i]] = {min.x + w * (static_cast<float>(c) + 0.5f), min.y + h * (static_cast<float>(i) + 0.5f)};
  }
  return at;
}

void arrow_head(ImDrawList* dl, ImVec2 tip, ImVec2 dir, float size, Rgba color) {
  const ImVec2 n{-dir.y, dir.x};
  dl->AddTriangleFilled(tip, {tip.x - dir.x * size + n.x * size * 0.5f, tip.y - dir.y * size + n.y * size * 0.5f},
                        {tip.x - dir.x * size - n.x * size * 0.5f, tip.y - dir.y * size - n.y * size * 0.5f}, color.packed());
}

void label_at(ImDrawList* dl, const Style& st, ImVec2 centre, const std::string& text, float max_width) {
  ImFont* font = st.font ? st.font : ImGui::GetFont();
  float px = st.size(st.text);
  ImVec2 size = font->CalcTextSizeA(px, FLT_MAX, 0.0f, text.c_str());
  if (size.x > max_width && max_width > 0) size = {max_width, size.y * max_width / size.x};
  const float pad = st.size(2);
  dl->AddRectFilled({centre.x - size.x / 2 - pad, centre.y - size.y / 2 - pad}, {centre.x + size.x / 2 + pad, centre.y + size.y / 2 + pad}, kLabelBack.packed(), st.size(3));
  draw_text(dl, st, {centre.x, centre.y - size.y / 2}, st.text, kInk, text, 0.5f, max_width);
}

float distance_to_segment(ImVec2 p, ImVec2 a, ImVec2 b) {
  const ImVec2 d{b.x - a.x, b.y - a.y};
  const float t = std::clamp(((p.x - a.x) * d.x + (p.y - a.y) * d.y) / std::max(1e-6f, d.x * d.x + d.y * d.y), 0.0f, 1.0f);
  return length({a.x + t * d.x - p.x, a.y + t * d.y - p.y});
}

// An edge between two circles: straight, or bent to one side when the reverse edge exists too
// or another state stands in its way (then bowed away from it).
void draw_edge(ImDrawList* dl, const Style& st, const std::vector<ImVec2>& at, std::size_t from, std::size_t to, float radius, bool reverse,
               const std::string& label, float label_width) {
  const ImVec2 a = at[from], b = at[to];
  const ImVec2 d{b.x - a.x, b.y - a.y};
  const float len = std::max(1.0f, length(d));
  const ImVec2 u{d.x / len, d.y / len}, n{u.y, -u.x};
  float bow = reverse ? radius * 0.8f : 0.0f;
  for (std::size_t k = 0; k < at.size(); ++k) {
    if (k == from || k == to || distance_to_segment(at[k], a, b) > radius * 1.4f) continue;
    const float side = (at[k].x - a.x) * n.x + (at[k].y - a.y) * n.y;  // which side of the line it stands
    bow = (side > 0 ? -1.0f : 1.0f) * radius * 3.0f;
  }
  const ImVec2 mid{(a.x + b.x) / 2 + n.x * bow * 2, (a.y + b.y) / 2 + n.y * bow * 2};  // the control point
  auto toward = [](ImVec2 p, ImVec2 q) {
    const ImVec2 v{q.x - p.x, q.y - p.y};
    const float l = std::max(1e-6f, length(v));
    return ImVec2{v.x / l, v.y / l};
  };
  const ImVec2 u0 = toward(a, mid), u1 = toward(mid, b);
  const ImVec2 p0{a.x + u0.x * radius, a.y + u0.y * radius}, p1{b.x - u1.x * radius, b.y - u1.y * radius};
  const float head = st.size(10);
  const ImVec2 shaft_end{p1.x - u1.x * head * 0.8f, p1.y - u1.y * head * 0.8f};
  if (bow == 0) dl->AddLine(p0, shaft_end, kInk.packed(), st.size(1.6f));
  else dl->AddBezierQuadratic(p0, mid, shaft_end, kInk.packed(), st.size(1.6f), 24);
  arrow_head(dl, p1, u1, head, kInk);
  // a straight edge's label at its middle; a bowed one's nearer its source, clear of the
  // straight edges whose middles it passes
  const float t = bow == 0 || reverse ? 0.5f : 0.3f;
  const float w0 = (1 - t) * (1 - t), w1 = 2 * t * (1 - t), w2 = t * t;
  label_at(dl, st, {w0 * p0.x + w1 * mid.x + w2 * p1.x, w0 * p0.y + w1 * mid.y + w2 * p1.y}, label, label_width);
}

void draw_loop(ImDrawList* dl, const Style& st, ImVec2 c, float radius, const std::string& label, float label_width) {
  const ImVec2 centre{c.x, c.y - radius * 1.25f};
  dl->PathArcTo(centre, radius * 0.6f, 3.14159f * 0.8f, 3.14159f * 2.2f, 24);
  dl->PathStroke(kInk.packed(), 0, st.size(1.6f));
  const ImVec2 tip{centre.x + std::cos(3.14159f * 2.2f) * radius * 0.6f, centre.y + std::sin(3.14159f * 2.2f) * radius * 0.6f};
  arrow_head(dl, tip, {-0.55f, 0.83f}, st.size(8), kInk);
  label_at(dl, st, {c.x, centre.y - radius * 0.6f - st.size(st.text) * 0.7f}, label, label_width);
}

}  // namespace

Rgba automaton_state_color(const AutomatonData& data, std::size_t q) {
  static const Rgba open[] = {{30, 110, 220, 255}, {240, 140, 20, 255}, {150, 60, 200, 255}, {0, 150, 160, 255}, {200, 60, 140, 255}, {120, 90, 40, 255}};
  if (q < data.accepting.size() && data.accepting[q]) return kAccept;
  if (q < data.rejecting.size() && data.rejecting[q]) return kReject;
  std::size_t k = 0;  // the open states, numbered in order
  for (std::size_t i = 0; i < q; ++i) k += !data.accepting[i] && !data.rejecting[i];
  return open[k % 6];
}

void draw_automaton(ImDrawList* dl, const Style& st, ImVec2 min, ImVec2 max, const AutomatonData& d) {
  if (d.states == 0) return;
  const float skills_h = st.size(st.text) * 1.5f * static_cast<float>(std::count_if(d.skills.begin(), d.skills.end(), [](const std::string& s) { return !s.empty(); }) + 1);
  const ImVec2 lo{min.x, min.y + st.size(st.text) * 3}, hi{max.x, std::max(min.y + st.size(60), max.y - skills_h)};
  const std::vector<ImVec2> at = state_positions(lo, hi, d);
  float gap = hi.y - lo.y;
  for (std::size_t i = 0; i < d.states; ++i)
    for (std::size_t j = i + 1; j < d.states; ++j) gap = std::min(gap, length({at[i].x - at[j].x, at[i].y - at[j].y}));
  const float radius = std::clamp(gap * 0.16f, st.size(12), st.size(30));
  for (const AutomatonEdge& e : d.edges) {
    if (e.from == e.to) {
      draw_loop(dl, st, at[e.from], radius, e.label, gap * 0.9f);
      continue;
    }
    const bool reverse = std::any_of(d.edges.begin(), d.edges.end(), [&e](const AutomatonEdge& o) { return o.from == e.to && o.to == e.from; });
    draw_edge(dl, st, at, e.from, e.to, radius, reverse, e.label, gap * 0.8f);
  }
  // the initial state's arrow in
  const ImVec2 q0 = at[d.initial];
  dl->AddLine({q0.x - radius * 2.2f, q0.y}, {q0.x - radius - st.size(6), q0.y}, kInk.packed(), st.size(1.6f));
  arrow_head(dl, {q0.x - radius, q0.y}, {1, 0}, st.size(10), kInk);
  for (std::size_t q = 0; q < d.states; ++q) {
    const Rgba c = automaton_state_color(d, q);
    const bool lit = std::find(d.lit.begin(), d.lit.end(), q) != d.lit.end();
    dl->AddCircleFilled(at[q], radius, lit ? c.packed() : Rgba{255, 255, 255, 255}.packed(), 32);
    dl->AddCircle(at[q], radius, c.packed(), 32, st.size(lit ? 4.0f : 2.5f));
    if (d.accepting[q]) dl->AddCircle(at[q], radius * 0.8f, c.packed(), 32, st.size(2));
    const std::string name = "q" + std::to_string(q);
    draw_text(dl, st, {at[q].x, at[q].y - st.size(st.text) * 0.6f}, st.text, lit ? Rgba{255, 255, 255, 255} : kInk, name, 0.5f);
    const char* what = d.accepting[q] ? "success" : d.rejecting[q] ? "failure" : nullptr;
    if (what) draw_text(dl, st, {at[q].x, at[q].y + radius + st.size(3)}, st.text * 0.9f, c, what, 0.5f);
  }
  float y = max.y - skills_h + st.size(6);
  draw_text(dl, st, {min.x + st.size(8), y}, st.text, kInk, "skills (the Boolean task composed in each state):");
  for (std::size_t q = 0; q < d.skills.size(); ++q) {
    if (d.skills[q].empty()) continue;
    y += st.size(st.text) * 1.5f;
    dl->AddCircleFilled({min.x + st.size(16), y + st.size(st.text) * 0.55f}, st.size(5), automaton_state_color(d, q).packed(), 12);
    draw_text(dl, st, {min.x + st.size(28), y}, st.text, kInk, "q" + std::to_string(q) + ": " + d.skills[q], 0.0f, max.x - min.x - st.size(36));
  }
}

Figure automaton_figure(const AutomatonData& data, const std::string& title) {
  Figure f;
  f.name = "automaton";
  f.width = std::clamp(260 * static_cast<int>(data.states) + 120, 700, 1500);
  f.height = 560;
  f.min_width = 480;
  f.min_height = 360;
  f.draw = [=](ImDrawList* dl, const Style& st, ImVec2 size) {
    draw_title(dl, st, size, title);
    draw_automaton(dl, st, {st.size(24), st.size(st.title) * 2}, {size.x - st.size(24), size.y - st.size(8)}, data);
  };
  return f;
}

Figure temporal_figure(const std::string& name, const std::string& title, const Panel& map, const Scale& scale, const AutomatonData& automaton,
                       const std::vector<std::string>& notes) {
  Figure f;
  f.name = name;
  f.width = 1500;
  f.height = 760;
  f.min_width = 560;
  f.min_height = 560;
  const int rows = map.grid.rows, cols = map.grid.cols;
  const float notes_h = 1.5f * static_cast<float>(notes.size()) + 0.5f;  // in text lines
  // the map with its notes beside the automaton, or above it in a view taller than wide
  struct Parts {
    ImVec2 map_size, notes_at, automaton_min, automaton_max;
    float notes_w;
  };
  auto parts = [=](const Style& st, ImVec2 size) {
    const float top = st.size(st.title) * 1.8f, line = st.size(st.text);
    if (size.x >= 1.3f * size.y) {
      const float split = size.x * 0.52f;
      return Parts{{split, size.y - top - notes_h * line}, {st.size(16), size.y - notes_h * line}, {split, top}, {size.x - st.size(16), size.y - st.size(8)}, split - st.size(24)};
    }
    const float split = top + (size.y - top) * 0.58f;
    return Parts{{size.x, split - top - notes_h * line}, {st.size(16), split - notes_h * line}, {st.size(16), split}, {size.x - st.size(16), size.y - st.size(8)}, size.x - st.size(32)};
  };
  f.draw = [=](ImDrawList* dl, const Style& st, ImVec2 size) {
    draw_title(dl, st, size, title);
    const Parts p = parts(st, size);
    const float top = st.size(st.title) * 1.8f, line = st.size(st.text);
    draw_panel_row(dl, st, p.map_size, "", {map}, scale, "V*", {0, top});
    float y = p.notes_at.y;
    for (const std::string& n : notes) draw_text(dl, st, {p.notes_at.x, y}, st.text, kInk, n, 0.0f, p.notes_w), y += 1.5f * line;
    draw_automaton(dl, st, p.automaton_min, p.automaton_max, automaton);
  };
  f.grid = [=](const Style& st, ImVec2 size) {
    const float top = st.size(st.title) * 1.8f;
    return panel_row_grid(st, parts(st, size).map_size, 1, 0, rows, cols, {0, top});
  };
  f.colors = scale;
  return f;
}

}  // namespace ta::render
