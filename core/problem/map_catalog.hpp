#pragma once
// The shipped maps, in asset_dir()/maps.
#include <string>
#include <vector>

#include "support/asset_dir.hpp"
#include "problem/grid_map.hpp"

namespace ta {

std::vector<std::string> shipped_map_names();
// Loads a shipped map by name; an unknown name is a MapError that lists the known ones.
GridMap load_shipped_map(const std::string& name);

}  // namespace ta
