// The model loaders: any bytes load as an EVF model or a game network, or are refused with the
// loader's error; nothing else may escape (no crash, hang or other exception).
#include <cstdint>
#include <vector>

#include "io/evf_file.hpp"
#include "io/network_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::vector<std::uint8_t> bytes(data, data + size);
  try {
    ta::io::parse_evf_model(bytes, "fuzz.npz");
  } catch (const ta::io::ModelFileError&) {
  }
  try {
    ta::io::parse_network(bytes, "fuzz.npz");
  } catch (const ta::io::NetworkFileError&) {
  }
  return 0;
}
