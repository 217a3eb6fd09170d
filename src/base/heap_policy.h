// How mocast's processes use glibc's heap: the one place that calls mallopt and malloc_trim.
// Batch work (train, eval, their benchmarks) frees megabyte tensors every layer and wants them
// kept for the next batch; the viewer keeps thousands of small forecasts for a long time and
// wants big blocks handed back. See docs/architecture.md §3.6.
#pragma once

namespace mocast {

enum class HeapUse {
  Batch,        // keep freed memory in the heap for reuse (else every batch faults it in anew)
  Interactive,  // map big blocks and hand them back on free; keep a few MB at the heap's top
};

// Call once, early, before the allocations it is for.
void setHeapUse(HeapUse use);

// Hands memory that glibc still holds (in every arena) back to the kernel: after a thread's
// burst of temporaries, e.g. a checkpoint read or a batch of forecasts.
void returnFreedMemory();

}  // namespace mocast
