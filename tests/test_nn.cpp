// The networks' layers against central finite differences in float64, the float32 layers against
// the float64 ones (each with every kernel variant the CPU runs), the architectures' shapes, the
// losses and Adam.
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "nn/matrix_product.hpp"
#include "nn/network.hpp"
#include "nn/optim.hpp"
#include "kernel_variants.hpp"

using namespace ta;
using namespace ta::nn;

namespace {

template <class T>
Tensor<T> random_tensor(std::vector<int> shape, Rng& rng, double scale = 1.0) {
  Tensor<T> t(std::move(shape));
  for (T& v : t.data) v = static_cast<T>((2 * rng.uniform() - 1) * scale);
  return t;
}

double dot(const Tensor<double>& a, const Tensor<double>& b) {
  double s = 0;
  for (std::size_t i = 0; i < a.size(); ++i) s += a.data[i] * b.data[i];
  return s;
}

// The largest |analytic - numeric| / max(1, |numeric|) over every input and parameter entry of a
// layer, for the loss <layer(x), r> (so dLoss/d(out) = r).
double layer_gradient_error(Layer<double>& layer, Tensor<double> x, Rng& rng) {
  Tensor<double> y, gx;
  layer.forward(x, y);
  const Tensor<double> r = random_tensor<double>(y.shape, rng);
  for (auto* p : layer.parameters()) std::fill(p->grad.data.begin(), p->grad.data.end(), 0.0);
  layer.backward(r, gx);
  const double eps = 1e-6;
  auto loss = [&] {
    Tensor<double> out;
    layer.forward(x, out);
    return dot(out, r);
  };
  double worst = 0;
  auto check = [&](AlignedVector<double>& values, const AlignedVector<double>& analytic) {
    for (std::size_t i = 0; i < values.size(); ++i) {
      const double keep = values[i];
      values[i] = keep + eps;
      const double up = loss();
      values[i] = keep - eps;
      const double down = loss();
      values[i] = keep;
      const double numeric = (up - down) / (2 * eps);
      worst = std::max(worst, std::abs(analytic[i] - numeric) / std::max(1.0, std::abs(numeric)));
    }
  };
  check(x.data, gx.data);
  for (auto* p : layer.parameters()) {
    const AlignedVector<double> analytic = p->grad.data;
    check(p->value.data, analytic);
  }
  return worst;
}

// A small network with every layer kind, in both scalar types.
Architecture small_architecture() {
  return {"custom", {2, 9, 9},
          {{"conv2d", "conv1", 2, 3, 3, 2, 1}, {"relu", "", 0, 0, 0, 1, 0}, {"conv2d", "conv2", 3, 4, 2, 1, 0}, {"relu", "", 0, 0, 0, 1, 0},
           {"flatten", "", 0, 0, 0, 1, 0}, {"linear", "linear1", 64, 6, 0, 1, 0}, {"relu", "", 0, 0, 0, 1, 0}, {"linear", "linear2", 6, 3, 0, 1, 0}}};
}

}  // namespace

TEST_CASE("every layer's gradients equal central finite differences (float64)") {
  test::for_each_kernel_variant([] {
    Rng rng(1);
    Conv2d<double> conv("c", 2, 3, 3, 2, 0), padded("p", 3, 2, 3, 1, 1);
    Linear<double> linear("l", 7, 4);
    for (auto* layer : std::vector<Layer<double>*>{&conv, &padded, &linear})
      for (auto* p : layer->parameters()) p->value = random_tensor<double>(p->value.shape, rng);
    CHECK(layer_gradient_error(conv, random_tensor<double>({2, 2, 7, 8}, rng), rng) < 1e-7);
    CHECK(layer_gradient_error(padded, random_tensor<double>({3, 3, 5, 5}, rng), rng) < 1e-7);
    CHECK(layer_gradient_error(linear, random_tensor<double>({5, 7}, rng), rng) < 1e-7);
    Relu<double> relu;
    Tensor<double> x = random_tensor<double>({4, 9}, rng);
    for (double& v : x.data) v += v > 0 ? 0.1 : -0.1;  // away from the kink
    CHECK(layer_gradient_error(relu, x, rng) < 1e-7);
    Flatten<double> flatten;
    CHECK(layer_gradient_error(flatten, random_tensor<double>({2, 3, 2, 2}, rng), rng) < 1e-7);
  });
}

