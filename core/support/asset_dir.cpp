#include "support/asset_dir.hpp"

#include <cstdlib>

// the one file that knows the source tree's place (its compile definition), so moving the tree
// recompiles this file alone
#ifndef TASKALGEBRA_ASSET_DIR
#define TASKALGEBRA_ASSET_DIR "assets"
#endif

namespace ta {

std::string asset_dir() {
  if (const char* env = std::getenv("TASKALGEBRA_ASSETS"); env && *env) return env;
  return TASKALGEBRA_ASSET_DIR;
}

}  // namespace ta
