#include "figure_area.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace ta::app {
namespace {

// Text grows with the view, with --ui-scale and in presentation, but not past the size at which
// the figure would need more room than the view has; never below 0.8 times --ui-scale (a figure
// that needs more room at that size scrolls).
float figure_text_scale(const ViewFigure& f, ImVec2 avail, const UiContext& ui) {
  const float wanted = ui.ui_scale * (ui.presenting ? kPresentTextScale : 1.0f) * std::clamp(std::min(avail.x / 1100.0f, avail.y / 760.0f), 0.8f, 1.8f);
  float fits = wanted;
  if (f.min_width > 0) fits = std::min(fits, avail.x / static_cast<float>(f.min_width));
  if (f.min_height > 0) fits = std::min(fits, avail.y / static_cast<float>(f.min_height));
  return std::max(fits, 0.8f * ui.ui_scale);
}

}  // namespace

FigureInput FigureArea::draw(const ViewFigure& f, ImVec2 avail, bool interactive, const CellTip& tip, const UiContext& ui) {
  if (avail.x < 50 || avail.y < 50) return {};
  render::Style st;
  st.font = ui.figure_font;
  st.scale = figure_text_scale(f, avail, ui);
  // laid out for the whole area at that text size (a figure that needs more room scrolls), or at
  // its own proportions as large as fits, its text no smaller than the view's
  ImVec2 size{std::floor(std::max(avail.x, f.min_width * st.scale)), std::floor(std::max(avail.y, f.min_height * st.scale))};
  if (f.keep_aspect) {
    const float k = std::min(avail.x / static_cast<float>(f.width), avail.y / static_cast<float>(f.height));
    size = {std::floor(static_cast<float>(f.width) * k), std::floor(static_cast<float>(f.height) * k)};
    st.scale = std::clamp(st.scale, k, 1.4f * k);
  }
  const bool scroll = size.x > avail.x || size.y > avail.y;
  if (scroll) ImGui::BeginChild("figure-scroll", avail, false, ImGuiWindowFlags_HorizontalScrollbar);
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddRectFilled(origin, {origin.x + size.x, origin.y + size.y}, IM_COL32_WHITE);
  render::draw_at(dl, st, origin, size, f.draw);
  ImGui::SetCursorScreenPos(origin);
  ImGui::InvisibleButton("figure", size);
  ui.remember("figure");
  style_ = st;
  const FigureInput in = interactive ? input(f, origin, size, tip) : FigureInput{};
  if (scroll) ImGui::EndChild();
  return in;
}

FigureInput FigureArea::input(const ViewFigure& f, ImVec2 origin, ImVec2 size, const CellTip& tip) {
  FigureInput out;
  const ImVec2 m = ImGui::GetIO().MousePos;
  const ImVec2 local{m.x - origin.x, m.y - origin.y};
  if (f.grid && ImGui::IsItemHovered()) {
    const render::GridLayout g = f.grid(style_, size);
    const Cell c{static_cast<int>(std::floor((local.y - g.origin.y) / g.cell)), static_cast<int>(std::floor((local.x - g.origin.x) / g.cell))};
    if (c.row >= 0 && c.col >= 0 && c.row < g.rows && c.col < g.cols) {
      if (ImGui::IsMouseClicked(0) || (ImGui::IsMouseDown(0) && !(c == last_drag_))) {
        out.drag = !ImGui::IsMouseClicked(0);
        out.cell = c;
        last_drag_ = c;
      }
      if (tip)
        if (const std::string t = tip(c); !t.empty()) ImGui::SetTooltip("%s", t.c_str());
    }
  }
  if ((f.hasse || f.table_row) && ImGui::IsItemClicked(0))
    out.node = f.hasse ? f.hasse(style_, size).node_at(local, style_.size(style_.text) * 2.4f) : f.table_row(style_, size, local.y);
  return out;
}

void begin_view_window(const UiContext& ui) {
  if (!ui.presenting) {
    ImGui::Begin("View");
    return;
  }
  // a window of its own name, so the View panel's place in the layout is kept for afterwards
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(vp->Pos);
  ImGui::SetNextWindowSize(vp->Size);
  ImGui::Begin("Presentation", nullptr, ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBringToFrontOnFocus);
  ImGui::SetWindowFontScale(kPresentTextScale);
}

FigureArea::CellTip value_tip(const MapContent& s) {
  return [&s](Cell c) -> std::string {
    const int state = s.world()->domain.state_at(c);
    const Evf* e = s.composed();
    if (!e || state < 0) return "";
    char buf[64];
    std::snprintf(buf, sizeof buf, "cell %d,%d   V = %.4g", c.row, c.col, e->values()[static_cast<std::size_t>(state)]);
    return buf;
  };
}

}  // namespace ta::app
