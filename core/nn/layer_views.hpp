#pragma once
// The layers' matrix views of their buffers, and a parameter with its gradient's storage.
#include <cstddef>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "nn/layers.hpp"
#include "nn/matrix_product.hpp"

namespace ta::nn {

template <class V>
MatrixRef<const typename V::value_type> in_view(const V& v, int rows, int cols) {
  return {v.data(), v.size(), rows, cols};
}
template <class V>
MatrixRef<typename V::value_type> out_view(V& v, int rows, int cols) {
  return {v.data(), v.size(), rows, cols};
}

// Rows [first, first + rows) of the row-major matrix with `cols` columns that `v` holds.
template <class V>
auto rows_of(V& v, std::size_t first, int rows, int cols) {
  const std::size_t begin = first * static_cast<std::size_t>(cols), size = static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols);
  if (begin + size > v.size()) throw std::logic_error("rows past a layer's buffer");
  return MatrixRef<std::remove_pointer_t<decltype(v.data())>>{v.data() + begin, size, rows, cols};
}

template <class T>
Parameter<T> parameter(const std::string& name, std::vector<int> shape) {
  return {name, Tensor<T>(shape), Tensor<T>(shape)};
}

}  // namespace ta::nn
