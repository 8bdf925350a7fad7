#include "nn/optim.hpp"

#include <cmath>
#include <stdexcept>

#include "nn/kernels.hpp"

namespace ta::nn {
namespace {

template <class T>
void check_same(const Tensor<T>& pred, const Tensor<T>& target) {
  if (pred.shape != target.shape) throw std::invalid_argument("loss: prediction " + shape_text(pred.shape) + " and target " + shape_text(target.shape) + " differ");
  if (pred.size() == 0) throw std::invalid_argument("loss of an empty batch");
}

}  // namespace

template <class T>
T huber_loss(const Tensor<T>& pred, const Tensor<T>& target, Tensor<T>& grad) {
  check_same(pred, target);
  grad = Tensor<T>(pred.shape);
  const T n = static_cast<T>(pred.size());
  T loss = 0;
  for (std::size_t i = 0; i < pred.size(); ++i) {
    const T d = pred.data[i] - target.data[i];
    if (std::abs(d) < T(1)) {
      loss += T(0.5) * d * d;
      grad.data[i] = d / n;
    } else {
      loss += std::abs(d) - T(0.5);
      grad.data[i] = (d > 0 ? T(1) : T(-1)) / n;
    }
  }
  return loss / n;
}

template <class T>
T mse_loss(const Tensor<T>& pred, const Tensor<T>& target, Tensor<T>& grad) {
  check_same(pred, target);
  grad = Tensor<T>(pred.shape);
  const T n = static_cast<T>(pred.size());
  T loss = 0;
  for (std::size_t i = 0; i < pred.size(); ++i) {
    const T d = pred.data[i] - target.data[i];
    loss += d * d;
    grad.data[i] = T(2) * d / n;
  }
  return loss / n;
}

template <class T>
Adam<T>::Adam(std::vector<Parameter<T>*> params, double lr, double beta1, double beta2, double eps)
    : params_(std::move(params)), lr_(lr), beta1_(beta1), beta2_(beta2), eps_(eps) {
  if (!(lr > 0) || !(beta1 >= 0 && beta1 < 1) || !(beta2 >= 0 && beta2 < 1) || !(eps > 0)) throw std::invalid_argument("Adam: lr > 0, betas in [0, 1), eps > 0");
  for (const auto* p : params_) {
    m_.emplace_back(p->value.size(), T(0));
    v_.emplace_back(p->value.size(), T(0));
  }
}

template <class T>
void Adam<T>::step() {
  ++t_;
  const double c1 = 1 - std::pow(beta1_, static_cast<double>(t_)), c2 = 1 - std::pow(beta2_, static_cast<double>(t_));
  const T b1 = static_cast<T>(beta1_), b2 = static_cast<T>(beta2_), step = static_cast<T>(lr_ / c1), eps = static_cast<T>(eps_);
  const AdamConstants<T> c{b1, b2, step, static_cast<T>(std::sqrt(c2)), eps};
  for (std::size_t k = 0; k < params_.size(); ++k) kernels<T>().adam(c, params_[k]->value.data.data(), m_[k].data(), v_[k].data(), params_[k]->grad.data.data(), m_[k].size());
}

template float huber_loss(const Tensor<float>&, const Tensor<float>&, Tensor<float>&);
template double huber_loss(const Tensor<double>&, const Tensor<double>&, Tensor<double>&);
template float mse_loss(const Tensor<float>&, const Tensor<float>&, Tensor<float>&);
template double mse_loss(const Tensor<double>&, const Tensor<double>&, Tensor<double>&);
template class Adam<float>;
template class Adam<double>;

}  // namespace ta::nn
