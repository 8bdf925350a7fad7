#pragma once
// A float convolution's forward pass by oneDNN's direct kernels (it picks them for the CPU at run
// time), for passes no backward follows: a thesis update's target network, GPI's goal batch. It
// reads the input as it is (N, C, H, W) and writes the output so, reordering inside where its
// kernels want channel blocks. Cold caches, 2 threads, batch 32, against the patch-matrix product
// the layers train with: thesis conv1 0.91 vs 1.55 ms, conv2 0.56 vs 0.67, conv3 0.39 vs 0.46.
// Where patches do not overlap (kernel <= stride: compact conv1, 1 x 1) the product was faster.
#include <memory>

#include "nn/kernels.hpp"

namespace ta::nn {

class DirectConv {
 public:
  // nullptr when this build has no oneDNN, the patches do not overlap, or oneDNN has no direct
  // kernel for the shape here (its fallback is the same patch-matrix product, no faster); relu:
  // the output is max(0, .) of the convolution's
  static std::unique_ptr<DirectConv> make(const ConvShape& shape, int out, bool relu);
  ~DirectConv();
  DirectConv(const DirectConv&) = delete;
  DirectConv& operator=(const DirectConv&) = delete;

  // y (N, out, Ho, Wo) = the convolution of x (N, in, H, W) with weight [out, in, k, k] plus bias
  // (then max(0, .) if made so)
  void run(const float* x, const float* weight, const float* bias, float* y);

 private:
  struct Impl;
  explicit DirectConv(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace ta::nn
