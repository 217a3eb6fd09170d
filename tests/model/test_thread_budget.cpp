// useThreadsOnThisThread: a thread given one core runs ATen's parallel loops on a team of one,
// also after its first parallel call (where ATen would reset the team to the process default),
// and the thread that started it keeps its own team size.
#include <atomic>
#include <thread>

#include <ATen/Parallel.h>
#include <gtest/gtest.h>
#include <torch/torch.h>

#include "model/thread_budget.h"

namespace mocast::model {
namespace {

// The distinct OpenMP threads an ATen parallel loop over many grains ran on.
int threadsUsedByParallelFor() {
  std::atomic<int> mask{0};
  at::parallel_for(0, 1024, 1,
                   [&](int64_t, int64_t) { mask |= 1 << std::min(at::get_thread_num(), 30); });
  return __builtin_popcount(unsigned(mask.load()));
}

TEST(ThreadBudget, OneThreadsTeamStaysOneAndTheCallerKeepsItsOwn) {
  const int processDefault = at::get_num_threads();  // given back: later tests run with it
  at::set_num_threads(2);
  const int callerTeam = at::get_num_threads();
  int workerTeam = -1, workerUsed = -1;
  std::thread worker([&] {
    useThreadsOnThisThread(1);
    (void)torch::ones({64, 64}).sum();  // a first ATen call on this thread
    workerUsed = threadsUsedByParallelFor();
    workerTeam = at::get_num_threads();
  });
  worker.join();
  EXPECT_EQ(workerTeam, 1);
  EXPECT_EQ(workerUsed, 1);
  EXPECT_EQ(at::get_num_threads(), callerTeam);
  at::set_num_threads(processDefault);
}

}  // namespace
}  // namespace mocast::model
