// Per-thread team sizes for LibTorch and oneDNN (see thread_budget.h).
#include "model/thread_budget.h"

#include <algorithm>

#include <ATen/Parallel.h>

// The OpenMP runtime's own calls (GNU libgomp, linked as LibTorch and oneDNN link it).
extern "C" {
int omp_get_max_threads(void);
void omp_set_num_threads(int);
}

namespace mocast::model {

void useThreadsOnThisThread(int threads) {
  // ATen sets a thread's OpenMP team size to the process default on its first parallel call, in
  // LibTorch and (inlined) in this library; both run first so that they cannot undo this later.
  at::internal::lazy_init_num_threads();
  (void)at::get_num_threads();
  omp_set_num_threads(std::max(threads, 1));
}

SingleThreadScope::SingleThreadScope(bool active) : saved_(active ? omp_get_max_threads() : 0) {
  if (active) omp_set_num_threads(1);
}

SingleThreadScope::~SingleThreadScope() {
  if (saved_) omp_set_num_threads(saved_);
}

}  // namespace mocast::model
