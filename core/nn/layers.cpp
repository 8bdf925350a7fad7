#include "nn/layers.hpp"

#include <algorithm>

#include "nn/eigen_maps.hpp"
#include "nn/matrix_product.hpp"

namespace ta::nn {

std::string shape_text(const std::vector<int>& shape) {
  std::string s = "(";
  for (std::size_t i = 0; i < shape.size(); ++i) s += (i ? ", " : "") + std::to_string(shape[i]);
  return s + ")";
}

namespace {

template <class V>
MatrixRef<const typename V::value_type> in_view(const V& v, int rows, int cols) {
  return {v.data(), v.size(), rows, cols};
}
template <class V>
MatrixRef<typename V::value_type> out_view(V& v, int rows, int cols) {
  return {v.data(), v.size(), rows, cols};
}

template <class T>
Parameter<T> parameter(const std::string& name, std::vector<int> shape) {
  return {name, Tensor<T>(shape), Tensor<T>(shape)};
}

}  // namespace

template <class T>
Conv2d<T>::Conv2d(std::string name, int in_, int out_, int kernel_, int stride_, int padding_)
    : in(in_), out(out_), kernel(kernel_), stride(stride_), padding(padding_),
      weight(parameter<T>(name + ".weight", {out_, in_, kernel_, kernel_})), bias(parameter<T>(name + ".bias", {out_})) {
  if (in <= 0 || out <= 0 || kernel <= 0 || stride <= 0 || padding < 0) throw std::invalid_argument("conv2d " + name + ": sizes must be positive");
}

template <class T>
std::vector<int> Conv2d<T>::output_shape(const std::vector<int>& s) const {
  if (s.size() != 4 || s[1] != in) throw std::invalid_argument("conv2d " + weight.name + " expects (N, " + std::to_string(in) + ", H, W), got " + shape_text(s));
  const int ho = (s[2] + 2 * padding - kernel) / stride + 1, wo = (s[3] + 2 * padding - kernel) / stride + 1;
  if (s[2] + 2 * padding < kernel || s[3] + 2 * padding < kernel) throw std::invalid_argument("conv2d " + weight.name + ": input " + shape_text(s) + " smaller than the kernel");
  return {s[0], out, ho, wo};
}

namespace {

// One patch row of a picture without padding: `in` channels x K kernel rows of K contiguous
// pixels (K known at compile time for the shipped networks' 3, 4 and 8, so each run is a move
// of a few vector registers, not a loop).
template <int K, class T>
void patch_row(const T* src, int in, int plane_in, int w, int k_runtime, T* dst) {
  const int k = K ? K : k_runtime;
  for (int c = 0; c < in; ++c, src += plane_in)
    for (int ki = 0; ki < k; ++ki, dst += k) {
      const T* run = src + ki * w;
      for (int kj = 0; kj < k; ++kj) dst[kj] = run[kj];
    }
}

}  // namespace

// The patch matrix: row (sample, oy, ox), column (c, ki, kj), so each kernel row is one run of
// `kernel` contiguous pixels, and the products' long side is the batch's pixels (the micro-kernel
// stays full for the few output channels of the compact network).
template <class T>
void Conv2d<T>::im2row(const Tensor<T>& x, int ho, int wo) {
  const int n = x.shape[0], h = x.shape[2], w = x.shape[3], k = kernel, ckk = in * k * k;
  patches_.resize(static_cast<std::size_t>(n) * static_cast<std::size_t>(ho * wo) * static_cast<std::size_t>(ckk));
  auto row_without_padding = k == 3 ? patch_row<3, T> : k == 4 ? patch_row<4, T> : k == 8 ? patch_row<8, T> : patch_row<0, T>;
#pragma omp parallel for schedule(static)
  for (int row = 0; row < n * ho * wo; ++row) {
    const int s = row / (ho * wo), oy = row / wo % ho, ox = row % wo;
    T* dst = patches_.data() + static_cast<std::size_t>(row) * static_cast<std::size_t>(ckk);
    const T* picture = x.data.data() + static_cast<std::size_t>(s) * in * h * w;
    if (padding == 0) {
      row_without_padding(picture + (oy * stride) * w + ox * stride, in, h * w, w, k, dst);
      continue;
    }
    for (int c = 0; c < in; ++c) {
      const T* src = picture + static_cast<std::size_t>(c) * h * w;
      for (int ki = 0; ki < k; ++ki, dst += k) {
        const int iy = oy * stride - padding + ki, ix0 = ox * stride - padding;
        for (int kj = 0; kj < k; ++kj) {
          const int ix = ix0 + kj;
          dst[kj] = iy >= 0 && iy < h && ix >= 0 && ix < w ? src[iy * w + ix] : T(0);
        }
      }
    }
  }
}

template <class T>
void Conv2d<T>::forward(const Tensor<T>& x, Tensor<T>& y) {
  const std::vector<int> os = output_shape(x.shape);
  in_shape_ = x.shape;
  const int n = x.shape[0], ho = os[2], wo = os[3], plane = ho * wo, ckk = in * kernel * kernel;
  im2row(x, ho, wo);
  rows_.resize(static_cast<std::size_t>(n) * static_cast<std::size_t>(plane) * static_cast<std::size_t>(out));
  multiply(in_view(patches_, n * plane, ckk), Transpose::No, in_view(weight.value.data, out, ckk), Transpose::Yes, out_view(rows_, n * plane, out), Accumulate::No);
  const ConstMatrixMap<T> yt(rows_.data(), n * plane, out);  // [N * plane, out]
  y.reshape(os);
  const Eigen::Map<const Vector<T>> b(bias.value.data.data(), out);
#pragma omp parallel for schedule(static)
  for (int s = 0; s < n; ++s)  // (pixel, channel) to (channel, pixel) per sample, plus the bias
    MatrixMap<T>(y.data.data() + static_cast<std::size_t>(s) * out * plane, out, plane) =
        (yt.middleRows(s * plane, plane).transpose()).colwise() + b;
}

template <class T>
void Conv2d<T>::backward(const Tensor<T>& gy, Tensor<T>& gx) {
  const int n = in_shape_[0], h = in_shape_[2], w = in_shape_[3], k = kernel, ckk = in * k * k;
  const std::vector<int> os = output_shape(in_shape_);
  const int ho = os[2], wo = os[3], plane = ho * wo;
  if (gy.shape != os) throw std::invalid_argument("conv2d " + weight.name + ": gradient of shape " + shape_text(gy.shape) + ", expected " + shape_text(os));
  rows_.resize(static_cast<std::size_t>(n) * static_cast<std::size_t>(plane) * static_cast<std::size_t>(out));
  MatrixMap<T> dyt(rows_.data(), n * plane, out);  // dLoss/dY as [N * plane, out]
#pragma omp parallel for schedule(static)
  for (int s = 0; s < n; ++s) dyt.middleRows(s * plane, plane) = ConstMatrixMap<T>(gy.data.data() + static_cast<std::size_t>(s) * out * plane, out, plane).transpose();
  multiply(in_view(rows_, n * plane, out), Transpose::Yes, in_view(patches_, n * plane, ckk), Transpose::No, out_view(weight.grad.data, out, ckk), Accumulate::Yes);
  Eigen::Map<Vector<T>>(bias.grad.data.data(), out) += dyt.colwise().sum().transpose();
  gx.reshape(in_shape_);
  if (!this->needs_input_grad) return;  // the network's input: nobody reads its gradient
  // dLoss/d(patches), then every patch entry adds back to the pixel it was read from
  AlignedVector<T>& dp = patches_;  // the patches are no longer needed
  multiply(in_view(rows_, n * plane, out), Transpose::No, in_view(weight.value.data, out, ckk), Transpose::No, out_view(dp, n * plane, ckk), Accumulate::No);
  std::fill(gx.data.begin(), gx.data.end(), T(0));
#pragma omp parallel for schedule(static)
  for (int s = 0; s < n; ++s)  // a sample's pixels are its own: no two threads add to one
    for (int p = 0; p < plane; ++p) {
      const int oy = p / wo, ox = p % wo;
      const T* src = dp.data() + (static_cast<std::size_t>(s) * plane + p) * static_cast<std::size_t>(ckk);
      for (int c = 0; c < in; ++c) {
        T* dst = gx.data.data() + (static_cast<std::size_t>(s) * in + c) * h * w;
        for (int ki = 0; ki < k; ++ki, src += k) {
          const int iy = oy * stride - padding + ki, ix0 = ox * stride - padding;
          if (iy < 0 || iy >= h) continue;
          for (int kj = 0; kj < k; ++kj)
            if (ix0 + kj >= 0 && ix0 + kj < w) dst[iy * w + ix0 + kj] += src[kj];
        }
      }
    }
}

template <class T>
Linear<T>::Linear(std::string name, int in_, int out_)
    : in(in_), out(out_), weight(parameter<T>(name + ".weight", {out_, in_})), bias(parameter<T>(name + ".bias", {out_})) {
  if (in <= 0 || out <= 0) throw std::invalid_argument("linear " + name + ": sizes must be positive");
}

template <class T>
std::vector<int> Linear<T>::output_shape(const std::vector<int>& s) const {
  if (s.size() != 2 || s[1] != in) throw std::invalid_argument("linear " + weight.name + " expects (N, " + std::to_string(in) + "), got " + shape_text(s));
  return {s[0], out};
}

template <class T>
void Linear<T>::forward(const Tensor<T>& x, Tensor<T>& y) {
  y.reshape(output_shape(x.shape));
  input_ = &x;
  const int n = x.shape[0];
  multiply(in_view(x.data, n, in), Transpose::No, in_view(weight.value.data, out, in), Transpose::Yes, out_view(y.data, n, out), Accumulate::No);
  MatrixMap<T>(y.data.data(), n, out).rowwise() += Eigen::Map<const Vector<T>>(bias.value.data.data(), out).transpose();
}

template <class T>
void Linear<T>::backward(const Tensor<T>& gy, Tensor<T>& gx) {
  const int n = input_->shape[0];
  if (gy.shape != std::vector<int>{n, out}) throw std::invalid_argument("linear " + weight.name + ": gradient of shape " + shape_text(gy.shape));
  multiply(in_view(gy.data, n, out), Transpose::Yes, in_view(input_->data, n, in), Transpose::No, out_view(weight.grad.data, out, in), Accumulate::Yes);
  Eigen::Map<Vector<T>>(bias.grad.data.data(), out) += ConstMatrixMap<T>(gy.data.data(), n, out).colwise().sum().transpose();
  gx.reshape(input_->shape);
  multiply(in_view(gy.data, n, out), Transpose::No, in_view(weight.value.data, out, in), Transpose::No, out_view(gx.data, n, in), Accumulate::No);
}

template <class T>
void Relu<T>::forward(const Tensor<T>& x, Tensor<T>& y) {
  y.reshape(x.shape);
  for (std::size_t i = 0; i < x.size(); ++i) y.data[i] = x.data[i] > T(0) ? x.data[i] : T(0);
  output_ = &y;
}

template <class T>
void Relu<T>::backward(const Tensor<T>& gy, Tensor<T>& gx) {
  if (!output_ || gy.size() != output_->size()) throw std::invalid_argument("relu: gradient of shape " + shape_text(gy.shape));
  gx.reshape(gy.shape);
  for (std::size_t i = 0; i < gx.size(); ++i) gx.data[i] = output_->data[i] > T(0) ? gy.data[i] : T(0);
}

template <class T>
std::vector<int> Flatten<T>::output_shape(const std::vector<int>& s) const {
  if (s.size() < 2) throw std::invalid_argument("flatten expects a batch, got " + shape_text(s));
  int f = 1;
  for (std::size_t i = 1; i < s.size(); ++i) f *= s[i];
  return {s[0], f};
}

template <class T>
void Flatten<T>::forward(const Tensor<T>& x, Tensor<T>& y) {
  in_shape_ = x.shape;
  y.shape = output_shape(x.shape);
  y.data = x.data;  // row-major (N, C, H, W) is already (N, C * H * W) in C, H, W order
}

template <class T>
void Flatten<T>::backward(const Tensor<T>& gy, Tensor<T>& gx) {
  gx.shape = in_shape_;
  gx.data = gy.data;
}

template class Conv2d<float>;
template class Conv2d<double>;
template class Linear<float>;
template class Linear<double>;
template class Relu<float>;
template class Relu<double>;
template class Flatten<float>;
template class Flatten<double>;

}  // namespace ta::nn
