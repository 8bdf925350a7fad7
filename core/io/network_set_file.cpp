#include "io/network_set_file.hpp"

#include <cmath>
#include <filesystem>

#include "algebra/task_lattice.hpp"
#include "dqn/extended_dqn.hpp"
#include "support/asset_dir.hpp"

namespace ta::io {

std::vector<std::string> shipped_network_paths(game::Setting setting) {
  const std::string dir = asset_dir() + "/networks/" + game::setting_name(setting) + "/";
  return {dir + "Blue.npz", dir + "Purple.npz", dir + "Square.npz", dir + "SUP.npz"};
}

LoadedNetworks load_networks(game::Setting setting, const std::vector<std::string>& paths) {
  // counted before a file is read: 300 files were 3.5 GB loaded before the set refused them
  if (paths.size() > kMaxBaseTasks + 1)
    throw NetworkFileError(paths[kMaxBaseTasks + 1], std::to_string(paths.size()) + " network files given: a set holds at most " + std::to_string(kMaxBaseTasks + 1) +
                                                         " (" + std::to_string(kMaxBaseTasks) + " base networks and SUP)");
  LoadedNetworks out;
  out.values = game::reward_spec_of(setting);
  const dqn::DqnOptions defaults = dqn::DqnOptions::cpu(setting);
  std::string first;
  for (const std::string& path : paths) {
    if (!std::filesystem::exists(path)) throw NetworkFileError(path, "no such file");
    SavedNetwork s = load_network(path);
    if (s.meta.setting != game::setting_name(setting)) throw NetworkFileError(path, "a network of the " + s.meta.setting + " setting, not " + game::setting_name(setting));
    const double gamma = s.meta.gamma.value_or(defaults.gamma), wrong = s.meta.wrong_goal_reward.value_or(defaults.wrong_goal_reward);
    if (first.empty()) {
      first = path;
      out.values.gamma = gamma;
      out.values.rbar_min = wrong;
    } else if (gamma != out.values.gamma || wrong != out.values.rbar_min) {
      throw NetworkFileError(path, "its values are in other rewards (gamma, wrong-goal reward) than " + first + "'s: they do not compose");
    }
    out.nets.push_back({s.meta.task, std::move(s.network), s.meta.goals});
    out.metas.push_back(std::move(s.meta));
  }
  return out;
}

dqn::NetworkSet network_set_of(game::Setting setting, LoadedNetworks loaded) {
  const std::size_t n = loaded.nets.size();
  try {
    return dqn::NetworkSet(setting, std::move(loaded.nets), loaded.values);
  } catch (const std::invalid_argument& e) {
    throw NetworkFileError("the " + std::to_string(n) + " networks given", e.what());
  }
}

dqn::NetworkSet load_network_set(game::Setting setting, const std::vector<std::string>& paths) {
  return network_set_of(setting, load_networks(setting, paths));
}

}  // namespace ta::io
