#pragma once
// C = op(A) op(B), or C += it: the networks' matrix products, the one place Eigen's product
// kernels are instantiated. Kept apart so the sanitizer build can leave those kernels (Eigen's own,
// about 60% of a training's time) uninstrumented while every index computed here stays checked:
// the sizes below are verified on every call, in every build.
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
