// The kernel variants (nn/kernels.hpp): the fastest one the CPU runs is in use, others can be
// chosen and unknown ones are refused; with every variant a training step of the compact network
// is the same bit for bit when repeated (per thread count), and the variants agree with each other.
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "kernel_variants.hpp"
#include "nn/matrix_product.hpp"
#include "nn/network.hpp"
#include "nn/optim.hpp"
#include "nn/threads.hpp"

using namespace ta;

namespace {

struct Step {
  std::vector<float> computed;  // the outputs and the gradients
  std::vector<float> after;     // the weights and outputs after Adam's step
};

// The compact network's outputs and gradients, then its weights and outputs after one Huber-loss
// Adam step, on a batch of 5.
Step training_step(int threads) {
  nn::set_threads(threads);
  Rng rng(11);
  nn::Network<float> net(nn::compact_architecture(4));
  net.init(rng);
  nn::Tensor<float> x({5, 6, 40, 40}), target({5, 4}), grad;
  for (float& v : x.data) v = static_cast<float>(rng.uniform());
  for (float& v : target.data) v = static_cast<float>(2 * rng.uniform() - 1);
  nn::Adam<float> adam(net.parameters(), 1e-3);
  net.zero_grad();
  const nn::Tensor<float>& y = net.forward(x);
  Step step{std::vector<float>(y.data.begin(), y.data.end()), {}};
  nn::huber_loss(y, target, grad);
  net.backward(grad);
  for (const auto* p : net.parameters()) step.computed.insert(step.computed.end(), p->grad.data.begin(), p->grad.data.end());
  adam.step();
  for (const auto* p : net.parameters()) step.after.insert(step.after.end(), p->value.data.begin(), p->value.data.end());
  const nn::Tensor<float>& after = net.forward(x);
  step.after.insert(step.after.end(), after.data.begin(), after.data.end());
  nn::set_threads(1);
  return step;
}

}  // namespace

TEST_CASE("kernel variants: generic always, the fastest the CPU runs in use, unknown names refused naming the choices") {
  const std::vector<std::string> variants = nn::kernel_variants();
  REQUIRE(!variants.empty());
  CHECK(variants.front() == "generic");
  CHECK(nn::kernel_variant() == variants.back());
#if defined(__x86_64__)
  __builtin_cpu_init();
  CHECK((std::find(variants.begin(), variants.end(), "avx2") != variants.end()) == (__builtin_cpu_supports("x86-64-v3") != 0));
  CHECK((std::find(variants.begin(), variants.end(), "avx512") != variants.end()) == (__builtin_cpu_supports("x86-64-v4") != 0));
#endif
  CHECK_THROWS_WITH_AS(nn::use_kernel_variant("sse9"), doctest::Contains("generic"), std::invalid_argument);
  CHECK(nn::kernel_variant() == variants.back());  // a refused choice changes nothing
}

TEST_CASE("every kernel variant: a training step repeats bit for bit on 1 and 2 threads, and the variants agree") {
  nn::use_kernel_variant("generic");
  const std::vector<float> reference = training_step(1).computed;
  test::for_each_kernel_variant([&] {
    for (int threads : {1, 2}) {
      CAPTURE(threads);
      const Step first = training_step(threads), again = training_step(threads);
      CHECK(first.computed == again.computed);
      CHECK(first.after == again.after);
      // outputs and gradients within float32 rounding of each other (Adam's step, which divides by
      // a gradient's size, is compared only bit for bit with itself)
      REQUIRE(first.computed.size() == reference.size());
      double worst = 0;
      for (std::size_t i = 0; i < reference.size(); ++i)
        worst = std::max(worst, std::abs(static_cast<double>(first.computed[i]) - reference[i]) / std::max(1e-2, std::abs(static_cast<double>(reference[i]))));
      CHECK(worst < 1e-4);
    }
  });
}

