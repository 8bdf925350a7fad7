// The matrix products of one variant: Eigen's kernels, built for that variant's vector width.
// Apart from the other loops so the sanitizer build can leave them uninstrumented (about 60% of a
// training's time); the sizes reaching here were checked by nn/matrix_product.cpp.
#include "nn/kernels/variant.hpp"

#include <Eigen/Core>

namespace ta::nn::TASKALGEBRA_KERNELS {
namespace {

template <class T>
using Matrix = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

template <class C, class A, class B>
void assign(C& c, const A& a, const B& b, bool accumulate) {
  if (accumulate) c.noalias() += a * b;
  else c.noalias() = a * b;
}

}  // namespace

template <class T>
void multiply(const T* a, bool a_transposed, int a_rows, int a_cols, const T* b, bool b_transposed, int b_rows, int b_cols, T* c, bool accumulate) {
  const Eigen::Map<const Matrix<T>> am(a, a_rows, a_cols), bm(b, b_rows, b_cols);
  Eigen::Map<Matrix<T>> cm(c, a_transposed ? a_cols : a_rows, b_transposed ? b_rows : b_cols);
  if (!a_transposed && !b_transposed) assign(cm, am, bm, accumulate);
  else if (!a_transposed) assign(cm, am, bm.transpose(), accumulate);
  else if (!b_transposed) assign(cm, am.transpose(), bm, accumulate);
  else assign(cm, am.transpose(), bm.transpose(), accumulate);
}

void set_threads(int threads) { Eigen::setNbThreads(threads); }

template void multiply<float>(const float*, bool, int, int, const float*, bool, int, int, float*, bool);
template void multiply<double>(const double*, bool, int, int, const double*, bool, int, int, double*, bool);

}  // namespace ta::nn::TASKALGEBRA_KERNELS
