#include "nn/matrix_product.hpp"

#include <stdexcept>
#include <string>

#include "nn/kernels.hpp"

namespace ta::nn {
namespace {

template <class T>
void check(const MatrixRef<T>& m, const char* which) {
  if (m.rows < 0 || m.cols < 0 || static_cast<std::size_t>(m.rows) * static_cast<std::size_t>(m.cols) > m.size)
    throw std::invalid_argument(std::string("matrix product: ") + which + " (" + std::to_string(m.rows) + " x " + std::to_string(m.cols) +
                                ") overruns its " + std::to_string(m.size) + " elements");
}

}  // namespace

template <class T>
void multiply(MatrixRef<const T> a, Transpose ta, MatrixRef<const T> b, Transpose tb, MatrixRef<T> c, Accumulate acc) {
  check(a, "A"), check(b, "B"), check(c, "C");
  const int m = ta == Transpose::Yes ? a.cols : a.rows, k = ta == Transpose::Yes ? a.rows : a.cols;
  const int kb = tb == Transpose::Yes ? b.cols : b.rows, n = tb == Transpose::Yes ? b.rows : b.cols;
  if (k != kb || c.rows != m || c.cols != n)
    throw std::invalid_argument("matrix product: shapes do not chain (" + std::to_string(m) + " x " + std::to_string(k) + " times " + std::to_string(kb) + " x " +
                                std::to_string(n) + " into " + std::to_string(c.rows) + " x " + std::to_string(c.cols) + ")");
  if (!kernels<T>().multiply(a.data, ta == Transpose::Yes, a.rows, a.cols, b.data, tb == Transpose::Yes, b.rows, b.cols, c.data, acc == Accumulate::Yes))
    throw std::runtime_error("matrix product: oneDNN refused " + std::to_string(m) + " x " + std::to_string(k) + " times " + std::to_string(k) + " x " + std::to_string(n));
}

template void multiply<float>(MatrixRef<const float>, Transpose, MatrixRef<const float>, Transpose, MatrixRef<float>, Accumulate);
template void multiply<double>(MatrixRef<const double>, Transpose, MatrixRef<const double>, Transpose, MatrixRef<double>, Accumulate);

}  // namespace ta::nn
