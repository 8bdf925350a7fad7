#pragma once
// The layers of the game's networks (thesis 4.4.2): Conv2d (no padding by default), Linear, ReLU
// and Flatten, each with a batched forward pass that keeps what its backward pass needs, and a
// backward pass that returns the input's gradient and sets the parameters' gradients.
// Parameters use PyTorch's layouts: conv weight [out, in, kh, kw], linear weight [out, in].
// Templated on the scalar: float for training, double for the gradient checks' reference.
#include <memory>
#include <string>
#include <vector>

#include "nn/direct_conv.hpp"
#include "nn/kernels.hpp"
#include "nn/tensor.hpp"

namespace ta::nn {

// A trainable tensor and its gradient.
template <class T>
struct Parameter {
  std::string name;  // the state_dict key, e.g. "conv1.weight"
  Tensor<T> value, grad;
};

template <class T>
class Layer {
 public:
  virtual ~Layer() = default;
  virtual std::string type() const = 0;  // "conv2d", "linear", "relu", "flatten"
  // The output's shape for an input shape (the batch dimension first); throws for a mismatch.
  virtual std::vector<int> output_shape(const std::vector<int>& input) const = 0;
  virtual void forward(const Tensor<T>& in, Tensor<T>& out) = 0;
  // grad_out: dLoss/d(out) of the last forward; returns dLoss/d(in) in grad_in and replaces the
  // parameters' gradients with dLoss/d(parameter) (no pass spent zeroing them first).
  virtual void backward(const Tensor<T>& grad_out, Tensor<T>& grad_in) = 0;
  virtual std::vector<Parameter<T>*> parameters() { return {}; }
  // Frees what the last forward kept for backward (a large evaluation's buffers).
  virtual void release() {}
  // False for a network's first layer: its input is the picture, whose gradient nobody reads
  // (backward then leaves grad_in's values unspecified).
  bool needs_input_grad = true;
  // True while no backward follows the forward passes (Network::infer): a layer may skip what
  // only backward needs and use forward-only kernels.
  bool inference = false;
  // Conv2d and Linear: the ReLU after this layer is folded into it (Network's choice): forward
  // writes max(0, .), and backward takes the gradient of that output, passing it where positive.
  bool relu_output = false;
};

template <class T>
class Conv2d : public Layer<T> {
 public:
  Conv2d(std::string name, int in, int out, int kernel, int stride, int padding = 0);
  std::string type() const override { return "conv2d"; }
  std::vector<int> output_shape(const std::vector<int>& input) const override;
  void forward(const Tensor<T>& in, Tensor<T>& out) override;
  void backward(const Tensor<T>& grad_out, Tensor<T>& grad_in) override;
  std::vector<Parameter<T>*> parameters() override { return {&weight, &bias}; }
  void release() override {
    patches_ = {};
    rows_ = {};
    slices_ = {};
    direct_.clear();
    kept_for_backward_ = false;
    input_ = nullptr;
  }

  int in, out, kernel, stride, padding;
  Parameter<T> weight, bias;

 private:
  ConvShape shape_for(const std::vector<int>& input, const std::vector<int>& output) const;
  DirectConv* direct_for(const ConvShape& shape);
  int rebuilt_slice(const ConvShape& shape) const;  // the samples whose patches backward builds again at a time
  // one thread's share of the weights' gradient, samples [first, first + count), into `sum`
  // (`patches`: that thread's room for a slice of patches built again)
  void weight_gradient(const ConvShape& shape, int first, int count, T* patches, T* sum);
  std::vector<int> in_shape_;
  bool kept_for_backward_ = false;  // the last forward kept what backward needs (not an inference pass)
  // the first layer's training pass: the input (the caller's, alive until backward), whose
  // patches backward builds again slice by slice; null when the patches were kept
  const Tensor<T>* input_ = nullptr;
  const Tensor<T>* output_ = nullptr;  // the last forward's output (the caller's): a folded ReLU's signs
  // oneDNN's forward-only convolutions for the last few input shapes (null: none faster here)
  std::vector<std::pair<ConvShape, std::unique_ptr<DirectConv>>> direct_;
  AlignedVector<T> patches_;  // the last input's patches: [N * Ho * Wo, in * k * k], row-major
  AlignedVector<T> rows_;     // the output or its gradient as [N * Ho * Wo, out]
  AlignedVector<T> slices_;   // per thread: a few samples' patches built again, then its weights' and bias's gradients
};

template <class T>
class Linear : public Layer<T> {
 public:
  Linear(std::string name, int in, int out);
  std::string type() const override { return "linear"; }
  std::vector<int> output_shape(const std::vector<int>& input) const override;  // input (N, in)
  // in: (N, in), or (N, C, H, W) with C * H * W = in from a flatten folded into this layer
  void forward(const Tensor<T>& in, Tensor<T>& out) override;
  void backward(const Tensor<T>& grad_out, Tensor<T>& grad_in) override;
  std::vector<Parameter<T>*> parameters() override { return {&weight, &bias}; }

  int in, out;
  Parameter<T> weight, bias;

 private:
  const Tensor<T>* input_ = nullptr;  // the last forward's input, alive until backward (the caller's)
  const Tensor<T>* output_ = nullptr;  // and its output: a folded ReLU's signs
  Tensor<T> passed_;                   // the gradient where the folded ReLU passes it
};

template <class T>
class Relu : public Layer<T> {
 public:
  std::string type() const override { return "relu"; }
  std::vector<int> output_shape(const std::vector<int>& input) const override { return input; }
  void forward(const Tensor<T>& in, Tensor<T>& out) override;
  void backward(const Tensor<T>& grad_out, Tensor<T>& grad_in) override;

 private:
  const Tensor<T>* output_ = nullptr;  // the last forward's output: where it is positive, gradients pass
};

// (N, C, H, W) -> (N, C * H * W), in C, H, W order (as torch.flatten).
template <class T>
class Flatten : public Layer<T> {
 public:
  std::string type() const override { return "flatten"; }
  std::vector<int> output_shape(const std::vector<int>& input) const override;
  void forward(const Tensor<T>& in, Tensor<T>& out) override;
  void backward(const Tensor<T>& grad_out, Tensor<T>& grad_in) override;

 private:
  std::vector<int> in_shape_;
};

}  // namespace ta::nn
