#include "game_args.hpp"

#include <sstream>

#include "game/board.hpp"
#include "io/network_set_file.hpp"
#include "game/objects.hpp"

namespace ta::cli {

game::Setting setting_from(const std::string& name) {
  const auto v = game::parse_setting(name);
  if (!v) throw UsageError("unknown setting '" + name + "'; settings: dsp, discounted, relaxed");
  return *v;
}

Cell parse_cell(const std::string& text, const std::string& option) {
  int r = -1, c = -1;
  char comma = 0;
  std::istringstream in(text);
  if (!(in >> r >> comma >> c) || comma != ',' || !in.eof() || game::is_wall({r, c}))
    throw UsageError(option + " '" + text + "' is not a free cell 'row,col' of the 10 x 10 board (rows and columns 1-8, not a wall)");
  return {r, c};
}

GoalSet task_goals(const std::string& task) { return task == "SUP" ? GoalSet(game::kObjects, true) : game::desired_objects(game::parse_game_task(task)); }

dqn::NetworkSet game_networks(game::Setting setting, const std::vector<std::string>& load) {
  return file_errors_are_usage([&] { return io::load_network_set(setting, load.empty() ? io::shipped_network_paths(setting) : load); });
}

}  // namespace ta::cli