TEST_CASE("convolutions against the definition, with padding up to the kernel's width and strides") {
  test::for_each_kernel_variant([] {
    Rng rng(7);
    constexpr int batch = 2, cin = 2, cout = 3, h = 5, w = 6;
    // (kernel, stride, padding): none, the usual half, wider than half, a stride with padding, and
    // padding that leaves whole kernel rows outside the picture; 1 x 1 (a transpose) and 4 x 4 have
  // their own copies
    for (auto [k, st, pad] : std::vector<std::array<int, 3>>{{3, 1, 0}, {3, 1, 1}, {7, 1, 3}, {9, 1, 4}, {3, 2, 1}, {5, 3, 4}, {1, 1, 0}, {1, 2, 0}, {4, 2, 0}}) {
      CAPTURE(k);
      CAPTURE(st);
      CAPTURE(pad);
      Conv2d<double> conv("c", cin, cout, k, st, pad);
      for (auto* p : conv.parameters()) p->value = random_tensor<double>(p->value.shape, rng);
      const Tensor<double> x = random_tensor<double>({batch, cin, h, w}, rng);
      Tensor<double> y;
      conv.forward(x, y);
      const int ho = (h + 2 * pad - k) / st + 1, wo = (w + 2 * pad - k) / st + 1;
      REQUIRE(y.shape == std::vector<int>{batch, cout, ho, wo});
      auto weight = [&](int o, int c, int ki, int kj) { return conv.weight.value.data[static_cast<std::size_t>(((o * cin + c) * k + ki) * k + kj)]; };
      auto input = [&](int n, int c, int iy, int ix) { return x.data[static_cast<std::size_t>(((n * cin + c) * h + iy) * w + ix)]; };
      double worst = 0;
      for (int n = 0; n < batch; ++n)
        for (int o = 0; o < cout; ++o)
          for (int i = 0; i < ho; ++i)
            for (int j = 0; j < wo; ++j) {
              double sum = conv.bias.value.data[static_cast<std::size_t>(o)];
              for (int c = 0; c < cin; ++c)
                for (int ki = 0; ki < k; ++ki)
                  for (int kj = 0; kj < k; ++kj) {
                    const int iy = i * st - pad + ki, ix = j * st - pad + kj;
                    if (iy >= 0 && iy < h && ix >= 0 && ix < w) sum += weight(o, c, ki, kj) * input(n, c, iy, ix);  // else the zero padding
                  }
              worst = std::max(worst, std::abs(sum - y.data[static_cast<std::size_t>(((n * cout + o) * ho + i) * wo + j)]));
            }
      CHECK(worst < 1e-12);
      CHECK(layer_gradient_error(conv, x, rng) < 1e-7);
    }
  });
}

TEST_CASE("the whole network's gradients equal finite differences, with MSE and Huber losses") {
  test::for_each_kernel_variant([] {
    Rng rng(2);
    Network<double> net(small_architecture());
    net.init(rng);
    const Tensor<double> x = random_tensor<double>({3, 2, 9, 9}, rng);
    for (bool huber : {false, true}) {
      CAPTURE(huber);
      Tensor<double> target = random_tensor<double>({3, 3}, rng, huber ? 3.0 : 1.0), grad;
      auto loss_of = [&](Network<double>& n) {
        Tensor<double> g;
        const Tensor<double>& y = n.forward(x);
        return huber ? huber_loss(y, target, g) : mse_loss(y, target, g);
      };
      net.zero_grad();
      const Tensor<double>& y = net.forward(x);
      if (huber) huber_loss(y, target, grad);
      else mse_loss(y, target, grad);
      net.backward(grad);
      double worst = 0;
      std::size_t checked = 0;
      for (auto* p : net.parameters())
        for (std::size_t i = 0; i < p->value.size(); ++i) {
          const double keep = p->value.data[i], eps = 1e-6;
          p->value.data[i] = keep + eps;
          const double up = loss_of(net);
          p->value.data[i] = keep - eps;
          const double down = loss_of(net);
          p->value.data[i] = keep;
          const double numeric = (up - down) / (2 * eps);
          worst = std::max(worst, std::abs(p->grad.data[i] - numeric) / std::max(1e-3, std::abs(numeric)));
          ++checked;
        }
      CHECK(checked == 3 * 2 * 9 + 3 + 4 * 3 * 4 + 4 + 6 * 64 + 6 + 3 * 6 + 3);
      CHECK(worst < 1e-5);
    }
  });
}

