// The networks' other loops for one variant: patch copies and their adjoint, layout changes with
// the bias, ReLU and Adam (instrumented in the sanitizer build, unlike the products).
#include "nn/kernels/variant.hpp"

#include <algorithm>
#include <cstddef>
#include <type_traits>
#ifdef __AVX__
#include <immintrin.h>
#endif

namespace ta::nn::TASKALGEBRA_KERNELS {
namespace {

std::size_t at(int i, int j) { return static_cast<std::size_t>(i) * static_cast<std::size_t>(j); }

// dst (cols x rows) = src (rows x cols) transposed, both row-major: 8 x 8 blocks, each through
// registers where the variant has AVX (three times Eigen's transposed copy on a compact layer).
#ifdef __AVX__
void transpose_block(const float* src, int src_stride, float* dst, int dst_stride) {
  __m256 r[8], t[8], u[8];
  for (int i = 0; i < 8; ++i) r[i] = _mm256_loadu_ps(src + i * src_stride);
  for (int i = 0; i < 8; i += 2) t[i] = _mm256_unpacklo_ps(r[i], r[i + 1]), t[i + 1] = _mm256_unpackhi_ps(r[i], r[i + 1]);
  for (int i = 0; i < 8; i += 4) {
    u[i] = _mm256_shuffle_ps(t[i], t[i + 2], 0x44), u[i + 1] = _mm256_shuffle_ps(t[i], t[i + 2], 0xEE);
    u[i + 2] = _mm256_shuffle_ps(t[i + 1], t[i + 3], 0x44), u[i + 3] = _mm256_shuffle_ps(t[i + 1], t[i + 3], 0xEE);
  }
  for (int i = 0; i < 4; ++i) {
    _mm256_storeu_ps(dst + i * dst_stride, _mm256_permute2f128_ps(u[i], u[i + 4], 0x20));
    _mm256_storeu_ps(dst + (i + 4) * dst_stride, _mm256_permute2f128_ps(u[i], u[i + 4], 0x31));
  }
}
#endif
template <class T>
void transpose_block(const T* src, int src_stride, T* dst, int dst_stride) {
  for (int j = 0; j < 8; ++j)
    for (int i = 0; i < 8; ++i) dst[j * dst_stride + i] = src[i * src_stride + j];
}

template <class T>
T positive_part(T v) { return v > T(0) ? v : T(0); }  // ReLU: NaN and -0 give +0

template <class T>
T passed(T relu_output, T g) { return relu_output > T(0) ? g : T(0); }  // ReLU's gradient

template <class T>
void rows_to_planes(const T* rows, const T* bias, int n, int plane, int channels, bool relu, T* y) {
#pragma omp parallel for schedule(static)
  for (int s = 0; s < n; ++s) {  // (pixel, channel) to (channel, pixel) per sample, plus the bias
    T* out = y + at(s, channels * plane);
    transpose(rows + at(s, plane * channels), plane, channels, out);
    if (bias)
      for (int c = 0; c < channels; ++c)
        for (int p = 0; p < plane; ++p) out[at(c, plane) + static_cast<std::size_t>(p)] += bias[c];
    if (relu)  // the following ReLU, while the sample is in cache
      for (std::size_t i = 0; i < at(channels, plane); ++i) out[i] = positive_part(out[i]);
  }
}

template <class T>
void planes_to_rows(const T* y, const T* mask, int n, int plane, int channels, T* rows) {
#pragma omp parallel for schedule(static)
  for (int s = 0; s < n; ++s) {
    const std::size_t first = at(s, channels * plane), size = at(channels, plane);
    const T* from = y + first;
    if (mask) {  // through the ReLU whose output `mask` is: the sample's gradient where it passes, then the transpose
      thread_local Scratch<T> scratch;
      T* through = scratch.get(size);
      for (std::size_t i = 0; i < size; ++i) through[i] = passed(mask[first + i], from[i]);
      from = through;
    }
    transpose(from, channels, plane, rows + first);
  }
}

// One patch row of a picture without padding: `in` channels x K kernel rows of K contiguous
// pixels (K fixed at compile time where for_kernel_width can). Unaliased, so each run of K is a
// few vector moves rather than K scalar ones (compact conv1's patches 1.35x, hot).
template <int K, class T>
void patch_row(const T* __restrict src, int in, int plane_in, int w, int k_runtime, T* __restrict dst) {
  const int k = K ? K : k_runtime;
  for (int c = 0; c < in; ++c, src += plane_in)
    for (int ki = 0; ki < k; ++ki, dst += k) {
      const T* run = src + ki * w;
      for (int kj = 0; kj < k; ++kj) dst[kj] = run[kj];
    }
}

// `row<K>` for the shipped networks' kernel widths 3, 4 and 8 (each run of K pixels a few vector
// moves), `row<0>` (the width read at run time) for any other.
template <class Pick>
auto for_kernel_width(int k, Pick row) {
  return k == 3 ? row(std::integral_constant<int, 3>{}) : k == 4 ? row(std::integral_constant<int, 4>{}) : k == 8 ? row(std::integral_constant<int, 8>{}) : row(std::integral_constant<int, 0>{});
}

// The patch matrix: row (sample, oy, ox), column (c, ki, kj), so each kernel row is one run of
// `kernel` contiguous pixels, and the products' long side is the batch's pixels.
template <class T>
void im2row(const ConvShape& cs, const T* x, T* patches) {
  const int k = cs.kernel, ckk = cs.in * k * k, plane = cs.ho * cs.wo;
  if (k == 1 && cs.stride == 1 && cs.padding == 0) return planes_to_rows<T>(x, nullptr, cs.n, plane, cs.in, patches);  // a 1 x 1 kernel: a transpose
  const auto row_without_padding = for_kernel_width(k, [](auto width) { return &patch_row<width(), T>; });
#pragma omp parallel for schedule(static)
  for (int row = 0; row < cs.n * plane; ++row) {
    const int s = row / plane, oy = row / cs.wo % cs.ho, ox = row % cs.wo;
    T* dst = patches + at(row, ckk);
    const T* picture = x + at(s, cs.in * cs.h * cs.w);
    if (cs.padding == 0) {
      row_without_padding(picture + (oy * cs.stride) * cs.w + ox * cs.stride, cs.in, cs.h * cs.w, cs.w, k, dst);
      continue;
    }
    for (int c = 0; c < cs.in; ++c) {
      const T* src = picture + at(c, cs.h * cs.w);
      for (int ki = 0; ki < k; ++ki, dst += k) {
        const int iy = oy * cs.stride - cs.padding + ki, ix0 = ox * cs.stride - cs.padding;
        for (int kj = 0; kj < k; ++kj) {
          const int ix = ix0 + kj;
          dst[kj] = iy >= 0 && iy < cs.h && ix >= 0 && ix < cs.w ? src[iy * cs.w + ix] : T(0);
        }
      }
    }
  }
}

// One patch row's gradients added back to a picture without padding: `in` channels x K kernel rows
// of K contiguous pixels (the adjoint of patch_row). The pointers never alias, which lets the
// compiler keep the K adds in vector registers (4x the bounds-checked loop on a thesis conv2).
template <int K, class T>
void add_patch_row(const T* __restrict src, int in, int plane_in, int w, int k_runtime, T* __restrict dst) {
  const int k = K ? K : k_runtime;
  for (int c = 0; c < in; ++c, dst += plane_in)
    for (int ki = 0; ki < k; ++ki, src += k) {
      T* __restrict run = dst + ki * w;
      for (int kj = 0; kj < k; ++kj) run[kj] += src[kj];
    }
}

template <class T>
void row2im(const ConvShape& cs, const T* dp, T* gx) {
  const int k = cs.kernel, ckk = cs.in * k * k, plane = cs.ho * cs.wo, h = cs.h, w = cs.w;
  if (k == 1 && cs.stride == 1 && cs.padding == 0) return rows_to_planes<T>(dp, nullptr, cs.n, plane, cs.in, false, gx);  // each pixel read once
  const auto row_without_padding = for_kernel_width(k, [](auto width) { return &add_patch_row<width(), T>; });
#pragma omp parallel for schedule(static)
  for (int s = 0; s < cs.n; ++s) {  // a sample's pixels are its own: no two threads add to one
    T* picture = gx + at(s, cs.in * h * w);
    std::fill(picture, picture + at(cs.in, h * w), T(0));
    for (int p = 0; p < plane; ++p) {
      const int oy = p / cs.wo, ox = p % cs.wo;
      const T* src = dp + (at(s, plane) + static_cast<std::size_t>(p)) * static_cast<std::size_t>(ckk);
      if (cs.padding == 0) {
        row_without_padding(src, cs.in, h * w, w, k, picture + (oy * cs.stride) * w + ox * cs.stride);
        continue;
      }
      for (int c = 0; c < cs.in; ++c) {
        T* dst = picture + at(c, h * w);
        for (int ki = 0; ki < k; ++ki, src += k) {
          const int iy = oy * cs.stride - cs.padding + ki, ix0 = ox * cs.stride - cs.padding;
          if (iy < 0 || iy >= h) continue;
          for (int kj = 0; kj < k; ++kj)
            if (ix0 + kj >= 0 && ix0 + kj < w) dst[iy * w + ix0 + kj] += src[kj];
        }
      }
    }
  }
}

template <class T>
void column_sums(const T* m, int rows, int cols, T* sums) {
  Eigen::Map<Vector<T>>(sums, cols) = ConstMatrixMap<T>(m, rows, cols).colwise().sum().transpose();
}

template <class T>
void add_to_rows(T* m, int rows, int cols, const T* row, bool relu) {
  if (!relu) {
    MatrixMap<T>(m, rows, cols).rowwise() += Eigen::Map<const Vector<T>>(row, cols).transpose();
    return;
  }
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j) m[at(i, cols) + static_cast<std::size_t>(j)] = positive_part(m[at(i, cols) + static_cast<std::size_t>(j)] + row[j]);
}

// Element-wise loops split over the threads in fixed blocks (the same arithmetic on any count)
// once they are long enough to pay for waking them.
constexpr std::ptrdiff_t kParallelElements = 1 << 15;

template <class T>
void relu(const T* x, std::size_t n, T* y) {
  const auto count = static_cast<std::ptrdiff_t>(n);
#pragma omp parallel for schedule(static) if (count > kParallelElements)
  for (std::ptrdiff_t i = 0; i < count; ++i) y[i] = positive_part(x[i]);
}

template <class T>
void relu_backward(const T* y, const T* gy, std::size_t n, T* gx) {
  const auto count = static_cast<std::ptrdiff_t>(n);
#pragma omp parallel for schedule(static) if (count > kParallelElements)
  for (std::ptrdiff_t i = 0; i < count; ++i) gx[i] = passed(y[i], gy[i]);
}

// Block by block, so each block's four arrays stay in cache across the three statements (a thesis
// network's 1.7 M weights are 27 MB of them); the blocks are multiples of the widest vector and
// the arrays 64-byte aligned, so every element takes the same vector or scalar path as in one pass.
template <class T>
void adam(const AdamConstants<T>& c, T* wp, T* mp, T* vp, const T* gp, std::size_t n) {
  using Array = Eigen::Array<T, Eigen::Dynamic, 1>;
  constexpr std::ptrdiff_t kBlock = 4096;
  const auto count = static_cast<std::ptrdiff_t>(n), blocks = (count + kBlock - 1) / kBlock;
#pragma omp parallel for schedule(static) if (count > kParallelElements)
  for (std::ptrdiff_t b = 0; b < blocks; ++b) {
    const std::ptrdiff_t first = b * kBlock, size = std::min(kBlock, count - first);
    Eigen::Map<Array> w(wp + first, size), m(mp + first, size), v(vp + first, size);
    const Eigen::Map<const Array> g(gp + first, size);
    m = c.beta1 * m + (1 - c.beta1) * g;
    v = c.beta2 * v + (1 - c.beta2) * g.square();
    // PyTorch: p -= lr / c1 * m / (sqrt(v) / sqrt(c2) + eps)
    w -= c.step * m / (v.sqrt() / c.root_c2 + c.eps);
  }
}

}  // namespace

template <class T>
void transpose(const T* src, int rows, int cols, T* dst) {
  constexpr int B = 8;
  const int full_rows = rows / B * B, full_cols = cols / B * B;
  for (int i = 0; i < full_rows; i += B)
    for (int j = 0; j < full_cols; j += B) transpose_block(src + at(i, cols) + j, cols, dst + at(j, rows) + i, rows);
  for (int i = 0; i < rows; ++i)  // the edges
    for (int j = i < full_rows ? full_cols : 0; j < cols; ++j) dst[at(j, rows) + static_cast<std::size_t>(i)] = src[at(i, cols) + static_cast<std::size_t>(j)];
}

template <class T>
Kernels<T> table() {
  return {multiply<T>, im2row<T>, row2im<T>, rows_to_planes<T>, planes_to_rows<T>, column_sums<T>, add_to_rows<T>, relu<T>, relu_backward<T>, adam<T>};
}

template void transpose<float>(const float*, int, int, float*);
template void transpose<double>(const double*, int, int, double*);
template Kernels<float> table<float>();
template Kernels<double> table<double>();

}  // namespace ta::nn::TASKALGEBRA_KERNELS
