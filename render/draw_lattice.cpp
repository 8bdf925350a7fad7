// The Boolean table and the Hasse diagram of a task lattice.
#include "draw.hpp"

#include <algorithm>
#include <cmath>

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
  // a third of each level is left between the rows, so the edges between them can be followed
  out.thumb = std::min((right - min.x) / static_cast<float>(widest) * 0.62f, level_h * 0.7f - text * 3.2f);
  out.centre.resize(data.nodes.size());
  for (int k : per_rank) out.spacing.push_back((right - min.x) / static_cast<float>(std::max(1, k)));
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
  // a node without a thumbnail (an order-theory example) is its label in a box
  const float box_h = text * 1.5f;
  auto labelled = [&](std::size_t i) { return data.nodes[i].thumbnail.rows == 0; };
  auto top = [&](std::size_t i) { return labelled(i) ? centre[i].y - box_h / 2 : centre[i].y - thumb / 2 - text * 0.2f; };
  auto bottom = [&](std::size_t i) { return labelled(i) ? centre[i].y + box_h / 2 : centre[i].y + thumb / 2 + text * 2.4f; };
  for (auto [lo, hi] : data.edges)
    dl->AddLine({centre[lo].x, top(lo)}, {centre[hi].x, bottom(hi)}, Rgba{120, 120, 130, 255}.packed(), st.size(1.2f));
  ImFont* font = st.font ? st.font : ImGui::GetFont();
  for (std::size_t i = 0; i < data.nodes.size(); ++i) {
    const LatticeNode& n = data.nodes[i];
    const ImVec2 c = centre[i];
    if (labelled(i)) {
      const float w = font->CalcTextSizeA(text, FLT_MAX, 0.0f, n.expression.c_str()).x + text;
      dl->AddRectFilled({c.x - w / 2, c.y - box_h / 2}, {c.x + w / 2, c.y + box_h / 2}, Rgba{235, 240, 250, 255}.packed(), text * 0.3f);
      dl->AddRect({c.x - w / 2, c.y - box_h / 2}, {c.x + w / 2, c.y + box_h / 2}, kInk.packed(), text * 0.3f, 0, st.size(1.2f));
      draw_text(dl, st, {c.x, c.y - text * 0.55f}, st.text * kHasseLabel, kInk, n.expression, 0.5f);
      continue;
    }
    const GridLayout g = layout_grid({c.x - thumb / 2, c.y - thumb / 2}, {c.x + thumb / 2, c.y + thumb / 2}, n.thumbnail.rows, n.thumbnail.cols);
    draw_grid(dl, st, g, n.thumbnail, scale, false);
    if (n.highlighted)
      dl->AddRect({c.x - thumb / 2 - st.size(4), c.y - thumb / 2 - st.size(4)}, {c.x + thumb / 2 + st.size(4), c.y + thumb / 2 + st.size(4)},
                  Rgba{230, 120, 20, 255}.packed(), 0.0f, 0, st.size(3));
    std::string bits;
    for (bool b : n.bits) bits += b ? '1' : '0';
    const bool short_bits = n.bits.size() <= 12;  // longer bit strings say nothing at a glance
    // a label never wider than the room beside its neighbours: drawn smaller rather than overlapping
    const float room = layout.room(data.nodes[i].rank);
    if (short_bits) draw_text(dl, st, {c.x, c.y + thumb / 2 + text * 0.2f}, st.text * kHasseLabel, kInk, bits, 0.5f, room);
    draw_text(dl, st, {c.x, c.y + thumb / 2 + text * (short_bits ? 1.2f : 0.2f)}, st.text * kHasseLabel, kInk, n.expression, 0.5f, room);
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
