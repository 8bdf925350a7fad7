#pragma once
// A dense tensor of T in row-major (C) order: (N, C, H, W) for images, (N, F) for features.
// The network layers read and write these; the kernels (nn/kernels.hpp) compute on their arrays.
#include <cstddef>
#include <new>
#include <numeric>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace ta::nn {

// Storage on 64-byte boundaries: the matrix kernels treat a row's first elements by their
// address's alignment, so equal alignment is what makes two runs round alike (bit-for-bit
// determinism), besides being what AVX-512 loads like.
template <class T>
struct AlignedAllocator {
  using value_type = T;
  static constexpr std::align_val_t kAlign{64};
  AlignedAllocator() = default;
  template <class U>
  AlignedAllocator(const AlignedAllocator<U>&) {}
  T* allocate(std::size_t n) { return static_cast<T*>(::operator new(n * sizeof(T), kAlign)); }
  void deallocate(T* p, std::size_t) { ::operator delete(p, kAlign); }
  // resize() default-initialises (leaves floats as they are): buffers that grow back to a
  // training batch after a 6-picture GPI pass are overwritten whole, so zeroing them (16 MB of
  // patches an update for the thesis network) is wasted. A fill value is still honoured.
  template <class U>
  void construct(U* p) noexcept {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
  template <class U>
  bool operator==(const AlignedAllocator<U>&) const { return true; }
};
template <class T>
using AlignedVector = std::vector<T, AlignedAllocator<T>>;

template <class T>
struct Tensor {
  std::vector<int> shape;
  AlignedVector<T> data;

  Tensor() = default;
  explicit Tensor(std::vector<int> s, T fill = T(0)) : shape(std::move(s)), data(count_of(shape), fill) {}
  static std::size_t count_of(const std::vector<int>& s) {
    std::size_t n = 1;
    for (int d : s) {
      if (d < 0) throw std::invalid_argument("negative tensor dimension");
      n *= static_cast<std::size_t>(d);
    }
    return n;
  }
  std::size_t size() const { return data.size(); }
  // Takes a shape, reusing the storage: the values are left as they are (for outputs that are
  // written whole), so no pass over the memory is spent on zeros.
  void reshape(const std::vector<int>& s) {
    shape = s;
    data.resize(count_of(shape));
  }
  int dim(std::size_t i) const { return shape.at(i); }
  // Elements per leading index (per sample of a batch).
  std::size_t per_sample() const { return shape.empty() || shape[0] == 0 ? 0 : data.size() / static_cast<std::size_t>(shape[0]); }
};

std::string shape_text(const std::vector<int>& shape);  // "(32, 6, 84, 84)"

}  // namespace ta::nn
