#pragma once
// The elementwise loops of the EVF algebra (max, min, complement), built twice: for the baseline
// x86-64 and for AVX2. `kernels::max` and the others call the build this CPU runs best, picked once;
// the builds themselves are here too, so a test can hold each to the same results.
#include <cstddef>

namespace ta::kernels {

struct Build {
  const char* name;
  void (*max)(const double* a, const double* b, double* out, std::size_t n);
  void (*min)(const double* a, const double* b, double* out, std::size_t n);
  // out = (sup + inf) - a, thesis Definition 5.2.2's negation of EVFs
  void (*complement)(const double* sup, const double* inf, const double* a, double* out, std::size_t n);
};

const Build& baseline_build();
// The AVX2 build, or nullptr where the CPU (or this compiler's target) has no AVX2.
const Build* avx2_build();
// What the calls below use: AVX2 where the CPU has it, else the baseline.
const Build& chosen_build();

inline void max(const double* a, const double* b, double* out, std::size_t n) { chosen_build().max(a, b, out, n); }
inline void min(const double* a, const double* b, double* out, std::size_t n) { chosen_build().min(a, b, out, n); }
inline void complement(const double* sup, const double* inf, const double* a, double* out, std::size_t n) {
  chosen_build().complement(sup, inf, a, out, n);
}

}  // namespace ta::kernels
