// The matrix products of one variant. float: oneDNN's sgemm where the build has it (it picks its
// own kernels for the CPU at run time, and beat Eigen's by 1.35x over a thesis update's products on
// 2 threads; docs/benchmarks.md), else Eigen's built for the variant's vector width; double (the
// gradient checks' reference): Eigen's. Apart from the other loops so the sanitizer build can leave
// them uninstrumented; the sizes reaching here were checked by nn/matrix_product.cpp.
#include "nn/kernels/variant.hpp"

#include <type_traits>

#ifdef TASKALGEBRA_ONEDNN
#include <oneapi/dnnl/dnnl.h>
#endif

namespace ta::nn::TASKALGEBRA_KERNELS {
namespace {

#ifdef TASKALGEBRA_ONEDNN
// A batch's linear layer, C (m x n) = A (m x k) B^T with 16 to 64 rows of A against weights of at
// least 2048 elements per row: oneDNN's sgemm computes C^T = B A^T, the weights as the long side,
// faster than C itself (2 threads, hot: thesis linear1 0.26 vs 0.49 ms, compact linear1 0.076 vs
// 0.120) and than dot products streaming the weights (cold: 0.30 vs 0.38, 0.096 vs 0.113;
// docs/benchmarks.md); C^T is small, so its transpose costs little.
bool weights_first_fits(int m, int k, int n) { return m >= 16 && m <= 64 && static_cast<double>(k) * n >= 2048.0 * m; }

bool weights_first(const float* a, int m, int k, const float* b, int n, float* c) {
  thread_local Scratch<float> scratch;  // the variant's own type (a std::vector's code would be shared)
  float* ct = scratch.get(static_cast<std::size_t>(m) * static_cast<std::size_t>(n));
  if (dnnl_sgemm('N', 'T', n, m, k, 1.0f, b, k, a, k, 0.0f, ct, m) != dnnl_success) return false;
  transpose(ct, n, m, c);
  return true;
}
#endif

template <class C, class A, class B>
void assign(C& c, const A& a, const B& b, bool accumulate) {
  if (accumulate) c.noalias() += a * b;
  else c.noalias() = a * b;
}

}  // namespace

template <class T>
bool multiply(const T* a, bool a_transposed, int a_rows, int a_cols, const T* b, bool b_transposed, int b_rows, int b_cols, T* c, bool accumulate) {
  if constexpr (std::is_same_v<T, float>) {
#ifdef TASKALGEBRA_ONEDNN
    if (!a_transposed && b_transposed && !accumulate && weights_first_fits(a_rows, a_cols, b_rows)) return weights_first(a, a_rows, a_cols, b, b_rows, c);
    // on one thread (set_threads' count, kept by Eigen) Eigen's is the faster on the other batch
    // linear layers, A B^T with 16 to 256 rows (by 3-10%); oneDNN's on the rest (conv1's patches 1.6x, a
    // 6-goal GPI's linear layers 2-3x) and on that too with more threads (a compact update's 1.2x:
    // Eigen's splits 32 rows badly)
    const int m = a_transposed ? a_cols : a_rows, k = a_transposed ? a_rows : a_cols, n = b_transposed ? b_rows : b_cols;
    const bool batch_linear = Eigen::nbThreads() == 1 && !a_transposed && b_transposed && m >= 16 && m <= 256;
    // row-major, each matrix dense; beta 0 ignores what C held
    if (!batch_linear) return dnnl_sgemm(a_transposed ? 'T' : 'N', b_transposed ? 'T' : 'N', m, n, k, 1.0f, a, a_cols, b, b_cols, accumulate ? 1.0f : 0.0f, c, n) == dnnl_success;
#endif
  }
  const Eigen::Map<const Matrix<T>> am(a, a_rows, a_cols), bm(b, b_rows, b_cols);
  Eigen::Map<Matrix<T>> cm(c, a_transposed ? a_cols : a_rows, b_transposed ? b_rows : b_cols);
  if (!a_transposed && !b_transposed) assign(cm, am, bm, accumulate);
  else if (!a_transposed) assign(cm, am, bm.transpose(), accumulate);
  else if (!b_transposed) assign(cm, am.transpose(), bm, accumulate);
  else assign(cm, am.transpose(), bm.transpose(), accumulate);
  return true;
}

void set_threads(int threads) { Eigen::setNbThreads(threads); }

template bool multiply<float>(const float*, bool, int, int, const float*, bool, int, int, float*, bool);
template bool multiply<double>(const double*, bool, int, int, const double*, bool, int, int, double*, bool);

}  // namespace ta::nn::TASKALGEBRA_KERNELS
