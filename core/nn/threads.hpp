#pragma once
// How many threads the networks' matrix products and patch copies use (OpenMP inside core/nn's
// sources; 1 unless set). Results are deterministic for a thread count: the products' blocking
// depends on it, so different counts may round differently.
#include <functional>

namespace ta::nn {

void set_threads(int threads);  // clamped to [1, 64]
int threads();
// Applies the count to the libraries that keep their own (the kernels' Eigen, OpenMP); the network calls it
// before each pass, so a count set on one thread holds for passes run on another.
void apply_threads();
// body(i) for every i in [0, count), split over the networks' threads in fixed blocks (so bodies
// that only write their own items give the same result on any count); rethrows a body's exception.
void parallel_for(int count, const std::function<void(int)>& body);

}  // namespace ta::nn
