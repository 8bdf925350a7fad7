#include "nn/layers.hpp"

#include <algorithm>
#include <stdexcept>
#include <type_traits>

#include "nn/kernels.hpp"
#include "nn/matrix_product.hpp"
#include "nn/threads.hpp"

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

template <class T>
ConvShape Conv2d<T>::shape_for(const std::vector<int>& x, const std::vector<int>& y) const {
  return {x[0], in, x[2], x[3], kernel, stride, padding, y[2], y[3]};
}

template <class T>
DirectConv* Conv2d<T>::direct_for(const ConvShape& cs) {
  constexpr std::size_t kShapes = 4;  // a learner's batch, its GPI goal counts, an evaluation's slices
  for (auto& [shape, conv] : direct_)
    if (shape == cs) return conv.get();
  if (direct_.size() == kShapes) direct_.erase(direct_.begin());  // the oldest
  direct_.emplace_back(cs, DirectConv::make(cs, out, this->relu_output));
  return direct_.back().second.get();
}

template <class T>
void Conv2d<T>::forward(const Tensor<T>& x, Tensor<T>& y) {
  const std::vector<int> os = output_shape(x.shape);
  in_shape_ = x.shape;
  const ConvShape cs = shape_for(x.shape, os);
  kept_for_backward_ = !this->inference;
  input_ = nullptr;
  output_ = &y;
  // oneDNN's direct kernels, where it has them, skip the patch matrix's round trip through memory
  // (the same values within float rounding): when no backward follows, and on the first layer,
  // whose backward needs the patches only for the weights' gradient and builds them again in
  // slices that stay in cache (thesis conv1's two passes 2.2 vs 2.6 ms). Elsewhere the input's
  // gradient needs every patch's, and keeping the patches costs less than building them twice.
  if constexpr (std::is_same_v<T, float>)
    if (this->inference || !this->needs_input_grad)
      if (DirectConv* direct = direct_for(cs)) {
        y.reshape(os);
        direct->run(x.data.data(), weight.value.data.data(), bias.value.data.data(), y.data.data());
        if (!this->inference) input_ = &x;
        return;
      }
  const int n = cs.n, plane = cs.ho * cs.wo, ckk = in * kernel * kernel;
  // the patch matrix: row (sample, oy, ox), column (c, ki, kj), so the products' long side is the
  // batch's pixels (the micro-kernel stays full for the few output channels of the compact network)
  patches_.resize(static_cast<std::size_t>(n) * static_cast<std::size_t>(plane) * static_cast<std::size_t>(ckk));
  kernels<T>().im2row(cs, x.data.data(), patches_.data());
  rows_.resize(static_cast<std::size_t>(n) * static_cast<std::size_t>(plane) * static_cast<std::size_t>(out));
  multiply(in_view(patches_, n * plane, ckk), Transpose::No, in_view(weight.value.data, out, ckk), Transpose::Yes, out_view(rows_, n * plane, out), Accumulate::No);
  y.reshape(os);
  kernels<T>().rows_to_planes(rows_.data(), bias.value.data.data(), n, plane, out, this->relu_output, y.data.data());
}

template <class T>
void Conv2d<T>::backward(const Tensor<T>& gy, Tensor<T>& gx) {
  const std::vector<int> os = output_shape(in_shape_);
  const ConvShape cs = shape_for(in_shape_, os);
  const int n = cs.n, plane = cs.ho * cs.wo, ckk = in * kernel * kernel;
  if (gy.shape != os) throw std::invalid_argument("conv2d " + weight.name + ": gradient of shape " + shape_text(gy.shape) + ", expected " + shape_text(os));
  if (!kept_for_backward_) throw std::logic_error("conv2d " + weight.name + ": backward() after a forward pass for inference");
  rows_.resize(static_cast<std::size_t>(n) * static_cast<std::size_t>(plane) * static_cast<std::size_t>(out));
  // dLoss/dY as [N * plane, out], through the folded ReLU
  kernels<T>().planes_to_rows(gy.data.data(), this->relu_output ? output_->data.data() : nullptr, n, plane, out, rows_.data());
  if (input_) weight_gradient_in_slices(cs);
  else multiply(in_view(rows_, n * plane, out), Transpose::Yes, in_view(patches_, n * plane, ckk), Transpose::No, out_view(weight.grad.data, out, ckk), Accumulate::No);
  kernels<T>().column_sums(rows_.data(), n * plane, out, bias.grad.data.data());
  gx.reshape(in_shape_);
  if (!this->needs_input_grad) return;  // the network's input: nobody reads its gradient
  // dLoss/d(patches), then every patch entry adds back to the pixel it was read from
  AlignedVector<T>& dp = patches_;  // the patches are no longer needed
  multiply(in_view(rows_, n * plane, out), Transpose::No, in_view(weight.value.data, out, ckk), Transpose::No, out_view(dp, n * plane, ckk), Accumulate::No);
  kernels<T>().row2im(cs, dp.data(), gx.data.data());
}