TEST_CASE("a ReLU folded into the layer before it, and a flatten into the linear layer after it, give the outputs and gradients of the layers run one by one, bit for bit") {
  test::for_each_kernel_variant([] {
    Rng rng(4);
    Network<double> net(small_architecture());
    net.init(rng);
    // the same layers, each on its own: no ReLU folded (Network folds each one after a conv2d or linear)
    Conv2d<double> c1("conv1", 2, 3, 3, 2, 1), c2("conv2", 3, 4, 2, 1, 0);
    Linear<double> l1("linear1", 64, 6), l2("linear2", 6, 3);
    Relu<double> r1, r2, r3;
    Flatten<double> flat;
    std::vector<Layer<double>*> chain{&c1, &r1, &c2, &r2, &flat, &l1, &r3, &l2};
    c1.needs_input_grad = false;
    std::vector<Parameter<double>*> own;
    for (Layer<double>* l : chain)
      for (auto* p : l->parameters()) own.push_back(p);
    const auto theirs = net.parameters();
    REQUIRE(own.size() == theirs.size());
    for (std::size_t k = 0; k < own.size(); ++k) own[k]->value = theirs[k]->value;
    const Tensor<double> x = random_tensor<double>({3, 2, 9, 9}, rng), g = random_tensor<double>({3, 3}, rng);
    std::vector<Tensor<double>> out(chain.size()), grad(chain.size() + 1);
    const Tensor<double>* in = &x;
    for (std::size_t i = 0; i < chain.size(); ++i) {
      chain[i]->forward(*in, out[i]);
      in = &out[i];
    }
    grad[chain.size()] = g;
    for (std::size_t i = chain.size(); i-- > 0;) chain[i]->backward(grad[i + 1], grad[i]);
    CHECK(net.forward(x).data == out.back().data);
    for (std::size_t i = 0; i < chain.size(); ++i) {  // a layer with its ReLU folded holds the ReLU's output
      const bool producer = i + 1 < chain.size() && chain[i + 1]->type() == "relu";
      CHECK(net.activation(i).data == out[producer ? i + 1 : i].data);
    }
    CHECK(net.activation(4).shape == out[3].shape);  // the folded flatten's: its input, (N, C, H, W)
    net.backward(g);
    for (std::size_t k = 0; k < own.size(); ++k) CHECK(own[k]->grad.data == theirs[k]->grad.data);
    // a flatten that ends the network is run: its output is (N, C * H * W)
    Network<double> ends_flat({"custom", {2, 9, 9}, {{"conv2d", "conv1", 2, 3, 3, 2, 1}, {"relu", "", 0, 0, 0, 1, 0}, {"flatten", "", 0, 0, 0, 1, 0}}});
    for (int k = 0; k < 2; ++k) ends_flat.parameters()[static_cast<std::size_t>(k)]->value = theirs[static_cast<std::size_t>(k)]->value;
    CHECK(ends_flat.forward(x).shape == std::vector<int>{3, 75});
    CHECK(ends_flat.forward(x).data == out[1].data);
  });
}

TEST_CASE("float32 layers agree with the float64 reference") {
  test::for_each_kernel_variant([] {
    Rng rng(3);
    Network<double> ref(small_architecture());
    ref.init(rng);
    Network<float> net(small_architecture());
    net.copy_weights(ref);
    const Tensor<double> x = random_tensor<double>({4, 2, 9, 9}, rng);
    Tensor<float> xf(x.shape);
    for (std::size_t i = 0; i < x.size(); ++i) xf.data[i] = static_cast<float>(x.data[i]);
    const Tensor<double> target = random_tensor<double>({4, 3}, rng);
    Tensor<float> tf(target.shape);
    for (std::size_t i = 0; i < target.size(); ++i) tf.data[i] = static_cast<float>(target.data[i]);
    Tensor<double> gd;
    Tensor<float> gf;
    ref.zero_grad();
    net.zero_grad();
    const double ld = huber_loss(ref.forward(x), target, gd);
    const float lf = huber_loss(net.forward(xf), tf, gf);
    CHECK(lf == doctest::Approx(ld).epsilon(1e-5));
    ref.backward(gd);
    net.backward(gf);
    const auto pd = ref.parameters();
    const auto pf = net.parameters();
    double worst = 0;
    for (std::size_t k = 0; k < pd.size(); ++k)
      for (std::size_t i = 0; i < pd[k]->grad.size(); ++i) worst = std::max(worst, std::abs(pd[k]->grad.data[i] - pf[k]->grad.data[i]) / std::max(1e-2, std::abs(pd[k]->grad.data[i])));
    CHECK(worst < 1e-4);
  });
}

