#include "network_set_file.hpp"

#include <cmath>
#include <filesystem>

#include "extended_dqn.hpp"
#include "map_catalog.hpp"

namespace ta::io {

std::vector<std::string> shipped_network_paths(game::Setting setting) {
  const std::string dir = asset_dir() + "/networks/" + game::setting_name(setting) + "/";
  return {dir + "Blue.npz", dir + "Purple.npz", dir + "Square.npz", dir + "SUP.npz"};
}

dqn::NetworkSet load_network_set(game::Setting setting, const std::vector<std::string>& paths) {
  std::vector<dqn::NamedNetwork> nets;
  RewardSpec values = game::reward_spec_of(setting);
  const dqn::DqnOptions defaults = dqn::DqnOptions::cpu(setting);
  std::string first;
  for (const std::string& path : paths) {
    if (!std::filesystem::exists(path)) throw NetworkFileError(path, "no such file");
    SavedNetwork s = load_network(path);
    if (s.meta.setting != game::setting_name(setting)) throw NetworkFileError(path, "a network of the " + s.meta.setting + " setting, not " + game::setting_name(setting));
    const double gamma = s.meta.gamma.value_or(defaults.gamma), wrong = s.meta.wrong_goal_reward.value_or(defaults.wrong_goal_reward);
    if (first.empty()) {
      first = path;
      values.gamma = gamma;
      values.rbar_min = wrong;
    } else if (gamma != values.gamma || wrong != values.rbar_min) {
      throw NetworkFileError(path, "its values are in other rewards (gamma, wrong-goal reward) than " + first + "'s: they do not compose");
    }
    nets.push_back({s.meta.task, std::move(s.network), s.meta.goals});
  }
  try {
    return dqn::NetworkSet(setting, std::move(nets), values);
  } catch (const std::invalid_argument& e) {
    throw NetworkFileError("the " + std::to_string(paths.size()) + " networks given", e.what());
  }
}

}  // namespace ta::io