namespace {

// The largest difference between a 1 x 1 convolution's forward and backward passes and their
// definitions (evaluated in double), on 9 x 17 channels and 10 x 13 pixels: whole 8 x 8 transposes
// and edges.
template <class T>
double one_by_one_error() {
  Rng rng(5);
  constexpr int n = 2, in = 9, out = 17, h = 10, w = 13, plane = h * w;
  nn::Conv2d<T> conv("c", in, out, 1, 1);
  nn::Tensor<T> x({n, in, h, w}), gy({n, out, h, w}), y, gx;
  for (auto* t : {&conv.weight.value, &conv.bias.value, &x, &gy})
    for (T& v : t->data) v = static_cast<T>(2 * rng.uniform() - 1);
  conv.forward(x, y);
  conv.backward(gy, gx);
  const auto weight = [&](int o, int c) { return static_cast<double>(conv.weight.value.data[static_cast<std::size_t>(o * in + c)]); };
  const auto input = [&](int s, int c, int p) { return static_cast<double>(x.data[static_cast<std::size_t>((s * in + c) * plane + p)]); };
  const auto grad = [&](int s, int o, int p) { return static_cast<double>(gy.data[static_cast<std::size_t>((s * out + o) * plane + p)]); };
  double worst = 0;
  for (int s = 0; s < n; ++s)
    for (int p = 0; p < plane; ++p) {
      for (int o = 0; o < out; ++o) {
        double want = conv.bias.value.data[static_cast<std::size_t>(o)];
        for (int c = 0; c < in; ++c) want += weight(o, c) * input(s, c, p);
        worst = std::max(worst, std::abs(want - y.data[static_cast<std::size_t>((s * out + o) * plane + p)]));
      }
      for (int c = 0; c < in; ++c) {
        double want = 0;
        for (int o = 0; o < out; ++o) want += weight(o, c) * grad(s, o, p);
        worst = std::max(worst, std::abs(want - gx.data[static_cast<std::size_t>((s * in + c) * plane + p)]));
      }
    }
  for (int o = 0; o < out; ++o)
    for (int c = 0; c < in; ++c) {
      double want = 0;
      for (int s = 0; s < n; ++s)
        for (int p = 0; p < plane; ++p) want += grad(s, o, p) * input(s, c, p);
      worst = std::max(worst, std::abs(want - conv.weight.grad.data[static_cast<std::size_t>(o * in + c)]));
    }
  return worst;
}

}  // namespace

TEST_CASE("every kernel variant: a 1 x 1 convolution over 9 x 17 channels and 10 x 13 pixels (whole 8 x 8 transposes and edges) against the definition") {
  test::for_each_kernel_variant([] {
    CHECK(one_by_one_error<double>() < 1e-12);
    CHECK(one_by_one_error<float>() < 1e-4);  // sums of up to 260 products of values in [-1, 1]
  });
}

TEST_CASE("every kernel variant: float products of every transposition against the definition, overwriting a C of NaN or adding to it") {
  test::for_each_kernel_variant([] {
    Rng rng(9);
    // (m, k, n): a short batch's linear layer (Eigen's on one thread in a oneDNN build), others
    // (oneDNN's), and A B^T as a batch's linear layer over large weights (in a oneDNN build C^T
    // then a transpose: 16 and 64 rows, and sizes past whole 8 x 8 blocks; just below its size
    // rule; 6 rows: oneDNN's C itself)
    for (auto [m, k, n] : std::vector<std::array<int, 3>>{{32, 70, 19}, {7, 33, 5}, {300, 20, 9}, {37, 1043, 75}, {64, 2100, 70}, {16, 1024, 33}, {17, 300, 117}, {37, 1043, 72}, {6, 1040, 5}}) {
      CAPTURE(m);
      for (bool ta : {false, true})
        for (bool tb : {false, true})
          for (bool add : {false, true}) {
            std::vector<float> a(static_cast<std::size_t>(m * k)), b(static_cast<std::size_t>(k * n));
            for (float& v : a) v = static_cast<float>(2 * rng.uniform() - 1);
            for (float& v : b) v = static_cast<float>(2 * rng.uniform() - 1);
            std::vector<float> c(static_cast<std::size_t>(m * n), add ? 1.0f : std::numeric_limits<float>::quiet_NaN());
            nn::multiply<float>({a.data(), a.size(), ta ? k : m, ta ? m : k}, ta ? nn::Transpose::Yes : nn::Transpose::No, {b.data(), b.size(), tb ? n : k, tb ? k : n},
                                tb ? nn::Transpose::Yes : nn::Transpose::No, {c.data(), c.size(), m, n}, add ? nn::Accumulate::Yes : nn::Accumulate::No);
            double worst = 0;
            for (int i = 0; i < m; ++i)
              for (int j = 0; j < n; ++j) {
                double want = add ? 1.0 : 0.0;
                for (int l = 0; l < k; ++l) want += static_cast<double>(ta ? a[static_cast<std::size_t>(l * m + i)] : a[static_cast<std::size_t>(i * k + l)]) * (tb ? b[static_cast<std::size_t>(j * k + l)] : b[static_cast<std::size_t>(l * n + j)]);
                const double error = std::abs(want - c[static_cast<std::size_t>(i * n + j)]);
                worst = std::isnan(error) ? std::numeric_limits<double>::infinity() : std::max(worst, error);  // a NaN left in C fails
              }
            CHECK(worst < 1e-4);
          }
    }
  });
}

