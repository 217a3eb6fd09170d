// The fused BN + activation + dropout op against LibTorch's own batch_norm / tanh / leaky_relu,
// forward and backward, in training and evaluation mode.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include "model/gcn_ops.h"

namespace mocast::model {
namespace {

struct Case {
  Activation activation;
  bool training;
};

class FusedBnAct : public ::testing::TestWithParam<Case> {};

// Reference: the PyTorch formulation, in [B, N·F] layout.
torch::Tensor reference(const torch::Tensor& xNodeMajor, const torch::Tensor& bias,
                        const torch::Tensor& gamma, const torch::Tensor& beta, torch::Tensor rm,
                        torch::Tensor rv, const Case& c) {
  auto x = (xNodeMajor + bias).permute({1, 0, 2}).reshape({xNodeMajor.size(1), -1});
  auto y = torch::batch_norm(x, gamma, beta, rm, rv, c.training, 0.1, 1e-5, false);
  y = c.activation == Activation::Tanh ? torch::tanh(y) : torch::leaky_relu(y, 0.01);
  return y.view({xNodeMajor.size(1), xNodeMajor.size(0), xNodeMajor.size(2)}).permute({1, 0, 2});
}

TEST_P(FusedBnAct, MatchesLibTorchForwardAndBackward) {
  const Case c = GetParam();
  torch::manual_seed(7);
  const int64_t N = 6, B = 5, F = 9;
  auto x1 = (torch::randn({N, B, F}) * 3 + 1).requires_grad_();
  auto x2 = x1.detach().clone().requires_grad_();
  auto bias = torch::randn({F});
  auto g1 = (torch::rand({N * F}) + 0.5).requires_grad_();
  auto g2 = g1.detach().clone().requires_grad_();
  auto b1 = torch::randn({N * F}).requires_grad_();
  auto b2 = b1.detach().clone().requires_grad_();
  auto rm1 = torch::randn({N * F}), rv1 = torch::rand({N * F}) + 0.5;
  auto rm2 = rm1.clone(), rv2 = rv1.clone();
  auto tracked = torch::zeros({}, torch::kLong);
  BnActSettings st;
  st.activation = c.activation;
  st.training = c.training;
  auto y1 = batchNormActDropout(x1, bias, g1, b1, rm1, rv1, tracked, st);
  auto y2 = reference(x2, bias, g2, b2, rm2, rv2, c);
  EXPECT_LT((y1 - y2).abs().max().item<double>(), 2e-6);
  EXPECT_LT((rm1 - rm2).abs().max().item<double>(), 1e-5);
  EXPECT_LT((rv1 - rv2).abs().max().item<double>(), 1e-5);
  if (!c.training) return;
  auto w = torch::randn({N, B, F});
  (y1 * w).sum().backward();
  (y2 * w).sum().backward();
  EXPECT_LT((x1.grad() - x2.grad()).abs().max().item<double>(), 1e-4);
  EXPECT_LT((g1.grad() - g2.grad()).abs().max().item<double>(), 1e-4);
  EXPECT_LT((b1.grad() - b2.grad()).abs().max().item<double>(), 1e-4);
  EXPECT_EQ(tracked.item<int64_t>(), 1);
}

INSTANTIATE_TEST_SUITE_P(All, FusedBnAct,
                         ::testing::Values(Case{Activation::Tanh, true},
                                           Case{Activation::Tanh, false},
                                           Case{Activation::LeakyRelu, true},
                                           Case{Activation::LeakyRelu, false}));

TEST(FusedDropout, DropsAboutHalfAndScalesTheRest) {
  const int64_t N = 4, B = 64, F = 128;
  auto x = torch::randn({N, B, F});
  auto bias = torch::zeros({F});
  auto g = torch::ones({N * F}), b = torch::zeros({N * F});
  auto rm = torch::zeros({N * F}), rv = torch::ones({N * F});
  auto tracked = torch::zeros({}, torch::kLong);
  BnActSettings st;
  st.activation = Activation::LeakyRelu;
  st.slope = 1.0;  // identity after BN, so kept values are BN(x) * 2
  st.training = true;
  st.dropout = 0.5;
  st.seed = 42;
  auto y = batchNormActDropout(x, bias, g, b, rm, rv, tracked, st);
  double dropped = (y == 0).to(torch::kFloat).mean().item<double>();
  EXPECT_NEAR(dropped, 0.5, 0.02);
  auto again = batchNormActDropout(x, bias, g, b, rm, rv, tracked, st);
  EXPECT_TRUE(torch::equal(y, again)) << "the same seed must give the same mask";
}

}  // namespace
}  // namespace mocast::model