TEST_CASE("matrix products: every transposition against the definition; overrunning views and unchained shapes refused") {
  test::for_each_kernel_variant([] {
    Rng rng(5);
    const int m = 7, k = 5, n = 3;
    for (Transpose ta : {Transpose::No, Transpose::Yes})
      for (Transpose tb : {Transpose::No, Transpose::Yes}) {
        const Tensor<double> a = random_tensor<double>({m * k}, rng), b = random_tensor<double>({k * n}, rng);
        const auto at = [&](int i, int l) { return ta == Transpose::Yes ? a.data[l * m + i] : a.data[i * k + l]; };
        const auto bt = [&](int l, int j) { return tb == Transpose::Yes ? b.data[j * k + l] : b.data[l * n + j]; };
        const MatrixRef<const double> av{a.data.data(), a.size(), ta == Transpose::Yes ? k : m, ta == Transpose::Yes ? m : k};
        const MatrixRef<const double> bv{b.data.data(), b.size(), tb == Transpose::Yes ? n : k, tb == Transpose::Yes ? k : n};
        for (Accumulate acc : {Accumulate::No, Accumulate::Yes}) {
          Tensor<double> c({m * n}, 1.0);  // accumulated onto, or overwritten
          multiply(av, ta, bv, tb, MatrixRef<double>{c.data.data(), c.size(), m, n}, acc);
          double worst = 0;
          for (int i = 0; i < m; ++i)
            for (int j = 0; j < n; ++j) {
              double want = acc == Accumulate::Yes ? 1.0 : 0.0;
              for (int l = 0; l < k; ++l) want += at(i, l) * bt(l, j);
              worst = std::max(worst, std::abs(c.data[i * n + j] - want));
            }
          CHECK(worst < 1e-12);
        }
      }
    std::vector<float> a(12), b(12), c(9);
    const MatrixRef<const float> a34{a.data(), a.size(), 3, 4}, b43{b.data(), b.size(), 4, 3};
    CHECK_NOTHROW(multiply(a34, Transpose::No, b43, Transpose::No, MatrixRef<float>{c.data(), c.size(), 3, 3}, Accumulate::No));
    CHECK_THROWS_WITH_AS(multiply(MatrixRef<const float>{a.data(), 11, 3, 4}, Transpose::No, b43, Transpose::No, MatrixRef<float>{c.data(), c.size(), 3, 3}, Accumulate::No),
                         doctest::Contains("overruns its 11 elements"), std::invalid_argument);
    CHECK_THROWS_WITH_AS(multiply(a34, Transpose::No, b43, Transpose::No, MatrixRef<float>{c.data(), 8, 3, 3}, Accumulate::No), doctest::Contains("C (3 x 3)"), std::invalid_argument);
    CHECK_THROWS_WITH_AS(multiply(a34, Transpose::Yes, b43, Transpose::No, MatrixRef<float>{c.data(), c.size(), 3, 3}, Accumulate::No), doctest::Contains("do not chain"), std::invalid_argument);
  });
}

TEST_CASE("the thesis and compact architectures chain and give one value per action") {
  const Network<float> thesis(thesis_architecture(5)), compact(compact_architecture(4));
  CHECK(thesis.outputs() == 5);
  CHECK(compact.outputs() == 4);
  std::size_t weights = 0;
  for (const auto* p : thesis.parameters()) weights += p->value.size();
  // 6*32*64+32 + 32*64*16+64 + 64*64*9+64 + 3136*512+512 + 512*5+5
  CHECK(weights == 12320 + 32832 + 36928 + 1606144 + 2565);
  Architecture broken = compact_architecture(4);
  broken.layers[5].in = 1000;  // linear1 no longer fits conv2's output
  CHECK_THROWS_AS(Network<float>{broken}, std::invalid_argument);
  // compact: 4 pixels a cell, one feature vector per cell after conv1 (10 x 10), 16 x 10 x 10 into linear1
  Network<float> net(compact_architecture(4));
  CHECK(net.forward(Tensor<float>({3, 6, 40, 40})).shape == std::vector<int>{3, 4});
  CHECK_THROWS_AS(net.forward(Tensor<float>({1, 6, 84, 84})), std::invalid_argument);
  // strided: 42 x 42 in, 20 x 20, 9 x 9 and 7 x 7 after its convolutions
  Network<float> strided(strided_architecture(4));
  CHECK(strided.forward(Tensor<float>({3, 6, 42, 42})).shape == std::vector<int>{3, 4});
  // grid: padded 3x3 convolutions keep the 10 x 10 cell grid, so linear1 reads 16 x 10 x 10
  Network<float> grid(grid_architecture(4));
  CHECK(grid.forward(Tensor<float>({2, 6, 40, 40})).shape == std::vector<int>{2, 4});
}

