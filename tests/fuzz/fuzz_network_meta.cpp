// Network files whose meta JSON is the input (the tensors a tiny network's): any meta loads or is
// refused with NetworkFileError. The meta's architecture once aborted GCC builds with a double
// free; tests/test_network_meta.cpp runs the same construct under GCC.
#include <cstdint>
#include <string>

#include "io/network_file.hpp"
#include "network_meta_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string meta(reinterpret_cast<const char*>(data), size);
  try {
    (void)ta::io::parse_network(ta::fuzz::network_file_with_meta(meta), "fuzz.npz");
  } catch (const ta::io::NetworkFileError&) {
  }
  return 0;
}
