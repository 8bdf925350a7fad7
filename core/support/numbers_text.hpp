#pragma once
// Whole numbers as people read them in messages and figures: 100,000 rather than 100000.
#include <string>

namespace ta {

inline std::string thousands(long long n) {
  std::string s = std::to_string(n);
  for (int i = static_cast<int>(s.size()) - 3; i > (n < 0 ? 1 : 0); i -= 3) s.insert(static_cast<std::size_t>(i), ",");
  return s;
}

}  // namespace ta
