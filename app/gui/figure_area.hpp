#pragma once
// A figure in a panel: scaled to the room it has (text grows with the view, a figure below its
// readable size scrolls), and the mouse mapped back to what is under it.
#include <functional>
#include <optional>
#include <string>

#include "map_content.hpp"
#include "ui_context.hpp"
#include "views.hpp"

namespace ta::app {

struct FigureInput {
  std::optional<Cell> cell;  // a grid cell clicked, or entered while dragging
  bool drag = false;
  int node = -1;             // a lattice node or table row clicked
};

class FigureArea {
 public:
  // What the tooltip says of a grid cell under the mouse ("" for none).
  using CellTip = std::function<std::string(Cell)>;
  // Draws f in `avail`; interactive: reports clicks and shows `tip` of the cell under the mouse.
  FigureInput draw(const ViewFigure& f, ImVec2 avail, bool interactive, const CellTip& tip, const UiContext& ui);
  // The style the figure was last drawn with (its text scale), for mapping clicks in tests.
  const render::Style& style() const { return style_; }

 private:
  FigureInput input(const ViewFigure& f, ImVec2 origin, ImVec2 size, const CellTip& tip);
  render::Style style_;
  Cell last_drag_{-1, -1};
};

// Begins the View panel's window: its slot of the layout, or in presentation the whole window,
// undecorated, its text kPresentTextScale times larger.
void begin_view_window(const UiContext& ui);

// The map views' tooltip: the composed task's value at the cell.
FigureArea::CellTip value_tip(const MapContent& s);

}  // namespace ta::app
