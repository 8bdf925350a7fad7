#pragma once
// Numbers as people read them in messages and figures: 100,000 rather than 100000, sizes in M and GB.
#include <cmath>
#include <cstdio>
#include <string>

namespace ta {

inline std::string thousands(long long n) {
  std::string s = std::to_string(n);
  for (int i = static_cast<int>(s.size()) - 3; i > (n < 0 ? 1 : 0); i -= 3) s.insert(static_cast<std::size_t>(i), ",");
  return s;
}

// Millions, rounded up (a limit's excess never reads as the limit itself): "202 M".
inline std::string millions(double x) { return std::to_string(static_cast<long long>(std::ceil(x / 1e6))) + " M"; }

// Bytes in decimal gigabytes to one decimal: "10.9 GB".
inline std::string gigabytes(double bytes) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f GB", bytes / 1e9);
  return text;
}

}  // namespace ta
