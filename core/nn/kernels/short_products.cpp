// C = A B^T for a short A (a batch's linear layer: 16-64 rows against 512 x 3136 weights), as dot
// products along the rows both matrices keep contiguous. A general product packs the whole weight
// matrix on every call to use it 32 times; this streams each weight row once, keeping 4 x 4 rows'
// partial sums in registers over 1024-wide slices (the slice of 8 rows stays in L1). Measured
// against oneDNN's sgemm on cold caches, AVX-512, 2 threads: 1.9x on the thesis network's linear1,
// 1.8x on the compact one's (docs/benchmarks.md); slower without AVX-512 or below 1024 columns,
// so only that variant asks for it (short_product_fits).
#include "nn/kernels/variant.hpp"

#include <algorithm>
#include <cstddef>

namespace ta::nn::TASKALGEBRA_KERNELS {
#ifdef __AVX512F__
namespace {

constexpr int kLanes = 16;        // one AVX-512 register of floats
constexpr int kSlice = 1024;      // columns summed before the next row block (L1 holds 8 rows' slices)
constexpr int kBlock = 4;         // rows of A and of B per register block
constexpr int kMinRows = 16;      // fewer (GPI's 6 goals): oneDNN's was the faster (0.18 vs 0.22 ms)
constexpr int kMaxRows = 64;      // rows of A this handles (its partial sums live on the stack)
typedef float Lanes __attribute__((vector_size(kLanes * sizeof(float))));

Lanes load(const float* p) {
  Lanes v;
  __builtin_memcpy(&v, p, sizeof v);  // unaligned
  return v;
}

// sums[i * kBlock + j] += A's row i . B's row j, lane by lane, over the vectors of columns [from, to)
template <int RA, int RB>
void add_dots(const float* __restrict a, const float* __restrict b, int k, int from, int to, Lanes* __restrict sums) {
  Lanes acc[RA][RB];  // in registers through the loop
  for (int i = 0; i < RA; ++i)
    for (int j = 0; j < RB; ++j) acc[i][j] = sums[i * kBlock + j];
  for (int col = from; col + kLanes <= to; col += kLanes) {
    Lanes av[RA], bv[RB];
    for (int i = 0; i < RA; ++i) av[i] = load(a + static_cast<std::size_t>(i) * k + col);
    for (int j = 0; j < RB; ++j) bv[j] = load(b + static_cast<std::size_t>(j) * k + col);
    for (int i = 0; i < RA; ++i)
      for (int j = 0; j < RB; ++j) acc[i][j] += av[i] * bv[j];
  }
  for (int i = 0; i < RA; ++i)
    for (int j = 0; j < RB; ++j) sums[i * kBlock + j] = acc[i][j];
}

// one register block's sums over a slice, the full 4 x 4 block or an edge one
void add_block(int ra, int rb, const float* a, const float* b, int k, int from, int to, Lanes* sums) {
  if (ra == kBlock && rb == kBlock) return add_dots<kBlock, kBlock>(a, b, k, from, to, sums);
  for (int i = 0; i < ra; ++i)
    for (int j = 0; j < rb; ++j) add_dots<1, 1>(a + static_cast<std::size_t>(i) * k, b + static_cast<std::size_t>(j) * k, k, from, to, sums + i * kBlock + j);
}

}  // namespace

bool short_product_fits(int m, int k) { return m >= kMinRows && m <= kMaxRows && k >= kSlice; }

void short_product(const float* a, int m, int k, const float* b, int n, float* c, bool accumulate) {
  const int row_blocks = (m + kBlock - 1) / kBlock, column_blocks = (n + kBlock - 1) / kBlock, whole = k / kLanes * kLanes;
  // each of C's elements is one thread's, summed in the same order on any thread count
#pragma omp parallel for schedule(static)
  for (int jb = 0; jb < column_blocks; ++jb) {
    const int j = jb * kBlock, rb = std::min(kBlock, n - j);
    Lanes sums[kMaxRows * kBlock];  // [row of A][row of B in the block]
    std::fill(sums, sums + m * kBlock, Lanes{});
    for (int from = 0; from < whole; from += kSlice)
      for (int ib = 0; ib < row_blocks; ++ib) {
        const int i = ib * kBlock;
        add_block(std::min(kBlock, m - i), rb, a + static_cast<std::size_t>(i) * k, b + static_cast<std::size_t>(j) * k, k, from, std::min(whole, from + kSlice), sums + i * kBlock);
      }
    for (int i = 0; i < m; ++i)
      for (int jj = 0; jj < rb; ++jj) {
        const Lanes& lanes = sums[i * kBlock + jj];
        float dot = 0;
        for (int l = 0; l < kLanes; ++l) dot += lanes[l];
        const float* ar = a + static_cast<std::size_t>(i) * k;
        const float* br = b + static_cast<std::size_t>(j + jj) * k;
        for (int col = whole; col < k; ++col) dot += ar[col] * br[col];  // the last partial vector
        float& out = c[static_cast<std::size_t>(i) * n + j + jj];
        out = accumulate ? out + dot : dot;
      }
  }
}

#else
bool short_product_fits(int, int) { return false; }
void short_product(const float*, int, int, const float*, int, float*, bool) {}
#endif

}  // namespace ta::nn::TASKALGEBRA_KERNELS
