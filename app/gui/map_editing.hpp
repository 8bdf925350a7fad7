#pragma once
// What a click on the map view edits: a tool of the Domain panel (walls, goals) or the goals of
// a base task (Base tasks panel); none: clicks pick goals.
#include <cstddef>

namespace ta::app {

enum class EditTool { None, Wall, Goal, AssignGoals };

struct MapEditing {
  EditTool tool = EditTool::None;
  std::size_t base = 0;  // the base task AssignGoals edits
  bool operator==(const MapEditing&) const = default;
};

}  // namespace ta::app