template <class T>
void Conv2d<T>::weight_gradient_in_slices(const ConvShape& cs) {
  // each thread its own share of the samples, a few at a time (about 2.5 MB of patches, so the
  // product reads them from cache), into its own sum; the sums are added in thread order, so the
  // result depends on the thread count only, as the products' blocking does
  const int parts = threads(), plane = cs.ho * cs.wo, ckk = in * kernel * kernel;
  const std::size_t patch_row = static_cast<std::size_t>(plane) * static_cast<std::size_t>(ckk);
  const int slice = static_cast<int>(std::clamp<std::size_t>((std::size_t{5} << 19) / (patch_row * sizeof(T)), 1, static_cast<std::size_t>(cs.n)));
  const std::size_t per_part = static_cast<std::size_t>(slice) * patch_row + weight.grad.size();
  slices_.resize(per_part * static_cast<std::size_t>(parts));
  const std::size_t picture = static_cast<std::size_t>(in) * static_cast<std::size_t>(cs.h) * static_cast<std::size_t>(cs.w);
  parallel_for(parts, [&](int part) {
    T* patches = slices_.data() + per_part * static_cast<std::size_t>(part);
    T* sum = patches + static_cast<std::size_t>(slice) * patch_row;
    const int first = part * cs.n / parts, last = (part + 1) * cs.n / parts;
    std::fill_n(sum, weight.grad.size(), T(0));
    for (int s = first; s < last; s += slice) {
      ConvShape some = cs;
      some.n = std::min(slice, last - s);
      kernels<T>().im2row(some, input_->data.data() + picture * static_cast<std::size_t>(s), patches);
      const MatrixRef<const T> rows{rows_.data() + static_cast<std::size_t>(s) * static_cast<std::size_t>(plane) * static_cast<std::size_t>(out),
                                    static_cast<std::size_t>(some.n) * static_cast<std::size_t>(plane) * static_cast<std::size_t>(out), some.n * plane, out};
      multiply(rows, Transpose::Yes, MatrixRef<const T>{patches, static_cast<std::size_t>(some.n) * patch_row, some.n * plane, ckk}, Transpose::No,
               MatrixRef<T>{sum, weight.grad.size(), out, ckk}, Accumulate::Yes);
    }
  });
  std::copy_n(slices_.data() + static_cast<std::size_t>(slice) * patch_row, weight.grad.size(), weight.grad.data.data());
  for (int part = 1; part < parts; ++part) {
    const T* sum = slices_.data() + per_part * static_cast<std::size_t>(part) + static_cast<std::size_t>(slice) * patch_row;
    for (std::size_t i = 0; i < weight.grad.size(); ++i) weight.grad.data[i] += sum[i];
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
  output_ = &y;
  const int n = x.shape[0];
  multiply(in_view(x.data, n, in), Transpose::No, in_view(weight.value.data, out, in), Transpose::Yes, out_view(y.data, n, out), Accumulate::No);
  kernels<T>().add_to_rows(y.data.data(), n, out, bias.value.data.data(), this->relu_output);
}

template <class T>
void Linear<T>::backward(const Tensor<T>& gy_out, Tensor<T>& gx) {
  const int n = input_->shape[0];
  if (gy_out.shape != std::vector<int>{n, out}) throw std::invalid_argument("linear " + weight.name + ": gradient of shape " + shape_text(gy_out.shape));
  if (this->relu_output) {  // through the folded ReLU
    passed_.reshape(gy_out.shape);
    kernels<T>().relu_backward(output_->data.data(), gy_out.data.data(), gy_out.size(), passed_.data.data());
  }
  const Tensor<T>& gy = this->relu_output ? passed_ : gy_out;
  multiply(in_view(gy.data, n, out), Transpose::Yes, in_view(input_->data, n, in), Transpose::No, out_view(weight.grad.data, out, in), Accumulate::No);
  kernels<T>().column_sums(gy.data.data(), n, out, bias.grad.data.data());
  gx.reshape(input_->shape);
  multiply(in_view(gy.data, n, out), Transpose::No, in_view(weight.value.data, out, in), Transpose::No, out_view(gx.data, n, in), Accumulate::No);
}

template <class T>
void Relu<T>::forward(const Tensor<T>& x, Tensor<T>& y) {
  y.reshape(x.shape);
  kernels<T>().relu(x.data.data(), x.size(), y.data.data());
  output_ = &y;
}

template <class T>
void Relu<T>::backward(const Tensor<T>& gy, Tensor<T>& gx) {
  if (!output_ || gy.size() != output_->size()) throw std::invalid_argument("relu: gradient of shape " + shape_text(gy.shape));
  gx.reshape(gy.shape);
  kernels<T>().relu_backward(output_->data.data(), gy.data.data(), gx.size(), gx.data.data());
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
