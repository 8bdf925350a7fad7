#include "evf/evf_kernels.hpp"

namespace ta::kernels {

// One body per loop, compiled once per build (the attribute decides the instructions).
#define TA_EVF_KERNELS(SUFFIX, ATTRIBUTE)                                                                          \
  ATTRIBUTE void max_##SUFFIX(const double* a, const double* b, double* out, std::size_t n) {                    \
    for (std::size_t i = 0; i < n; ++i) out[i] = a[i] > b[i] ? a[i] : b[i];                                       \
  }                                                                                                               \
  ATTRIBUTE void min_##SUFFIX(const double* a, const double* b, double* out, std::size_t n) {                    \
    for (std::size_t i = 0; i < n; ++i) out[i] = a[i] < b[i] ? a[i] : b[i];                                       \
  }                                                                                                               \
  ATTRIBUTE void complement_##SUFFIX(const double* sup, const double* inf, const double* a, double* out, std::size_t n) { \
    for (std::size_t i = 0; i < n; ++i) out[i] = (sup[i] + inf[i]) - a[i];                                        \
  }

namespace {
TA_EVF_KERNELS(baseline, )
#if defined(__x86_64__) && defined(__GNUC__)
#define TA_HAVE_AVX2_BUILD 1
TA_EVF_KERNELS(avx2, __attribute__((target("avx2"))))
#endif
}  // namespace

const Build& baseline_build() {
  static const Build b{"baseline", max_baseline, min_baseline, complement_baseline};
  return b;
}

const Build* avx2_build() {
#ifdef TA_HAVE_AVX2_BUILD
  static const Build b{"avx2", max_avx2, min_avx2, complement_avx2};
  if (__builtin_cpu_supports("avx2")) return &b;
#endif
  return nullptr;
}

const Build& chosen_build() {
  static const Build& b = avx2_build() ? *avx2_build() : baseline_build();
  return b;
}

}  // namespace ta::kernels
