// Training works end to end: a few hundred Adam steps on one fixed batch of real CMU windows drive
// LTD's loss (docs/models.md §4.2) far down for both architectures, through the fused op's
// backward, and the BatchNorm running statistics follow, so the eval-mode loss on that batch falls
// too. Narrow nets (the real 75 nodes, dct 30, 10 → 25, but hidden 64 and 2 blocks) keep it to
// seconds on a loaded machine.
#include <chrono>
#include <cstdio>

#include <gtest/gtest.h>

#include "torch_test_util.h"

namespace mocast::model {
namespace {

using namespace mocast::testing;

struct OverfitResult {
  double start, end, evalEnd, seconds;
};

OverfitResult overfit(ModelSpec spec, int steps) {
  torch::manual_seed(3);
  auto net = makeNet(spec);
  const DctBasis dct = DctBasis::make(spec.seqLen(), spec.dctN);
  const torch::Tensor batch = cmuTrainWindows(16, spec.seqLen(), 2024);
  // lr 1e-2 rather than LTD's 5e-4: the point is to fit one batch in few steps.
  torch::optim::Adam adam(net->parameters(), torch::optim::AdamOptions(1e-2));
  auto t0 = std::chrono::steady_clock::now();
  net->train();
  OverfitResult r{};
  for (int k = 0; k < steps; ++k) {
    auto loss = ltdLoss(*net, spec, dct, batch);
    if (k == 0) r.start = loss.item<double>();
    adam.zero_grad();
    loss.backward();
    torch::nn::utils::clip_grad_norm_(net->parameters(), 1.0);  // as LTD trains
    adam.step();
    r.end = loss.item<double>();
  }
  net->eval();
  torch::NoGradGuard guard;
  r.evalEnd = ltdLoss(*net, spec, dct, batch).item<double>();
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

ModelSpec narrow(Arch arch) {
  ModelSpec s;
  s.arch = arch;
  EXPECT_TRUE(applyPreset("cmu-3d-10-25", s));
  s.hidden = 64;
  s.numStage = 2;
  s.growth = 32;
  s.dropout = 0.0;
  return s;
}

TEST(Overfit, OneRealCmuBatchIsLearnedByBothArchitectures) {
  for (Arch arch : {Arch::Ltd, Arch::Dense}) {
    OverfitResult r = overfit(narrow(arch), 300);
    std::printf(
        "[ measured ] overfit %s: loss %.2f -> %.2f mm (eval mode %.2f mm) in 300 steps, %.1f s\n",
        std::string(archName(arch)).c_str(), r.start, r.end, r.evalEnd, r.seconds);
    EXPECT_GT(r.start, 10.0);  // real motion: the padded observation is far from the truth
    EXPECT_LT(r.end, 0.2 * r.start) << archName(arch);
    EXPECT_LT(r.evalEnd, 0.2 * r.start) << archName(arch);
  }
}

}  // namespace
}  // namespace mocast::model
