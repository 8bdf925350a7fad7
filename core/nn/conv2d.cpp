// Conv2d's passes: oneDNN's direct convolution where it is faster, else patches and one product.
// The product path runs sample-parallel: every thread takes the same share of the batch in each
// pass, so a sample's patches, outputs and gradients stay in the cache of the core that wrote them
// (compact conv1's patches took 92 us to write after the other core's product had read them, 32 us
// when the same core had; docs/benchmarks.md).
#include <algorithm>
#include <stdexcept>
#include <type_traits>

#include "nn/kernels.hpp"
#include "nn/layers.hpp"
#include "nn/matrix_product.hpp"
#include "nn/threads.hpp"
#include "nn/layer_views.hpp"

namespace ta::nn {
namespace {

struct Share {  // one thread's samples: [first, first + count)
  int first, count;
};

int parts_for(int n) { return std::clamp(threads(), 1, std::max(n, 1)); }
Share share(int part, int parts, int n) { return {part * n / parts, (part + 1) * n / parts - part * n / parts}; }

std::size_t at(int i, std::size_t j) { return static_cast<std::size_t>(i) * j; }

ConvShape of_samples(ConvShape cs, int count) {  // the same convolution over `count` of the samples
  cs.n = count;
  return cs;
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
  y.reshape(os);
  // oneDNN's direct kernels, where it has them, skip the patch matrix's round trip through memory
  // (the same values within float rounding): when no backward follows, and on the first layer,
  // whose backward needs the patches only for the weights' gradient and builds them again in
  // slices that stay in cache (thesis conv1's two passes 2.2 vs 2.6 ms). Elsewhere the input's
  // gradient needs every patch's, and keeping the patches costs less than building them twice.
  if constexpr (std::is_same_v<T, float>)
    if (this->inference || !this->needs_input_grad)
      if (DirectConv* direct = direct_for(cs)) {
        direct->run(x.data.data(), weight.value.data.data(), bias.value.data.data(), y.data.data());
        if (!this->inference) input_ = &x;
        return;
      }
  const int n = cs.n, plane = cs.ho * cs.wo, ckk = in * kernel * kernel, parts = parts_for(n);
  // the patch matrix: row (sample, oy, ox), column (c, ki, kj), so the products' long side is the
  // batch's pixels (the micro-kernel stays full for the few output channels of the compact network)
  patches_.resize(at(n * plane, static_cast<std::size_t>(ckk)));
  rows_.resize(at(n * plane, static_cast<std::size_t>(out)));
  const std::size_t picture = x.size() / static_cast<std::size_t>(n), image = y.size() / static_cast<std::size_t>(n);
  parallel_for(parts, [&](int part) {
    const Share s = share(part, parts, n);
    const std::size_t row = at(s.first, static_cast<std::size_t>(plane));
    const MatrixRef<T> rows = rows_of(rows_, row, s.count * plane, out);
    kernels<T>().im2row(of_samples(cs, s.count), x.data.data() + at(s.first, picture), rows_of(patches_, row, s.count * plane, ckk).data);
    multiply(rows_of(std::as_const(patches_), row, s.count * plane, ckk), Transpose::No, in_view(weight.value.data, out, ckk), Transpose::Yes, rows, Accumulate::No);
    kernels<T>().rows_to_planes(rows.data, bias.value.data.data(), s.count, plane, out, this->relu_output, y.data.data() + at(s.first, image));
  });
}

template <class T>
int Conv2d<T>::rebuilt_slice(const ConvShape& cs) const {
  // a few samples' patches at a time, about 2.5 MB, so the product reads them from cache
  const std::size_t patch_rows = at(cs.ho * cs.wo, static_cast<std::size_t>(in * kernel * kernel));
  return static_cast<int>(std::clamp<std::size_t>((std::size_t{5} << 19) / (patch_rows * sizeof(T)), 1, static_cast<std::size_t>(cs.n)));
}

template <class T>
void Conv2d<T>::backward(const Tensor<T>& gy, Tensor<T>& gx) {
  const std::vector<int> os = output_shape(in_shape_);
  const ConvShape cs = shape_for(in_shape_, os);
  const int n = cs.n, plane = cs.ho * cs.wo, ckk = in * kernel * kernel, parts = parts_for(n);
  if (gy.shape != os) throw std::invalid_argument("conv2d " + weight.name + ": gradient of shape " + shape_text(gy.shape) + ", expected " + shape_text(os));
  if (!kept_for_backward_) throw std::logic_error("conv2d " + weight.name + ": backward() after a forward pass for inference");
  rows_.resize(at(n * plane, static_cast<std::size_t>(out)));
  gx.reshape(in_shape_);
  // per thread: the patches it builds again (after a direct forward), then its weights' and bias's gradients
  const std::size_t rebuilt = input_ ? at(rebuilt_slice(cs), at(plane, static_cast<std::size_t>(ckk))) : 0;
  const std::size_t per_part = rebuilt + weight.grad.size() + bias.grad.size();
  slices_.resize(per_part * static_cast<std::size_t>(parts));
  const std::size_t picture = gx.size() / static_cast<std::size_t>(n), image = gy.size() / static_cast<std::size_t>(n);
  parallel_for(parts, [&](int part) {
    const Share s = share(part, parts, n);
    T* own = slices_.data() + per_part * static_cast<std::size_t>(part);
    T* weight_sum = own + rebuilt;
    const std::size_t row = at(s.first, static_cast<std::size_t>(plane));
    const MatrixRef<const T> rows = rows_of(std::as_const(rows_), row, s.count * plane, out);
    // dLoss/dY as [samples * plane, out], through the folded ReLU
    kernels<T>().planes_to_rows(gy.data.data() + at(s.first, image), this->relu_output ? output_->data.data() + at(s.first, image) : nullptr, s.count, plane, out,
                                rows_.data() + row * static_cast<std::size_t>(out));
    kernels<T>().column_sums(rows.data, rows.rows, out, weight_sum + weight.grad.size());
    weight_gradient(cs, s.first, s.count, own, weight_sum);
    if (!this->needs_input_grad) return;  // the network's input: nobody reads its gradient
    // dLoss/d(patches), over this share's patches (no longer needed), then every patch entry adds
    // back to the pixel it was read from
    const MatrixRef<T> patch_grads = rows_of(patches_, row, s.count * plane, ckk);
    multiply(rows, Transpose::No, in_view(weight.value.data, out, ckk), Transpose::No, patch_grads, Accumulate::No);
    kernels<T>().row2im(of_samples(cs, s.count), patch_grads.data, gx.data.data() + at(s.first, picture));
  });
  // the threads' sums added in thread order: the result depends on the thread count only, as the products' blocking does
  auto add_in_order = [&](Tensor<T>& grad, std::size_t offset) {
    for (int part = 0; part < parts; ++part) {
      const T* sum = slices_.data() + per_part * static_cast<std::size_t>(part) + rebuilt + offset;
      for (std::size_t i = 0; i < grad.size(); ++i) grad.data[i] = part ? grad.data[i] + sum[i] : sum[i];
    }
  };
  add_in_order(weight.grad, 0);
  add_in_order(bias.grad, weight.grad.size());
}

template <class T>
void Conv2d<T>::weight_gradient(const ConvShape& cs, int first, int count, T* patches, T* sum) {
  const int plane = cs.ho * cs.wo, ckk = in * kernel * kernel;
  const std::size_t row = at(first, static_cast<std::size_t>(plane));
  const MatrixRef<T> into{sum, weight.grad.size(), out, ckk};
  if (!input_) {  // the kept patches
    multiply(rows_of(std::as_const(rows_), row, count * plane, out), Transpose::Yes, rows_of(std::as_const(patches_), row, count * plane, ckk), Transpose::No, into, Accumulate::No);
    return;
  }
  // the first layer after a direct forward: its patches built again, slice by slice
  const int slice = rebuilt_slice(cs);
  const std::size_t picture = at(in * cs.h, static_cast<std::size_t>(cs.w)), patch_rows = at(plane, static_cast<std::size_t>(ckk));
  std::fill_n(sum, weight.grad.size(), T(0));
  for (int s = first; s < first + count; s += slice) {
    const int some = std::min(slice, first + count - s);
    kernels<T>().im2row(of_samples(cs, some), input_->data.data() + at(s, picture), patches);
    multiply(rows_of(std::as_const(rows_), at(s, static_cast<std::size_t>(plane)), some * plane, out), Transpose::Yes,
             MatrixRef<const T>{patches, at(some, patch_rows), some * plane, ckk}, Transpose::No, into, Accumulate::Yes);
  }
}

template class Conv2d<float>;
template class Conv2d<double>;

}  // namespace ta::nn
