#include "nn/layers.hpp"

#include <algorithm>
#include <functional>
#include <numeric>
#include <stdexcept>

#include "nn/kernels.hpp"
#include "nn/matrix_product.hpp"
#include "nn/layer_views.hpp"

namespace ta::nn {

std::string shape_text(const std::vector<int>& shape) {
  std::string s = "(";
  for (std::size_t i = 0; i < shape.size(); ++i) s += (i ? ", " : "") + std::to_string(shape[i]);
  return s + ")";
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
  // a flatten folded into this layer (Network's choice) hands over its (N, C, H, W) input
  const int features = x.shape.size() > 2 ? std::accumulate(x.shape.begin() + 1, x.shape.end(), 1, std::multiplies<>()) : in;
  y.reshape(output_shape(x.shape.size() > 2 ? std::vector<int>{x.shape[0], features} : x.shape));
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

template class Linear<float>;
template class Linear<double>;
template class Relu<float>;
template class Relu<double>;
template class Flatten<float>;
template class Flatten<double>;

}  // namespace ta::nn
