// The .npz decoder: any bytes decode or are refused with NpzError; what decodes encodes and
// decodes to the same arrays.
#include <cstdint>
#include <vector>

#include "io/npz.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::vector<std::uint8_t> bytes(data, data + size);
  ta::io::NpzArchive a;
  try {
    a = ta::io::decode_npz(bytes);
    ta::io::decode_npz(bytes, {{"meta", 1u << 16}, {"Q", 1u << 16}});
  } catch (const ta::io::NpzError&) {
    return 0;
  }
  const ta::io::NpzArchive b = ta::io::decode_npz(ta::io::encode_npz(a));
  if (b.size() != a.size()) __builtin_trap();
  for (const auto& [name, x] : a) {
    const ta::io::NpyArray& y = b.at(name);
    if (x.descr != y.descr || x.shape != y.shape || x.data != y.data) __builtin_trap();
    if (x.descr.rfind("<U", 0) == 0 && x.shape.empty()) x.as_unicode();
  }
  return 0;
}
