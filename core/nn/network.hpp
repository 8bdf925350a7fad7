#pragma once
// A network as a sequence of layers built from its architecture (the list of layers that the
// weights file stores, so a PyTorch user can build the same nn.Sequential), and the two
// architectures of the game: `thesis` (4.4.2) and `compact` (for two CPU cores).
#include <memory>
#include <numeric>
#include <string>
#include <vector>

#include "nn/layers.hpp"
#include "support/rng.hpp"

namespace ta::nn {

struct LayerSpec {
  std::string type;  // conv2d, linear, relu, flatten
  std::string name;  // conv2d and linear: the state_dict prefix ("conv1")
  int in = 0, out = 0, kernel = 0, stride = 1, padding = 0;
  bool operator==(const LayerSpec&) const = default;
};

struct Architecture {
  std::string name;            // "thesis", "compact", "strided", "grid" or "custom"
  std::vector<int> input;      // C, H, W of one sample
  std::vector<LayerSpec> layers;
  bool operator==(const Architecture&) const = default;
};

// conv 32@8x8/4, 64@4x4/2, 64@3x3/1, FC 3136->512, 512->actions on 6 x 84 x 84 (thesis 4.4.2).
Architecture thesis_architecture(int actions);
// The CPU default, for the fixed layout and for random ones (relaxed): 4 pixels a cell on
// 6 x 40 x 40; conv 32@4x4/4 gives one feature vector per board cell, a 1x1 conv 16@1x1 mixes it
// per cell (what lies there, against the goal image's patch), and three hidden layers of 256
// relate the player's cell to the goal's anywhere on the board: about 0.9 M multiply-adds per
// sample, a twelfth of the thesis network's 11 M.
Architecture compact_architecture(int actions);
// A smaller design whose strides cut board cells in halves: conv 8@4x4/2, 16@4x4/2, 16@3x3/1, FC 784->64, 64->actions on
// 6 x 42 x 42 (a cell is 4.2 pixels): about 0.65 M multiply-adds per sample; enough for the fixed
// layout, not for random ones (docs/networks.md).
Architecture strided_architecture(int actions);
// For random layouts, translation-equivariant: conv 32@4x4/4 (one vector per board cell), four
// 3x3 convolutions over the cell grid (padding 1, so each cell sees 9 x 9 cells around it), a
// 1x1 to 16 channels, FC 1600->256->actions: about 4.5 M multiply-adds a picture.
Architecture grid_architecture(int actions);

template <class T>
class Network {
 public:
  explicit Network(Architecture arch);  // throws std::invalid_argument if the layers do not chain
  Network(const Network& other);        // the same architecture and weights
  Network& operator=(const Network& other);

  const Architecture& architecture() const { return arch_; }
  int outputs() const { return outputs_; }
  // A batch (N, C, H, W) through every layer; the activations stay for backward().
  const Tensor<T>& forward(const Tensor<T>& x);
  // The same outputs when no backward() follows (a target network's pass, GPI's goal batch,
  // predict()): the layers skip what only backward needs and may use forward-only kernels, so the
  // values may differ from forward()'s in the last bits. backward() after it throws.
  const Tensor<T>& infer(const Tensor<T>& x);
  // dLoss/d(output) of the last forward: adds every parameter's gradient.
  void backward(const Tensor<T>& grad_out);
  // The outputs of a batch (N, C, H, W), row by row, forwarded in slices whose activations
  // fit kPredictBytes: evaluating thousands of boards costs what a slice costs, for any network.
  std::vector<T> predict(const Tensor<T>& x, double max_bytes = kPredictBytes);
  static constexpr double kPredictBytes = 128.0 * (1 << 20);
  // One picture's cost through the network (thesis: 11 M multiply-adds, 1.2 MB of activations).
  double multiply_adds() const { return std::accumulate(layer_multiply_adds_.begin(), layer_multiply_adds_.end(), 0.0); }
  const std::vector<double>& layer_multiply_adds() const { return layer_multiply_adds_; }  // per layer (0: relu, flatten)
  double activation_bytes() const { return activation_floats_ * sizeof(T); }  // outputs, conv patches and rows, the input
  // Layer i's output in the last forward (what a probe of dead ReLU units reads); a layer whose
  // ReLU is folded into it holds the ReLU's output, and the ReLU's is the same tensor; a flatten
  // before a linear layer gives its input, in its (N, C, H, W) shape.
  const Tensor<T>& activation(std::size_t i) const { return activations_.at(producer(i)); }
  std::size_t layer_count() const { return layers_.size(); }
  std::vector<Parameter<T>*> parameters();
  std::vector<const Parameter<T>*> parameters() const;
  void zero_grad();  // backward() sets the gradients anyway; for reading them before one
  // He initialisation: weights U(-sqrt(6/fan_in), sqrt(6/fan_in)), biases 0.
  void init(Rng& rng);
  // The weights of a network of the same architecture (another scalar type allowed).
  template <class U>
  void copy_weights(const Network<U>& other);

 private:
  void build();
  // layer i is not run: a ReLU that the layer before computes (one pass less each way; build()
  // chooses), or a flatten before a linear layer, which reads (N, C, H, W) as (N, C * H * W)
  bool folded(std::size_t i) const { return i > 0 && i < layers_.size() && (layers_[i - 1]->relu_output || flattens_for_linear(i)); }
  bool flattens_for_linear(std::size_t i) const { return i + 1 < layers_.size() && layers_[i]->type() == "flatten" && layers_[i + 1]->type() == "linear"; }
  std::size_t producer(std::size_t i) const { return folded(i) ? producer(i - 1) : i; }  // the layer whose output layer i's is
  const Tensor<T>& pass(const Tensor<T>& x, bool inference);
  Architecture arch_;
  int outputs_ = 0;  // the last layer's width, found when the layers are chained
  double activation_floats_ = 0;            // per picture, added up as the layers are chained
  std::vector<double> layer_multiply_adds_;  // per picture, each layer's
  std::vector<std::unique_ptr<Layer<T>>> layers_;
  std::vector<Tensor<T>> activations_;  // activations_[i] is layer i's output
  Tensor<T> grad_a_, grad_b_;
};

template <class T>
template <class U>
void Network<T>::copy_weights(const Network<U>& other) {
  if (!(other.architecture() == arch_)) throw std::invalid_argument("copy_weights: the architectures differ");
  auto mine = parameters();
  const auto theirs = other.parameters();
  for (std::size_t i = 0; i < mine.size(); ++i)
    for (std::size_t j = 0; j < mine[i]->value.size(); ++j) mine[i]->value.data[j] = static_cast<T>(theirs[i]->value.data[j]);
}

}  // namespace ta::nn
