#pragma once
// Included first by every file built once per variant (TASKALGEBRA_KERNELS = generic, avx2,
// avx512; core/CMakeLists.txt). Everything such a file defines lives in ta::nn::VARIANT, and its
// Eigen in ta_eigen_VARIANT: no inline function or template instance compiled for one vector
// width can stand in for another's at link time (the one-definition rule; tests/kernel_symbols.sh).
#ifndef TASKALGEBRA_KERNELS
#error "built once per variant: TASKALGEBRA_KERNELS names it"
#endif
#define TA_KERNELS_JOIN2(a, b) a##b
#define TA_KERNELS_JOIN(a, b) TA_KERNELS_JOIN2(a, b)
#define Eigen TA_KERNELS_JOIN(ta_eigen_, TASKALGEBRA_KERNELS)

#include <Eigen/Core>
#include <cstddef>

#include "nn/kernels.hpp"

namespace ta::nn::TASKALGEBRA_KERNELS {

// Views of the kernels' raw row-major arrays.
template <class T>
using Matrix = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
template <class T>
using MatrixMap = Eigen::Map<Matrix<T>>;
template <class T>
using ConstMatrixMap = Eigen::Map<const Matrix<T>>;
template <class T>
using Vector = Eigen::Matrix<T, Eigen::Dynamic, 1>;

template <class T>
bool multiply(const T* a, bool a_transposed, int a_rows, int a_cols, const T* b, bool b_transposed, int b_rows, int b_cols, T* c, bool accumulate);
void set_threads(int threads);
// A thread's scratch array, grown on demand. new[] and delete[], not Eigen's storage: Eigen picks
// its allocator by the file's flags (the sanitizer build's loops and uninstrumented products differ),
// and one file's inline destructor would free the other's arrays.
template <class T>
class Scratch {
 public:
  Scratch() = default;
  Scratch(const Scratch&) = delete;
  Scratch& operator=(const Scratch&) = delete;
  ~Scratch() { delete[] data_; }
  T* get(std::size_t n) {
    if (n > size_) {
      delete[] data_;
      data_ = new T[n];
      size_ = n;
    }
    return data_;
  }

 private:
  T* data_ = nullptr;
  std::size_t size_ = 0;
};

// dst (cols x rows) = src (rows x cols) transposed, both row-major (nn/kernels/loops.cpp)
template <class T>
void transpose(const T* src, int rows, int cols, T* dst);

}  // namespace ta::nn::TASKALGEBRA_KERNELS

namespace ta::nn::TASKALGEBRA_KERNELS {

template <class T>
Kernels<T> table();  // this variant's kernels (nn/kernels/loops.cpp)

}  // namespace ta::nn::TASKALGEBRA_KERNELS