TEST_CASE("infer() gives forward()'s outputs on every architecture, the same on every call, and refuses a backward after it") {
  Rng rng(11);
  auto values = [](const nn::Tensor<float>& t) { return std::vector<float>(t.data.begin(), t.data.end()); };
  for (const nn::Architecture& arch : {nn::thesis_architecture(5), nn::compact_architecture(5), nn::strided_architecture(5), nn::grid_architecture(5)}) {
    CAPTURE(arch.name);
    nn::Network<float> net(arch);
    net.init(rng);
    for (int n : {1, 6, 32}) {  // a GPI action's goal counts and a batch: each its own oneDNN primitive
      CAPTURE(n);
      nn::Tensor<float> x({n, arch.input[0], arch.input[1], arch.input[2]});
      for (float& v : x.data) v = static_cast<float>(rng.uniform());
      const std::vector<float> trained = values(net.forward(x)), inferred = values(net.infer(x));
      CHECK(values(net.infer(x)) == inferred);
      REQUIRE(trained.size() == inferred.size());
      float worst = 0, scale = 0;
      for (std::size_t i = 0; i < trained.size(); ++i) worst = std::max(worst, std::abs(trained[i] - inferred[i])), scale = std::max(scale, std::abs(trained[i]));
      CHECK(worst <= 1e-5f * std::max(1.0f, scale));
      nn::Tensor<float> grad({n, 5});
      CHECK_THROWS_AS(net.backward(grad), std::logic_error);
      net.forward(x);
      CHECK_NOTHROW(net.backward(grad));  // a training pass keeps what backward needs again
    }
  }
}

TEST_CASE("13 samples (uneven thread shares) on 1 and 2 threads: every layer's gradients are float64's, the same on every call, on the direct and product paths") {
  // thesis and strided: the first layer on oneDNN's direct convolution, its patches rebuilt in
  // slices of 4 thesis samples for the weights' gradient; every other convolution (and compact's
  // first) on patches and products, each thread on its own share of the samples
  for (const nn::Architecture& arch : {nn::thesis_architecture(5), nn::strided_architecture(5), nn::compact_architecture(5)}) {
    CAPTURE(arch.name);
    Rng rng(13);
    nn::Network<double> ref(arch);
    ref.init(rng);
    nn::Network<float> net(arch);
    net.copy_weights(ref);
    constexpr int n = 13;
    nn::Tensor<double> x({n, arch.input[0], arch.input[1], arch.input[2]}), gd({n, 5});
    for (double& v : x.data) v = rng.uniform();
    for (double& v : gd.data) v = 2 * rng.uniform() - 1;
    nn::Tensor<float> xf(x.shape), gf(gd.shape);
    std::copy(x.data.begin(), x.data.end(), xf.data.begin());
    std::copy(gd.data.begin(), gd.data.end(), gf.data.begin());
    ref.forward(x);
    ref.backward(gd);
    for (int threads : {1, 2}) {
      CAPTURE(threads);
      nn::set_threads(threads);
      auto gradients = [&] {
        net.forward(xf);
        net.backward(gf);
        std::vector<float> all;
        for (const auto* p : net.parameters()) all.insert(all.end(), p->grad.data.begin(), p->grad.data.end());
        return all;
      };
      const std::vector<float> first = gradients();
      CHECK(gradients() == first);
      // each tensor's worst error on the scale of its largest gradient: float32's rounding gives
      // up to 1.7e-6 here, a lost share or slice of the batch errors of 0.1 and more
      std::size_t at = 0;
      for (const auto* p : ref.parameters()) {
        CAPTURE(p->name);
        double largest = 0, worst = 0;
        for (std::size_t i = 0; i < p->grad.size(); ++i, ++at) {
          largest = std::max(largest, std::abs(p->grad.data[i]));
          worst = std::max(worst, std::abs(p->grad.data[i] - first[at]));
        }
        CHECK(worst <= 1e-5 * largest);
      }
      CHECK(at == first.size());
    }
    nn::set_threads(1);
  }
}
