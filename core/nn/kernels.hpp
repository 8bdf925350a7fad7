#pragma once
// The networks' arithmetic on raw arrays: matrix products, patch copies, ReLU, bias sums, Adam.
// Built once for each x86-64 level (generic, AVX2 + FMA, AVX-512: nn/kernels/) and picked at run
// time for the CPU, so one build is portable and fast. The layers check shapes and own buffers;
// these only compute, on sizes already checked.
#include <cstddef>
#include <string>
#include <vector>

namespace ta::nn {

// A convolution's sizes: n pictures of in x h x w, a square kernel, output ho x wo.
struct ConvShape {
  int n, in, h, w, kernel, stride, padding, ho, wo;
  bool operator==(const ConvShape&) const = default;
};

template <class T>
struct AdamConstants {
  T beta1, beta2, step, root_c2, eps;  // step = lr / (1 - beta1^t), root_c2 = sqrt(1 - beta2^t)
};

template <class T>
struct Kernels {
  // C (m x n) = op(A) op(B), or C += it; row-major and dense (a row's length is its columns);
  // false when the library refused it
  bool (*multiply)(const T* a, bool a_transposed, int a_rows, int a_cols, const T* b, bool b_transposed, int b_rows, int b_cols, T* c, bool accumulate);
  // patches[(s, oy, ox), (c, ki, kj)] = x[s, c, oy * stride - padding + ki, ox * stride - padding + kj] (0 outside)
  void (*im2row)(const ConvShape& shape, const T* x, T* patches);
  // gx = every patch entry's gradient added back to the pixel it was read from (im2row's adjoint)
  void (*row2im)(const ConvShape& shape, const T* patch_grads, T* gx);
  // y[s, c, p] = rows[s * plane + p, c] + bias[c] (then max(0, .) when relu), and back: rows from
  // y, no bias (0 where mask, of y's shape, is not positive, when mask is given)
  void (*rows_to_planes)(const T* rows, const T* bias, int n, int plane, int channels, bool relu, T* y);
  void (*planes_to_rows)(const T* y, const T* mask, int n, int plane, int channels, T* rows);
  void (*column_sums)(const T* m, int rows, int cols, T* sums);  // sums[j] = sum_i m[i, j]
  void (*add_to_rows)(T* m, int rows, int cols, const T* row, bool relu);  // m[i, j] += row[j], then max(0, .) when relu
  void (*relu)(const T* x, std::size_t n, T* y);
  void (*relu_backward)(const T* y, const T* gy, std::size_t n, T* gx);  // gx = gy where y > 0
  void (*adam)(const AdamConstants<T>& c, T* w, T* m, T* v, const T* g, std::size_t n);
};

template <class T>
const Kernels<T>& kernels();  // the variant in use

// The variants this build has that this CPU runs, slowest first ("generic", "avx2", "avx512");
// the fastest is in use unless use_kernel_variant() chose another.
std::vector<std::string> kernel_variants();
const std::string& kernel_variant();
// Why `name` cannot be used ("" when it can: this build has it and the CPU runs it), naming the choices.
std::string kernel_variant_problem(const std::string& name);
void use_kernel_variant(const std::string& name);  // throws std::invalid_argument with that reason
void set_kernel_threads(int threads);              // the variant's own thread count (Eigen's)

}  // namespace ta::nn
