#pragma once
// Arguments the game's commands share: a setting, a board cell, a task.
#include <string>

#include "cli_common.hpp"
#include "game/game_env.hpp"
#include "io/network_file.hpp"
#include "dqn/network_set.hpp"

namespace ta::cli {

game::Setting setting_from(const std::string& name);  // UsageError listing the settings
Cell parse_cell(const std::string& text, const std::string& option = "--state");  // a free cell 'row,col', else UsageError naming the option
GoalSet task_goals(const std::string& task);           // an expression over the names; SUP: all objects
// Runs f, a network file's problem becoming a UsageError (exit 2, the file and problem named).
template <class F>
auto file_errors_are_usage(F&& f) {
  try {
    return f();
  } catch (const io::NetworkFileError& e) {
    throw UsageError(e.what());
  }
}
// The networks of --load, or the setting's shipped ones; a file's problem is a UsageError.
dqn::NetworkSet game_networks(game::Setting setting, const std::vector<std::string>& load);

}  // namespace ta::cli
