// Presets and the parameter arithmetic of model_spec.h, against counts derived by hand from the
// layer shapes (docs/models.md §1.6, §2.7). The same counts are checked against the instantiated
// LibTorch modules and PyTorch's numel in test_gcn_reference.cpp.
#include <gtest/gtest.h>

#include "model/model_spec.h"

namespace mocast::model {
namespace {

ModelSpec preset(const std::string& name, Arch arch = Arch::Ltd) {
  ModelSpec s;
  s.arch = arch;
  EXPECT_TRUE(applyPreset(name, s)) << name;
  return s;
}

TEST(ModelSpec, PresetsAreLtdSettings) {
  std::string dataset;
  ModelSpec s;
  ASSERT_TRUE(applyPreset("h36m-3d-10-10", s, &dataset));
  EXPECT_EQ(dataset, "h36m");
  EXPECT_EQ(s.nodeCount, 66);
  EXPECT_EQ(s.dctN, 15);
  EXPECT_EQ(s.seqLen(), 20);
  ASSERT_TRUE(applyPreset("h36m-3d-10-25", s));
  EXPECT_EQ(s.dctN, 30);
  EXPECT_EQ(s.seqLen(), 35);
  ASSERT_TRUE(applyPreset("cmu-3d-10-25", s, &dataset));
  EXPECT_EQ(dataset, "cmu");
  EXPECT_EQ(s.nodeCount, 75);
  EXPECT_EQ(s.jointSet, "cmu-25");
  EXPECT_EQ(s.dctN, 30);
  EXPECT_FALSE(applyPreset("cmu-3d-10-10", s));
  ASSERT_TRUE(applyPreset("h36m-3d-50-25", s, &dataset));
  EXPECT_EQ(dataset, "h36m");
  EXPECT_EQ(s.inputN, 50);
  EXPECT_EQ(s.outputN, 25);
  EXPECT_EQ(presetChoices(), "h36m-3d-10-10, h36m-3d-10-25, cmu-3d-10-25 or h36m-3d-50-25");
  EXPECT_EQ(defaultPreset(Arch::Simlpe), "h36m-3d-50-25");
  EXPECT_EQ(defaultPreset(Arch::Ltd), "");
}

TEST(ModelSpec, SimlpeParameterCountDerivedByHand) {
  // docs/models.md §12.2: fc_in and fc_out 66·66 + 66 = 4422 each; a block's temporal linear
  // 50·50 + 50 = 2550 and its norm's alpha and beta 2·66 = 132, so 2682, ×48 = 128736;
  // total 2·4422 + 128736 = 137580, the paper's count.
  ModelSpec s = preset("h36m-3d-50-25", Arch::Simlpe);
  applyArchDefaults(s);
  EXPECT_EQ(s.hidden, 66);
  EXPECT_EQ(s.numStage, 48);
  EXPECT_EQ(s.dctN, 50);
  EXPECT_EQ(s.stepN, 10);
  EXPECT_EQ(parameterCount(s), 137580);
  EXPECT_EQ(kArchNames.parse("simlpe"), Arch::Simlpe);
  EXPECT_EQ(parseTrainableArch("simlpe"), Arch::Simlpe);
}

TEST(ModelSpec, LtdParameterCountsDerivedByHand) {
  // GraphConvolution(i → o) on N nodes has i·o + N² + o values; BatchNorm1d(N·h) has 2·N·h.
  // H3.6M (N = 66, hidden 256, 12 blocks, dct 15):
  //   gc1 15·256 + 66² + 256 = 3840 + 4356 + 256 = 8452;  bn1 2·66·256 = 33792
  //   block 2·(256·256 + 4356 + 256) + 2·33792 = 2·70148 + 67584 = 207880;  ×12 = 2494560
  //   gc7 256·15 + 4356 + 15 = 8211
  //   total 8452 + 33792 + 2494560 + 8211 = 2545015
  EXPECT_EQ(parameterCount(preset("h36m-3d-10-10")), 2545015);
  // dct 30: gc1 and gc7 each gain 15·256 (+ 15 on gc7's bias): 2545015 + 2·3840 + 15 = 2552710.
  EXPECT_EQ(parameterCount(preset("h36m-3d-10-25")), 2552710);
  // CMU (N = 75, dct 30): gc1 30·256 + 5625 + 256 = 13561; bn 2·75·256 = 38400;
  //   block 2·(65536 + 5625 + 256) + 2·38400 = 219634, ×12 = 2635608; gc7 7680 + 5625 + 30 = 13335
  //   total 13561 + 38400 + 2635608 + 13335 = 2700904
  EXPECT_EQ(parameterCount(preset("cmu-3d-10-25")), 2700904);
  // Angle model (N = 48, dct 20), docs/models.md §1.6: 2263828.
  ModelSpec angle = preset("h36m-3d-10-10");
  angle.nodeCount = 48, angle.dctN = 20;
  EXPECT_EQ(parameterCount(angle), 2263828);
}

TEST(ModelSpec, DenseBottleneckCountDerivedByHand) {
  // N = 66, dct 15, C0 = 256, g = 128, 12 blocks; block l (0-based) takes w_l = 256 + 128·l:
  //   gc_in 8452 + bn_in 33792
  //   block l: gc1 (w_l·128 + 4356 + 128) + bn1 16896 + gc2 (16384 + 4356 + 128) + bn2 16896
  //     Σ w_l·128 = 128·(12·256 + 128·66) = 1474560;  constants 12·(4484 + 16896 + 20868 + 16896) =
  //     709728
  //   gc_out (256 + 12·128 = 1792 → 15): 26880 + 4356 + 15 = 31251
  //   total 8452 + 33792 + 1474560 + 709728 + 31251 = 2257783 (docs/models.md §2.7: ≈ 2.26 M)
  ModelSpec s = preset("h36m-3d-10-10", Arch::Dense);
  EXPECT_EQ(s.firstLayer, DenseFirstLayer::Bottleneck);
  EXPECT_EQ(s.growth, 128);
  EXPECT_EQ(parameterCount(s), 2257783);
  // Keep reading, g = C0 = 256 (the public code's layout): block l has gc1 C_l → C_l with
  // C_l = 256·(l + 1), so Σ C_l² = 65536·Σ(l+1)² = 65536·650 = 42598400 dominates: > 45 M in all.
  s.firstLayer = DenseFirstLayer::Keep;
  s.growth = 256;
  EXPECT_GT(parameterCount(s), 45000000);
  EXPECT_EQ(parameterCount(ModelSpec{Arch::ZeroVelocity}), 0);
}

}  // namespace
}  // namespace mocast::model
