// How the batch commands (train, eval) and their benchmark use glibc's heap. They allocate and
// free megabyte tensors every layer; by default glibc hands each back to the kernel and faults it
// in again on the next batch (training 2.4x slower, measured). The viewer has its own policy
// (Viewer::run): it should hand memory back.
#pragma once

namespace mocast::model {

// Keeps freed memory in the heap for reuse. Call once, early, in a batch process.
void keepFreedMemoryInTheHeap();

}  // namespace mocast::model
