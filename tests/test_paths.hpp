#pragma once
// Where the tests find their data and the CLI they run (one file holds the paths, so moving the
// tree recompiles it alone).
#include <string>

namespace ta::test {

std::string test_data_dir();
std::string cli_path();

}  // namespace ta::test
