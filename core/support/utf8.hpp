#pragma once
// UTF-8 as the parsers, the map checks and the messages read it.
#include <cstddef>

namespace ta {

// The length of the sequence a lead byte starts: 1 (ASCII) to 4, or 0 for a byte that cannot lead.
inline std::size_t utf8_length(unsigned char lead) {
  return lead < 0x80 ? 1 : (lead >> 5) == 0x6 ? 2 : (lead >> 4) == 0xE ? 3 : (lead >> 3) == 0x1E ? 4 : 0;
}

}  // namespace ta
