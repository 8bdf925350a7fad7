#include "nn/threads.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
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

void parallel_for(int count, const std::function<void(int)>& body) {
  std::exception_ptr failure;
  std::mutex failure_lock;
#pragma omp parallel for schedule(static) num_threads(g_threads.load())
  for (int i = 0; i < count; ++i) {
    try {
      body(i);
    } catch (...) {  // an exception must not leave an OpenMP region
      const std::lock_guard<std::mutex> hold(failure_lock);
      if (!failure) failure = std::current_exception();
    }
  }
  if (failure) std::rethrow_exception(failure);
}

}  // namespace ta::nn
