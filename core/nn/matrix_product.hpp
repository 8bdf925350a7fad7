#pragma once
// C = op(A) op(B), or C += it: the networks' matrix products, through the kernel variant in use
// (nn/kernels.hpp). The sanitizer build leaves the products themselves uninstrumented, so the
// sizes are verified here on every call, in every build.
#include <cstddef>

namespace ta::nn {

template <class T>
struct MatrixRef {  // a row-major rows x cols matrix in the first rows * cols of `size` elements
  T* data;
  std::size_t size;
  int rows, cols;
};

enum class Transpose { No, Yes };
enum class Accumulate { No, Yes };

// Throws std::invalid_argument when a view overruns its storage or the shapes do not chain.
template <class T>
void multiply(MatrixRef<const T> a, Transpose ta, MatrixRef<const T> b, Transpose tb, MatrixRef<T> c, Accumulate acc);

}  // namespace ta::nn
