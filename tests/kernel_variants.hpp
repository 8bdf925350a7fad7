#pragma once
// Runs a test's body once with every kernel variant this build and CPU have (nn/kernels.hpp),
// then puts back the one that was in use.
#include <doctest/doctest.h>

#include <string>

#include "nn/kernels.hpp"

namespace ta::test {

template <class Body>
void for_each_kernel_variant(Body&& body) {
  struct Restore {
    std::string name = nn::kernel_variant();
    ~Restore() { nn::use_kernel_variant(name); }
  } restore;
  for (const std::string& variant : nn::kernel_variants()) {
    CAPTURE(variant);
    nn::use_kernel_variant(variant);
    body();
  }
}

}  // namespace ta::test
