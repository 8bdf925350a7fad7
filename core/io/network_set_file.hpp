#pragma once
// A setting's base networks from .npz files (by default the shipped ones under
// assets/networks/SETTING/: Blue, Purple, Square and SUP) as one composable NetworkSet.
#include <string>
#include <vector>

#include "io/network_file.hpp"
#include "dqn/network_set.hpp"

namespace ta::io {

// The shipped networks' files of a setting (they need not exist).
std::vector<std::string> shipped_network_paths(game::Setting setting);
// The files' networks, each read once, with their metas and the rewards their values are in.
struct LoadedNetworks {
  std::vector<dqn::NamedNetwork> nets;
  std::vector<NetworkMeta> metas;
  RewardSpec values;
};
// Loads every file; each must be of the setting, and their values' rewards must agree (a file
// without them has the CPU defaults'). Throws NetworkFileError naming the file.
LoadedNetworks load_networks(game::Setting setting, const std::vector<std::string>& paths);
// The same as one set (it also needs a SUP network and one other; else NetworkFileError).
dqn::NetworkSet network_set_of(game::Setting setting, LoadedNetworks loaded);
dqn::NetworkSet load_network_set(game::Setting setting, const std::vector<std::string>& paths);

}  // namespace ta::io
