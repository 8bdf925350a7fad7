#pragma once
// The Compose panel: the expression being typed, its error with a caret, operator and name
// buttons, the picked goals' minimal expression and the history.
#include <string>

#include "commands.hpp"
#include "ui_context.hpp"

namespace ta::app {

struct ComposePanel {
  std::string text;  // the field; composed on Enter or Compose

  void draw(const MapContent& s, const UiContext& ui, Commands& out);
};

}  // namespace ta::app
