#include "problem/map_catalog.hpp"

#include <algorithm>
#include <filesystem>

namespace ta {

std::vector<std::string> shipped_map_names() {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(asset_dir() + "/maps", ec))
    if (entry.path().extension() == ".map") names.push_back(entry.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

GridMap load_shipped_map(const std::string& name) {
  const auto names = shipped_map_names();
  if (std::find(names.begin(), names.end(), name) == names.end()) {
    std::string known;
    for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
    throw MapError(name, 0, 0, "unknown map; shipped maps: " + (known.empty() ? "none found in " + asset_dir() + "/maps" : known));
  }
  return load_map_file(asset_dir() + "/maps/" + name + ".map");
}

}  // namespace ta
