#include "nn/kernels.hpp"

#include <algorithm>
#include <atomic>
#include <stdexcept>

#include "support/file_access.hpp"

// each variant's entry points (nn/kernels/loops.cpp and products.cpp, built per variant)
#define TA_KERNEL_VARIANT(v)       \
  namespace ta::nn::v {            \
  template <class T>               \
  Kernels<T> table();              \
  void set_threads(int threads);   \
  }
TA_KERNEL_VARIANT(generic)
#ifdef TASKALGEBRA_X86_VARIANTS
TA_KERNEL_VARIANT(avx2)
TA_KERNEL_VARIANT(avx512)
#endif
#undef TA_KERNEL_VARIANT

namespace ta::nn {
namespace {

struct Variant {
  std::string name;
  bool runs;  // on this CPU (and operating system: the checks include the saved register state)
  Kernels<float> for_float;
  Kernels<double> for_double;
  void (*set_threads)(int);
};

// A variant's tables are filled only where the CPU runs it: its code (the table's own construction
// included) may use instructions the CPU lacks.
template <class Float, class Double>
Variant variant(const char* name, bool runs, Float for_float, Double for_double, void (*set_threads)(int)) {
  return runs ? Variant{name, true, for_float(), for_double(), set_threads} : Variant{name, false, {}, {}, nullptr};
}

std::vector<Variant> build_variants() {
  std::vector<Variant> all{variant("generic", true, generic::table<float>, generic::table<double>, generic::set_threads)};
#ifdef TASKALGEBRA_X86_VARIANTS
  __builtin_cpu_init();
  // x86-64-v3: AVX2, FMA, BMI; v4: AVX-512 F, BW, CD, DQ, VL (the levels the variants are built for)
  all.push_back(variant("avx2", __builtin_cpu_supports("x86-64-v3") != 0, avx2::table<float>, avx2::table<double>, avx2::set_threads));
  all.push_back(variant("avx512", __builtin_cpu_supports("x86-64-v4") != 0, avx512::table<float>, avx512::table<double>, avx512::set_threads));
#endif
  return all;
}

const std::vector<Variant>& variants() {
  static const std::vector<Variant> all = build_variants();
  return all;
}

const Variant& fastest() {
  const auto& all = variants();
  for (auto v = all.rbegin(); v != all.rend(); ++v)
    if (v->runs) return *v;
  return all.front();
}

std::atomic<const Variant*> g_current{nullptr};

const Variant& current() {
  const Variant* v = g_current.load();
  if (!v) {
    const Variant* expected = nullptr;
    g_current.compare_exchange_strong(expected, &fastest());
    v = g_current.load();
  }
  return *v;
}

}  // namespace

template <>
const Kernels<float>& kernels<float>() {
  return current().for_float;
}
template <>
const Kernels<double>& kernels<double>() {
  return current().for_double;
}

std::vector<std::string> kernel_variants() {
  std::vector<std::string> names;
  for (const Variant& v : variants())
    if (v.runs) names.push_back(v.name);
  return names;
}

const std::string& kernel_variant() { return current().name; }

std::string kernel_variant_problem(const std::string& name) {
  const std::vector<std::string> runs = kernel_variants();
  if (std::find(runs.begin(), runs.end(), name) != runs.end()) return "";
  std::string choices;
  for (const std::string& v : runs) choices += (choices.empty() ? "" : ", ") + v;
  return "no kernel variant '" + printable(name, 40) + "' runs here (this build and CPU: " + choices + ")";
}

void use_kernel_variant(const std::string& name) {
  if (const std::string why = kernel_variant_problem(name); !why.empty()) throw std::invalid_argument(why);
  for (const Variant& v : variants())
    if (v.name == name) g_current.store(&v);
}

void set_kernel_threads(int threads) { current().set_threads(threads); }

}  // namespace ta::nn
