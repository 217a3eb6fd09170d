// The tensor block cache (model/tensor_cache.h) that the plugin installs: forecasts through it are
// bitwise those without it, freed blocks are reused and stay under the cap, LibTorch's raw
// interface works on it, and releasing it empties it.
#include <cstdio>

#include <c10/core/CPUAllocator.h>
#include <gtest/gtest.h>

#include "model/tensor_cache.h"
#include "torch_test_util.h"

namespace mocast::model {
namespace {

using namespace mocast::testing;

std::vector<float> forecastCmu(GcnPredictor& p, const torch::Tensor& observed) {
  const int batch = int(observed.size(0));
  std::vector<float> out(size_t(batch) * p.info().spec.outputN * p.info().spec.nodeCount);
  p.predictNodes(observed.data_ptr<float>(), batch, out.data());
  return out;
}

TEST(TensorCache, ForecastsAreUnchangedAndBlocksAreReusedUnderTheCap) {
  const std::string dir = sourceDir() + "/assets/checkpoints/dense-cmu-3d-10-25";
  auto predictor = loadGcnPredictor(dir, Precision::Float32);
  ASSERT_TRUE(predictor.ok()) << predictor.error().format();
  const ModelSpec& spec = (*predictor)->info().spec;
  torch::Tensor windows = cmuTrainWindows(32, spec.seqLen(), 77);
  torch::Tensor observed = windows.slice(1, 0, spec.inputN).contiguous();
  const std::vector<float> plain = forecastCmu(**predictor, observed);

  installTensorCache();
  releaseTensorCache();
  const std::vector<float> first = forecastCmu(**predictor, observed);
  const std::size_t afterFirst = tensorCacheBytes();
  const std::vector<float> second = forecastCmu(**predictor, observed);
  const std::size_t afterSecond = tensorCacheBytes();
  std::printf(
      "[ measured ] Dense-GCN CMU, batch 32: %.1f MB cached after one forecast, %.1f MB "
      "after two\n",
      afterFirst / 1048576.0, afterSecond / 1048576.0);
  EXPECT_EQ(first, plain);
  EXPECT_EQ(second, plain);
  EXPECT_GT(afterFirst, std::size_t(1) << 20);
  // The second pass took its blocks from the cache instead of adding a second set.
  EXPECT_LT(afterSecond, afterFirst + afterFirst / 4);

  // A much bigger batch cannot grow the cache past its cap (40 MB).
  torch::Tensor big = cmuTrainWindows(256, spec.seqLen(), 78).slice(1, 0, spec.inputN).contiguous();
  forecastCmu(**predictor, big);
  EXPECT_LE(tensorCacheBytes(), std::size_t(40) << 20);

  // LibTorch's raw interface (oneDNN's buffers) needs the context to be the data pointer.
  c10::Allocator* allocator = c10::GetCPUAllocator();
  void* raw = allocator->raw_allocate(100000);
  ASSERT_NE(raw, nullptr);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(raw) % 64, 0u);
  allocator->raw_deallocate(raw);

  EXPECT_GT(releaseTensorCache(), 0u);
  EXPECT_EQ(tensorCacheBytes(), 0u);
}

}  // namespace
}  // namespace mocast::model
