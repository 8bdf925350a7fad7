#include "test_paths.hpp"

namespace ta::test {

std::string test_data_dir() { return TASKALGEBRA_TEST_DATA; }
std::string cli_path() { return TASKALGEBRA_CLI; }

}  // namespace ta::test
