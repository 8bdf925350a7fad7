#include "layers.hpp"

#include "eigen_maps.hpp"

namespace ta::nn {

std::string shape_text(const std::vector<int>& shape) {
  std::string s = "(";
  for (std::size_t i = 0; i < shape.size(); ++i) s += (i ? ", " : "") + std::to_string(shape[i]);
  return s + ")";
}

namespace {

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

template <class T>
void Conv2d<T>::forward(const Tensor<T>& x, Tensor<T>& y) {
  const std::vector<int> os = output_shape(x.shape);
  in_shape_ = x.shape;
  const int n = x.shape[0], h = x.shape[2], w = x.shape[3], ho = os[2], wo = os[3], k = kernel;
  const int plane = ho * wo;
  // im2col: row (c, ki, kj), column (sample, oy, ox); without padding every entry is written
  const std::size_t cols = static_cast<std::size_t>(n) * static_cast<std::size_t>(plane);
  columns_.resize(static_cast<std::size_t>(in * k * k) * cols);
  if (padding > 0) std::fill(columns_.begin(), columns_.end(), T(0));
  for (int c = 0; c < in; ++c)
    for (int ki = 0; ki < k; ++ki)
      for (int kj = 0; kj < k; ++kj) {
        T* row = columns_.data() + static_cast<std::size_t>((c * k + ki) * k + kj) * cols;
        for (int s = 0; s < n; ++s) {
          const T* src = x.data.data() + (static_cast<std::size_t>(s) * in + c) * h * w;
          for (int oy = 0; oy < ho; ++oy) {
            const int iy = oy * stride - padding + ki;
            if (iy < 0 || iy >= h) continue;
            for (int ox = 0; ox < wo; ++ox) {
              const int ix = ox * stride - padding + kj;
              if (ix >= 0 && ix < w) row[s * plane + oy * wo + ox] = src[iy * w + ix];
            }
          }
        }
      }
  const ConstMatrixMap<T> wm(weight.value.data.data(), out, in * k * k);
  const Matrix<T> prod = wm * ConstMatrixMap<T>(columns_.data(), in * k * k, n * plane);  // [out, N * plane]
  y.reshape(os);
  for (int s = 0; s < n; ++s)
    for (int o = 0; o < out; ++o) {
      T* dst = y.data.data() + (static_cast<std::size_t>(s) * out + o) * plane;
      const T b = bias.value.data[static_cast<std::size_t>(o)];
      for (int p = 0; p < plane; ++p) dst[p] = prod(o, s * plane + p) + b;
    }
}

template <class T>
void Conv2d<T>::backward(const Tensor<T>& gy, Tensor<T>& gx) {
  const int n = in_shape_[0], h = in_shape_[2], w = in_shape_[3], k = kernel;
  const std::vector<int> os = output_shape(in_shape_);
  const int ho = os[2], wo = os[3], plane = ho * wo;
  if (gy.shape != os) throw std::invalid_argument("conv2d " + weight.name + ": gradient of shape " + shape_text(gy.shape) + ", expected " + shape_text(os));
  Matrix<T> dy(out, n * plane);
  for (int s = 0; s < n; ++s)
    for (int o = 0; o < out; ++o) {
      const T* src = gy.data.data() + (static_cast<std::size_t>(s) * out + o) * plane;
      for (int p = 0; p < plane; ++p) dy(o, s * plane + p) = src[p];
    }
  MatrixMap<T>(weight.grad.data.data(), out, in * k * k).noalias() += dy * ConstMatrixMap<T>(columns_.data(), in * k * k, n * plane).transpose();
  Eigen::Map<Vector<T>>(bias.grad.data.data(), out) += dy.rowwise().sum();
  const Matrix<T> dcol = ConstMatrixMap<T>(weight.value.data.data(), out, in * k * k).transpose() * dy;  // [in k k, N plane]
  gx.reshape(in_shape_);
  std::fill(gx.data.begin(), gx.data.end(), T(0));
  // col2im: every column entry adds back to the input pixel it was read from
  for (int c = 0; c < in; ++c)
    for (int ki = 0; ki < k; ++ki)
      for (int kj = 0; kj < k; ++kj) {
        const T* row = dcol.row((c * k + ki) * k + kj).data();
        for (int s = 0; s < n; ++s) {
          T* dst = gx.data.data() + (static_cast<std::size_t>(s) * in + c) * h * w;
          for (int oy = 0; oy < ho; ++oy) {
            const int iy = oy * stride - padding + ki;
            if (iy < 0 || iy >= h) continue;
            for (int ox = 0; ox < wo; ++ox) {
              const int ix = ox * stride - padding + kj;
              if (ix >= 0 && ix < w) dst[iy * w + ix] += row[s * plane + oy * wo + ox];
            }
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
  MatrixMap<T> ym(y.data.data(), n, out);
  ym.noalias() = ConstMatrixMap<T>(x.data.data(), n, in) * ConstMatrixMap<T>(weight.value.data.data(), out, in).transpose();
  ym.rowwise() += Eigen::Map<const Vector<T>>(bias.value.data.data(), out).transpose();
}

template <class T>
void Linear<T>::backward(const Tensor<T>& gy, Tensor<T>& gx) {
  const int n = input_->shape[0];
  if (gy.shape != std::vector<int>{n, out}) throw std::invalid_argument("linear " + weight.name + ": gradient of shape " + shape_text(gy.shape));
  const ConstMatrixMap<T> dy(gy.data.data(), n, out);
  MatrixMap<T>(weight.grad.data.data(), out, in).noalias() += dy.transpose() * ConstMatrixMap<T>(input_->data.data(), n, in);
  Eigen::Map<Vector<T>>(bias.grad.data.data(), out) += dy.colwise().sum().transpose();
  gx.reshape(input_->shape);
  MatrixMap<T>(gx.data.data(), n, in).noalias() = dy * ConstMatrixMap<T>(weight.value.data.data(), out, in);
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
