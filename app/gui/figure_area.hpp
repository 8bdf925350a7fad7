#pragma once
// A figure in a panel: scaled to the room it has (text grows with the view, a figure below its
// readable size scrolls), and the mouse mapped back to what is under it.
#include <optional>

#include "session.hpp"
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
  // Draws f in `avail`; interactive: reports clicks and shows the value under the mouse.
  FigureInput draw(const ViewFigure& f, ImVec2 avail, bool interactive, const Session& s, const UiContext& ui);
  // The style the figure was last drawn with (its text scale), for mapping clicks in tests.
  const render::Style& style() const { return style_; }

 private:
  FigureInput input(const ViewFigure& f, ImVec2 origin, ImVec2 size, const Session& s);
  render::Style style_;
  Cell last_drag_{-1, -1};
};

}  // namespace ta::app
