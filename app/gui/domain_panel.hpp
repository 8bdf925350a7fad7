#pragma once
// The Domain panel: the map, the edit tools and the reward settings being edited.
#include "commands.hpp"
#include "ui_context.hpp"

namespace ta::app {

struct DomainPanel {
  WorldSettings edit;  // applied with Apply settings

  void draw(const MapContent& s, const MapEditing& e, const UiContext& ui, Commands& out);
};

}  // namespace ta::app
