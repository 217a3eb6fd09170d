// Per-thread team sizes for LibTorch and oneDNN (see thread_budget.h).
#include "model/thread_budget.h"

#include <algorithm>

#include <ATen/Parallel.h>

extern "C" void omp_set_num_threads(int);  // GNU libgomp, the runtime LibTorch and oneDNN use

namespace mocast::model {

void useThreadsOnThisThread(int threads) {
  // ATen sets a thread's OpenMP team size to the process default on its first parallel call, in
  // LibTorch and (inlined) in this library; both run first so that they cannot undo this later.
  at::internal::lazy_init_num_threads();
  (void)at::get_num_threads();
  omp_set_num_threads(std::max(threads, 1));
}

}  // namespace mocast::model
