#pragma once
// Finds the shipped maps: $TASKALGEBRA_ASSETS/maps, else the source tree's assets/maps.
#include <string>
#include <vector>

#include "grid_map.hpp"

namespace ta {

std::string asset_dir();
std::vector<std::string> shipped_map_names();
// Loads a shipped map by name; an unknown name is a MapError that lists the known ones.
GridMap load_shipped_map(const std::string& name);

}  // namespace ta
