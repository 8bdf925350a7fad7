#include "nn/network.hpp"

#include <algorithm>
#include <cmath>

#include "nn/threads.hpp"

namespace ta::nn {

namespace {

LayerSpec conv(const char* name, int in, int out, int kernel, int stride) { return {"conv2d", name, in, out, kernel, stride, 0}; }
LayerSpec padded_conv(const char* name, int in, int out, int kernel) { return {"conv2d", name, in, out, kernel, 1, kernel / 2}; }
LayerSpec linear(const char* name, int in, int out) { return {"linear", name, in, out, 0, 1, 0}; }
LayerSpec relu() { return {"relu", "", 0, 0, 0, 1, 0}; }
LayerSpec flatten() { return {"flatten", "", 0, 0, 0, 1, 0}; }

}  // namespace

Architecture thesis_architecture(int actions) {
  return {"thesis", {6, 84, 84},
          {conv("conv1", 6, 32, 8, 4), relu(), conv("conv2", 32, 64, 4, 2), relu(), conv("conv3", 64, 64, 3, 1), relu(), flatten(),
           linear("linear1", 3136, 512), relu(), linear("linear2", 512, actions)}};
}

Architecture compact_architecture(int actions) {
  return {"compact", {6, 40, 40},
          {conv("conv1", 6, 32, 4, 4), relu(), conv("conv2", 32, 16, 1, 1), relu(), flatten(), linear("linear1", 1600, 256), relu(),
           linear("linear2", 256, 256), relu(), linear("linear3", 256, 256), relu(), linear("linear4", 256, actions)}};
}

Architecture strided_architecture(int actions) {
  return {"strided", {6, 42, 42},
          {conv("conv1", 6, 8, 4, 2), relu(), conv("conv2", 8, 16, 4, 2), relu(), conv("conv3", 16, 16, 3, 1), relu(), flatten(),
           linear("linear1", 784, 64), relu(), linear("linear2", 64, actions)}};
}

Architecture grid_architecture(int actions) {
  return {"grid", {6, 40, 40},
          {conv("conv1", 6, 32, 4, 4), relu(), padded_conv("conv2", 32, 32, 3), relu(), padded_conv("conv3", 32, 32, 3), relu(), padded_conv("conv4", 32, 32, 3),
           relu(), padded_conv("conv5", 32, 32, 3), relu(), conv("conv6", 32, 16, 1, 1), relu(), flatten(), linear("linear1", 1600, 256), relu(),
           linear("linear2", 256, actions)}};
}

template <class T>
Network<T>::Network(Architecture arch) : arch_(std::move(arch)) {
  build();
}

template <class T>
Network<T>::Network(const Network& other) : arch_(other.arch_) {
  build();
  copy_weights(other);
}

template <class T>
Network<T>& Network<T>::operator=(const Network& other) {
  if (this != &other) {
    arch_ = other.arch_;
    build();
    copy_weights(other);
  }
  return *this;
}

template <class T>
void Network<T>::build() {
  layers_.clear();
  if (arch_.input.size() != 3) throw std::invalid_argument("an architecture's input is C, H, W");
  std::vector<int> shape{1, arch_.input[0], arch_.input[1], arch_.input[2]};
  layer_multiply_adds_.clear();
  activation_floats_ = static_cast<double>(arch_.input[0]) * arch_.input[1] * arch_.input[2];
  for (std::size_t i = 0; i < arch_.layers.size(); ++i) {
    const LayerSpec& s = arch_.layers[i];
    if (s.type == "conv2d") layers_.push_back(std::make_unique<Conv2d<T>>(s.name, s.in, s.out, s.kernel, s.stride, s.padding));
    else if (s.type == "linear") layers_.push_back(std::make_unique<Linear<T>>(s.name, s.in, s.out));
    else if (s.type == "relu") layers_.push_back(std::make_unique<Relu<T>>());
    else if (s.type == "flatten") layers_.push_back(std::make_unique<Flatten<T>>());
    else throw std::invalid_argument("unknown layer type '" + s.type + "' (conv2d, linear, relu, flatten)");
    try {
      shape = layers_.back()->output_shape(shape);  // throws when the layers do not chain
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("layer " + std::to_string(i) + " (" + s.type + (s.name.empty() ? "" : " " + s.name) + ") does not take what the layer before gives, " +
                                  shape_text(shape) + ": " + e.what());
    }
    double size = 1;
    for (std::size_t d = 1; d < shape.size(); ++d) size *= shape[d];
    activation_floats_ += size;
    double macs = 0;
    if (s.type == "linear") macs = static_cast<double>(s.in) * s.out;
    if (s.type == "conv2d") {
      const double plane = static_cast<double>(shape[2]) * shape[3], patch = static_cast<double>(s.in) * s.kernel * s.kernel;
      macs = plane * s.out * patch;
      activation_floats_ += plane * (patch + s.out);  // the patch matrix and the rows before the transpose
    }
    layer_multiply_adds_.push_back(macs);
  }
  if (arch_.layers.empty()) throw std::invalid_argument("an architecture needs at least one layer");
  if (shape.size() != 2) throw std::invalid_argument("a network must end in (N, outputs), not " + shape_text(shape));
  outputs_ = shape[1];
  if (!layers_.empty()) layers_.front()->needs_input_grad = false;
  for (std::size_t i = 1; i < layers_.size(); ++i)
    layers_[i - 1]->relu_output = layers_[i]->type() == "relu" && (layers_[i - 1]->type() == "conv2d" || layers_[i - 1]->type() == "linear");
  activations_.assign(layers_.size(), {});
}

template <class T>
const Tensor<T>& Network<T>::forward(const Tensor<T>& x) {
  return pass(x, false);
}

template <class T>
const Tensor<T>& Network<T>::infer(const Tensor<T>& x) {
  return pass(x, true);
}

template <class T>
const Tensor<T>& Network<T>::pass(const Tensor<T>& x, bool inference) {
  if (x.shape.size() != 4 || x.shape[1] != arch_.input[0] || x.shape[2] != arch_.input[1] || x.shape[3] != arch_.input[2])
    throw std::invalid_argument("the network takes (N, " + std::to_string(arch_.input[0]) + ", " + std::to_string(arch_.input[1]) + ", " +
                                std::to_string(arch_.input[2]) + "), got " + shape_text(x.shape));
  apply_threads();
  const Tensor<T>* in = &x;
  for (std::size_t i = 0; i < layers_.size(); ++i) {
    if (folded(i)) continue;  // the layer before wrote its output, or it is its input
    layers_[i]->inference = inference;
    layers_[i]->forward(*in, activations_[i]);
    in = &activations_[i];
  }
  return *in;
}

template <class T>
std::vector<T> Network<T>::predict(const Tensor<T>& x, double max_bytes) {
  const int n = x.shape.empty() ? 0 : x.shape[0], slice = static_cast<int>(std::clamp(max_bytes / std::max(1.0, activation_bytes()), 1.0, static_cast<double>(std::max(n, 1))));
  if (x.shape.size() != 4 || slice >= n) {  // one pass (infer() names a shape that does not fit)
    const Tensor<T>& y = infer(x);
    return std::vector<T>(y.data.begin(), y.data.end());
  }
  const std::size_t picture = x.size() / static_cast<std::size_t>(n);
  std::vector<T> out;
  out.reserve(static_cast<std::size_t>(n) * static_cast<std::size_t>(outputs_));
  Tensor<T> part;
  for (int first = 0; first < n; first += slice) {
    const int count = std::min(slice, n - first);
    part.reshape({count, x.shape[1], x.shape[2], x.shape[3]});
    std::copy_n(x.data.begin() + static_cast<std::ptrdiff_t>(picture * static_cast<std::size_t>(first)), picture * static_cast<std::size_t>(count), part.data.begin());
    const Tensor<T>& y = infer(part);
    out.insert(out.end(), y.data.begin(), y.data.end());
  }
  // a network kept for playing holds no slice-sized buffers (three thesis networks: 0.8 GB)
  for (auto& l : layers_) l->release();
  activations_.assign(layers_.size(), {});
  return out;
}

template <class T>
void Network<T>::backward(const Tensor<T>& grad_out) {
  apply_threads();
  const Tensor<T>* g = &grad_out;
  for (std::size_t i = layers_.size(); i-- > 0;) {
    if (folded(i)) continue;  // the layer before passes the gradient where its output is positive, or it passes unchanged
    Tensor<T>& next = g == &grad_a_ ? grad_b_ : grad_a_;
    layers_[i]->backward(*g, next);
    g = &next;
  }
}

template <class T>
std::vector<Parameter<T>*> Network<T>::parameters() {
  std::vector<Parameter<T>*> out;
  for (auto& l : layers_)
    for (auto* p : l->parameters()) out.push_back(p);
  return out;
}

template <class T>
std::vector<const Parameter<T>*> Network<T>::parameters() const {
  std::vector<const Parameter<T>*> out;
  for (const auto& l : layers_)
    for (auto* p : l->parameters()) out.push_back(p);
  return out;
}

template <class T>
void Network<T>::zero_grad() {
  for (auto* p : parameters()) std::fill(p->grad.data.begin(), p->grad.data.end(), T(0));
}

template <class T>
void Network<T>::init(Rng& rng) {
  // parameters come in (weight, bias) pairs; fan_in is the weight's elements per output unit
  auto params = parameters();
  for (std::size_t i = 0; i + 1 < params.size(); i += 2) {
    Parameter<T>& w = *params[i];
    Parameter<T>& b = *params[i + 1];
    // He initialisation: variance 2 / fan_in keeps the signal's scale through the ReLUs (PyTorch's
    // default, variance 1 / (3 fan_in), shrinks it sixfold a layer: five layers leave outputs that
    // hardly depend on the picture)
    const double bound = std::sqrt(6.0 / static_cast<double>(w.value.per_sample()));
    for (T& v : w.value.data) v = static_cast<T>((2 * rng.uniform() - 1) * bound);
    std::fill(b.value.data.begin(), b.value.data.end(), T(0));
  }
}

template class Network<float>;
template class Network<double>;

}  // namespace ta::nn
