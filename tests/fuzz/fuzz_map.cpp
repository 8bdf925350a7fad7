// The map loader: any text loads or is refused with MapError; a loaded map writes back to text that
// loads to the same map.
#include <cstdint>
#include <string>

#include "problem/grid_map.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  ta::GridMap map;
  try {
    map = ta::parse_map(text, "fuzz.map");
  } catch (const ta::MapError&) {
    return 0;
  }
  const std::string written = ta::write_map(map);
  const ta::GridMap again = ta::parse_map(written, "written.map");
  if (ta::write_map(again) != written || again.cells != map.cells || again.goals.size() != map.goals.size() || again.tasks.size() != map.tasks.size()) __builtin_trap();
  return 0;
}