TEST_CASE("a picture's cost: the thesis network's 11 M multiply-adds; predict() in slices equals one forward pass") {
  const Network<float> thesis(thesis_architecture(5)), compact(compact_architecture(5));
  // conv1 20x20x32 from 6x8x8 patches, conv2 9x9x64 from 32x4x4, conv3 7x7x64 from 64x3x3, two linear layers
  CHECK(thesis.multiply_adds() == 400.0 * 32 * 384 + 81.0 * 64 * 512 + 49.0 * 64 * 576 + 3136.0 * 512 + 512.0 * 5);
  CHECK(compact.multiply_adds() == 100.0 * 32 * 96 + 100.0 * 16 * 32 + 1600.0 * 256 + 2 * 256.0 * 256 + 256.0 * 5);
  // per layer: conv1 first (its input gradient is the one an update skips), 0 for relu and flatten
  REQUIRE(thesis.layer_multiply_adds().size() == thesis.layer_count());
  CHECK(thesis.layer_multiply_adds()[0] == 400.0 * 32 * 384);
  CHECK(thesis.layer_multiply_adds()[1] == 0);
  CHECK(thesis.activation_bytes() > 1.2e6);
  CHECK(thesis.activation_bytes() < 1.5e6);
  // 300 pictures through a network whose slices hold fewer: the same values as one pass
  Network<float> net(strided_architecture(5));
  Rng rng(3);
  net.init(rng);
  Tensor<float> x({300, 6, 42, 42});
  for (auto& v : x.data) v = static_cast<float>(rng.uniform());
  const std::vector<float> sliced = net.predict(x, 64 * net.activation_bytes());  // 5 slices of 64 pictures
  const Tensor<float>& whole = net.forward(x);
  REQUIRE(sliced.size() == whole.data.size());
  float worst = 0;
  for (std::size_t i = 0; i < sliced.size(); ++i) worst = std::max(worst, std::abs(sliced[i] - whole.data[i]));
  CHECK(worst <= 1e-5f);
}

TEST_CASE("Huber is quadratic inside 1 and linear outside; Adam's first step is lr against the gradient's sign") {
  Tensor<double> pred({1, 3}), target({1, 3}), g;
  pred.data = {0.5, 3.0, -2.0};
  target.data = {0.0, 0.0, 0.0};
  CHECK(huber_loss(pred, target, g) == doctest::Approx((0.125 + 2.5 + 1.5) / 3));
  CHECK(g.data[0] == doctest::Approx(0.5 / 3));
  CHECK(g.data[1] == doctest::Approx(1.0 / 3));
  CHECK(g.data[2] == doctest::Approx(-1.0 / 3));
  Parameter<double> p{"w", Tensor<double>({3}), Tensor<double>({3})};
  p.value.data = {1.0, -1.0, 0.5};
  p.grad.data = {0.2, -3.0, 1e-3};
  Adam<double> adam({&p}, 0.01);
  adam.step();
  CHECK(p.value.data[0] == doctest::Approx(0.99).epsilon(1e-6));
  CHECK(p.value.data[1] == doctest::Approx(-0.99).epsilon(1e-6));
  CHECK(p.value.data[2] == doctest::Approx(0.49).epsilon(1e-4));
  // and it minimises a quadratic
  Parameter<double> q{"x", Tensor<double>({2}), Tensor<double>({2})};
  q.value.data = {3.0, -2.0};
  Adam<double> opt({&q}, 0.05);
  for (int i = 0; i < 2000; ++i) {
    for (std::size_t j = 0; j < 2; ++j) q.grad.data[j] = 2 * (q.value.data[j] - 1.0);
    opt.step();
  }
  CHECK(q.value.data[0] == doctest::Approx(1.0).epsilon(1e-3));
  CHECK(q.value.data[1] == doctest::Approx(1.0).epsilon(1e-3));
  CHECK_THROWS_AS(Adam<double>({&q}, -1.0), std::invalid_argument);
}
