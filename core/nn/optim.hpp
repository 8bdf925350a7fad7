#pragma once
// Losses (mean over the elements, as PyTorch's defaults) with their gradients, and Adam.
#include <vector>

#include "nn/layers.hpp"

namespace ta::nn {

// Smooth L1 (Huber with beta = 1): 0.5 d^2 where |d| < 1, else |d| - 0.5. Writes dLoss/dpred.
template <class T>
T huber_loss(const Tensor<T>& pred, const Tensor<T>& target, Tensor<T>& grad);
template <class T>
T mse_loss(const Tensor<T>& pred, const Tensor<T>& target, Tensor<T>& grad);

// Adam (Kingma and Ba; PyTorch's update, bias-corrected, no weight decay).
template <class T>
class Adam {
 public:
  explicit Adam(std::vector<Parameter<T>*> params, double lr = 1e-4, double beta1 = 0.9, double beta2 = 0.999, double eps = 1e-8);
  void set_learning_rate(double lr) { lr_ = lr; }
  void step();  // one update from the parameters' gradients
  long steps() const { return t_; }

 private:
  std::vector<Parameter<T>*> params_;
  double lr_, beta1_, beta2_, eps_;
  std::vector<AlignedVector<T>> m_, v_;
  long t_ = 0;
};

}  // namespace ta::nn
