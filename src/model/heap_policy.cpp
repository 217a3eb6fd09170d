// The batch commands' heap policy (see heap_policy.h).
#include "model/heap_policy.h"

#include <malloc.h>

namespace mocast::model {

void keepFreedMemoryInTheHeap() {
  mallopt(M_MMAP_THRESHOLD, 512 << 20);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  mallopt(M_TOP_PAD, 64 << 20);
}

}  // namespace mocast::model
