#pragma once
// Where the shipped assets are (maps, fonts, networks): $TASKALGEBRA_ASSETS, else the source tree's assets/.
#include <string>

namespace ta {

std::string asset_dir();

}  // namespace ta
