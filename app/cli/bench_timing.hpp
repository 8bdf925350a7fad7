#pragma once
// The benchmarks' clock: the median of repeated runs of a piece of work.
#include <algorithm>
#include <chrono>
#include <vector>

namespace ta::cli {

template <class F>
double median_seconds(int runs, F&& f) {
  std::vector<double> t;
  for (int i = 0; i < runs; ++i) {
    const auto start = std::chrono::steady_clock::now();
    f();
    t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

}  // namespace ta::cli
