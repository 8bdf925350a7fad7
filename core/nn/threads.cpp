#include "nn/threads.hpp"

#include <algorithm>
#include <atomic>
#ifdef _OPENMP
#include <omp.h>
#endif

#include "nn/kernels.hpp"

namespace ta::nn {
namespace {
std::atomic<int> g_threads{1};
}

void set_threads(int threads) { g_threads = std::clamp(threads, 1, 64); }
int threads() { return g_threads; }

void apply_threads() {
  set_kernel_threads(g_threads);
#ifdef _OPENMP
  omp_set_num_threads(g_threads);
#endif
}

}  // namespace ta::nn
