// oneDNN matmul primitives for graph convolutions in inference (see packed_graph_conv.h).
#include "model/packed_graph_conv.h"

#include <algorithm>
#include <cstring>

#include <ATen/Parallel.h>
#include <torch/torch.h>
#include <oneapi/dnnl/dnnl.hpp>

#include "model/thread_budget.h"

namespace mocast::model {

namespace {

using Desc = dnnl::memory::desc;
using Tag = dnnl::memory::format_tag;
using Type = dnnl::memory::data_type;

// Plans kept per layer: the viewer forecasts in a few batch sizes (a full batch, the last one,
// single windows), and each plan holds its own primitives.
constexpr std::size_t kMaxPlans = 6;

// A primitive decides its thread count when it is made. Below this many multiply-adds (X·W of
// a batch of about 3 windows) a second thread costs more in wake-ups than it saves (bench model,
// the latency rows at batch 1).
constexpr std::int64_t kSingleThreadMacs = std::int64_t(16) << 20;

dnnl::engine& cpuEngine() {
  static dnnl::engine engine(dnnl::engine::kind::cpu, 0);
  return engine;
}

// A CPU stream runs primitives in order on the calling thread (OpenMP inside), but one stream
// object must not be used by two threads at once.
dnnl::stream& threadStream() {
  thread_local dnnl::stream stream(cpuEngine());
  return stream;
}

dnnl::primitive_attr userScratchpad() {
  dnnl::primitive_attr attr;
  attr.set_scratchpad_mode(dnnl::scratchpad_mode::user);
  return attr;
}

// oneDNN falls back to reference loops where the CPU lacks the instructions (bfloat16 before
// AVX-512): far slower than ATen's path, so such a primitive counts as unsupported.
bool isReference(const dnnl::matmul::primitive_desc& pd) {
  return std::strstr(pd.impl_info_str(), "ref") != nullptr;
}

}  // namespace

struct PackedGraphConv::Plan {
  std::int64_t batch = 0, rowStride = 0;
  int threads = 0;
  Desc x, support, att, supportAsWeights, out;
  dnnl::matmul timesWeight, timesAdjacency;
  dnnl::memory packedWeight;  // shared by plans that want the same layout
  std::size_t scratchBytes = 0;
};

std::shared_ptr<PackedGraphConv> PackedGraphConv::make(const torch::Tensor& weight,
                                                       const torch::Tensor& att,
                                                       Precision precision) {
  torch::NoGradGuard guard;
  std::shared_ptr<PackedGraphConv> conv(new PackedGraphConv());
  conv->dtype_ = precision == Precision::BFloat16 ? torch::kBFloat16 : torch::kFloat32;
  conv->weightSource_ = weight.detach();
  conv->att_ = att.detach().to(conv->dtype_).contiguous();
  conv->nodes_ = att.size(0);
  conv->in_ = weight.size(0);
  conv->out_ = weight.size(1);
  try {
    conv->planFor(1, conv->in_);
  } catch (const dnnl::error&) {
    return nullptr;
  } catch (const c10::Error&) {
    return nullptr;
  }
  return conv;
}

PackedGraphConv::~PackedGraphConv() = default;

std::shared_ptr<const PackedGraphConv::Plan> PackedGraphConv::planFor(
    std::int64_t batch, std::int64_t rowStride) const {
  const int threads = at::get_num_threads();
  std::lock_guard<std::mutex> lock(mutex_);
  for (const auto& p : plans_)
    if (p->batch == batch && p->rowStride == rowStride && p->threads == threads) return p;

  auto plan = std::make_shared<Plan>();
  plan->batch = batch, plan->rowStride = rowStride, plan->threads = threads;
  const std::int64_t rows = nodes_ * batch;
  const Type type = dtype_ == torch::kBFloat16 ? Type::bf16 : Type::f32;
  SingleThreadScope singleThreaded(rows * in_ * out_ < kSingleThreadMacs);
  dnnl::engine& engine = cpuEngine();
  const dnnl::primitive_attr attr = userScratchpad();

  // X·W: X [N·B, Fin] with its row stride, W in whatever layout the primitive wants.
  plan->x = Desc({rows, in_}, type, dnnl::memory::dims{rowStride, 1});
  plan->support = Desc({rows, out_}, type, Tag::ab);
  Desc anyWeight({in_, out_}, type, Tag::any);
  dnnl::matmul::primitive_desc first(dnnl::matmul::desc(plan->x, anyWeight, plan->support), attr,
                                     engine);
  if (isReference(first)) throw dnnl::error(dnnl_unimplemented, "no native matmul");
  plan->timesWeight = dnnl::matmul(first);

  // A·(XW): the support viewed as [N, B·Fout] is the right-hand matrix; float32 out.
  plan->att = Desc({nodes_, nodes_}, type, Tag::ab);
  plan->supportAsWeights = Desc({nodes_, batch * out_}, type, Tag::ab);
  plan->out = Desc({nodes_, batch * out_}, Type::f32, Tag::ab);
  dnnl::matmul::primitive_desc second(
      dnnl::matmul::desc(plan->att, plan->supportAsWeights, plan->out), attr, engine);
  if (isReference(second)) throw dnnl::error(dnnl_unimplemented, "no native matmul");
  plan->timesAdjacency = dnnl::matmul(second);
  plan->scratchBytes =
      std::max(first.scratchpad_desc().get_size(), second.scratchpad_desc().get_size());

  for (const auto& p : plans_)
    if (p->packedWeight.get_desc() == first.weights_desc()) plan->packedWeight = p->packedWeight;
  if (!plan->packedWeight) {
    torch::Tensor weight = weightSource_.to(dtype_).contiguous();
    dnnl::memory plain({{in_, out_}, type, Tag::ab}, engine, weight.data_ptr());
    plan->packedWeight = dnnl::memory(first.weights_desc(), engine);
    dnnl::reorder(plain, plan->packedWeight).execute(threadStream(), plain, plan->packedWeight);
    threadStream().wait();
  }

  if (plans_.size() >= kMaxPlans) plans_.erase(plans_.begin());
  plans_.push_back(plan);
  return plan;
}

torch::Tensor PackedGraphConv::apply(const torch::Tensor& xIn) const {
  torch::Tensor x = xIn.scalar_type() == dtype_ ? xIn : xIn.to(dtype_);
  // Rows may be strided, but the nodes' row blocks must follow each other evenly.
  if (x.stride(2) != 1 || x.stride(0) != x.size(1) * x.stride(1)) x = x.contiguous();
  TORCH_CHECK(x.size(0) == nodes_ && x.size(2) == in_, "graph convolution input shape");
  const std::int64_t batch = x.size(1);
  std::shared_ptr<const Plan> plan = planFor(batch, x.stride(1));

  torch::Tensor support = torch::empty({nodes_, batch, out_}, x.options());
  torch::Tensor out = torch::empty({nodes_, batch, out_}, x.options().dtype(torch::kFloat32));
  torch::Tensor scratch = torch::empty({std::int64_t(std::max<std::size_t>(plan->scratchBytes, 1))},
                                       x.options().dtype(torch::kUInt8));
  dnnl::engine& engine = cpuEngine();
  dnnl::stream& stream = threadStream();
  dnnl::memory scratchpad({{std::int64_t(plan->scratchBytes)}, Type::u8, Tag::a}, engine,
                          scratch.data_ptr());
  dnnl::memory xMem(plan->x, engine, x.data_ptr());
  dnnl::memory supportMem(plan->support, engine, support.data_ptr());
  plan->timesWeight.execute(stream, {{DNNL_ARG_SRC, xMem},
                                     {DNNL_ARG_WEIGHTS, plan->packedWeight},
                                     {DNNL_ARG_DST, supportMem},
                                     {DNNL_ARG_SCRATCHPAD, scratchpad}});
  dnnl::memory attMem(plan->att, engine, att_.data_ptr());
  dnnl::memory supportRight(plan->supportAsWeights, engine, support.data_ptr());
  dnnl::memory outMem(plan->out, engine, out.data_ptr());
  plan->timesAdjacency.execute(stream, {{DNNL_ARG_SRC, attMem},
                                        {DNNL_ARG_WEIGHTS, supportRight},
                                        {DNNL_ARG_DST, outMem},
                                        {DNNL_ARG_SCRATCHPAD, scratchpad}});
  stream.wait();
  return out;
}

}  // namespace mocast::model
