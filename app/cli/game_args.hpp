#pragma once
// Arguments the game's commands share: a setting, a board cell, a task.
#include <string>

#include "cli_common.hpp"
#include "game_env.hpp"

namespace ta::cli {

game::Setting setting_from(const std::string& name);  // UsageError listing the settings
Cell parse_cell(const std::string& text);              // 'row,col' of a free cell, else UsageError
GoalSet task_goals(const std::string& task);           // an expression over the names; SUP: all objects

}  // namespace ta::cli
