#pragma once
// Eigen views of tensors, for core/nn's .cpp files only: they are built for the host's vector
// units, and an Eigen type must not cross into a file built for the generic CPU.
#include <Eigen/Dense>

namespace ta::nn {

template <class T>
using Matrix = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
template <class T>
using MatrixMap = Eigen::Map<Matrix<T>>;
template <class T>
using ConstMatrixMap = Eigen::Map<const Matrix<T>>;
template <class T>
using Vector = Eigen::Matrix<T, Eigen::Dynamic, 1>;

}  // namespace ta::nn
