#include "nn/direct_conv.hpp"

#include <optional>
#include <stdexcept>
#include <string>

#ifdef TASKALGEBRA_ONEDNN
#include <oneapi/dnnl/dnnl.hpp>
#endif

namespace ta::nn {

#ifdef TASKALGEBRA_ONEDNN

namespace {

using Tag = dnnl::memory::format_tag;
using dnnl::memory;

const dnnl::engine& cpu_engine() {
  static const dnnl::engine engine(dnnl::engine::kind::cpu, 0);
  return engine;
}

// the kernel's own layout of a tensor, and the reorder into or out of the plain one when they differ
std::optional<dnnl::reorder> reorder_between(const memory& from, const memory& to) {
  if (from.get_desc() == to.get_desc()) return std::nullopt;
  return dnnl::reorder(from, to);
}

memory own_or_plain(const memory::desc& own, const memory& plain) { return own == plain.get_desc() ? plain : memory(own, cpu_engine()); }

}  // namespace

struct DirectConv::Impl {
  dnnl::stream stream{cpu_engine()};
  dnnl::convolution_forward conv;
  memory user_src, user_weights, user_bias, user_dst;  // the caller's arrays, handles set by run()
  memory src, weights, dst;                            // in the kernel's layouts
  std::optional<dnnl::reorder> src_in, weights_in, dst_out;
};

std::unique_ptr<DirectConv> DirectConv::make(const ConvShape& s, int out, bool relu) {
  if (s.kernel <= s.stride) return nullptr;  // patches that do not overlap: the product on them is the faster
  try {
    const memory::dims src_dims{s.n, s.in, s.h, s.w}, weight_dims{out, s.in, s.kernel, s.kernel}, bias_dims{out}, dst_dims{s.n, out, s.ho, s.wo};
    const memory::dims strides{s.stride, s.stride}, padding{s.padding, s.padding};
    const auto f32 = memory::data_type::f32;
    // the layouts left to the kernel ("any"), except a picture of few channels, read as it is
    const memory::desc src_any(src_dims, f32, s.in < 8 ? Tag::nchw : Tag::any), weight_any(weight_dims, f32, Tag::any), dst_any(dst_dims, f32, Tag::any);
    const dnnl::convolution_forward::desc desc(dnnl::prop_kind::forward_inference, dnnl::algorithm::convolution_direct, src_any, weight_any,
                                               memory::desc(bias_dims, f32, Tag::x), dst_any, strides, padding, padding);
    dnnl::primitive_attr attr;
    if (relu) {  // the following ReLU, on each output as it is written
      dnnl::post_ops ops;
      ops.append_eltwise(1.0f, dnnl::algorithm::eltwise_relu, 0.0f, 0.0f);
      attr.set_post_ops(ops);
    }
    const dnnl::convolution_forward::primitive_desc pd(desc, attr, cpu_engine());
    const std::string kind = pd.impl_info_str();
    if (kind.rfind("jit", 0) != 0 && kind.rfind("brg", 0) != 0) return nullptr;  // "gemm" or "ref": no gain
    auto impl = std::make_unique<Impl>();
    impl->conv = dnnl::convolution_forward(pd);
    impl->user_src = memory({src_dims, f32, Tag::nchw}, cpu_engine(), DNNL_MEMORY_NONE);
    impl->user_weights = memory({weight_dims, f32, Tag::oihw}, cpu_engine(), DNNL_MEMORY_NONE);
    impl->user_bias = memory({bias_dims, f32, Tag::x}, cpu_engine(), DNNL_MEMORY_NONE);
    impl->user_dst = memory({dst_dims, f32, Tag::nchw}, cpu_engine(), DNNL_MEMORY_NONE);
    impl->src = own_or_plain(pd.src_desc(), impl->user_src);
    impl->weights = own_or_plain(pd.weights_desc(), impl->user_weights);
    impl->dst = own_or_plain(pd.dst_desc(), impl->user_dst);
    impl->src_in = reorder_between(impl->user_src, impl->src);
    impl->weights_in = reorder_between(impl->user_weights, impl->weights);
    impl->dst_out = reorder_between(impl->dst, impl->user_dst);
    return std::unique_ptr<DirectConv>(new DirectConv(std::move(impl)));
  } catch (const dnnl::error&) {
    return nullptr;  // no such primitive here: the caller's own product runs
  }
}

void DirectConv::run(const float* x, const float* weight, const float* bias, float* y) {
  Impl& m = *impl_;
  // oneDNN's handles are void*; it only reads the source, weights and bias
  m.user_src.set_data_handle(const_cast<float*>(x));
  m.user_weights.set_data_handle(const_cast<float*>(weight));
  m.user_bias.set_data_handle(const_cast<float*>(bias));
  m.user_dst.set_data_handle(y);
  try {
    if (m.src_in) m.src_in->execute(m.stream, m.user_src, m.src);
    if (m.weights_in) m.weights_in->execute(m.stream, m.user_weights, m.weights);
    m.conv.execute(m.stream, {{DNNL_ARG_SRC, m.src}, {DNNL_ARG_WEIGHTS, m.weights}, {DNNL_ARG_BIAS, m.user_bias}, {DNNL_ARG_DST, m.dst}});
    if (m.dst_out) m.dst_out->execute(m.stream, m.dst, m.user_dst);
    m.stream.wait();
  } catch (const dnnl::error& e) {
    throw std::runtime_error(std::string("oneDNN convolution failed: ") + e.what());
  }
}

#else

struct DirectConv::Impl {};
std::unique_ptr<DirectConv> DirectConv::make(const ConvShape&, int, bool) { return nullptr; }
void DirectConv::run(const float*, const float*, const float*, float*) {}

#endif

DirectConv::DirectConv(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
DirectConv::~DirectConv() = default;

}  // namespace ta::nn
