// The heap policy (see heap_policy.h).
#include "base/heap_policy.h"

#include <malloc.h>

namespace mocast {

void setHeapUse(HeapUse use) {
  if (use == HeapUse::Batch) {
    mallopt(M_MMAP_THRESHOLD, 512 << 20);
    mallopt(M_TRIM_THRESHOLD, 1 << 30);
    mallopt(M_TOP_PAD, 64 << 20);
    return;
  }
  // Under glibc's dynamic mmap threshold the viewer's freed tensors come from the heap, and the
  // holes they leave between forecasts stay resident; a fixed threshold maps them and hands them
  // back on free (bench/results/render.json, peak memory).
  mallopt(M_MMAP_THRESHOLD, 128 << 10);
  // A fixed mmap threshold also fixes the trim threshold at 128 KB: every frame would then give
  // the top of the heap back with brk and fault it in again. Keep a few MB.
  mallopt(M_TRIM_THRESHOLD, 8 << 20);
  mallopt(M_TOP_PAD, 4 << 20);
}

void returnFreedMemory() {
  malloc_trim(0);
}

}  // namespace mocast
