// A CPU allocator for LibTorch tensors that keeps freed blocks for the next tensor of the same
// size. Every layer of a forecast frees tensors of the sizes the next batch asks for again; the
// viewer hands large blocks back to the kernel (its mmap threshold is 128 KB, to keep memory low
// between forecasts), so without this cache each of them was mapped and faulted in anew, and a
// forecasting viewer spent much of its time in the kernel. The plugin installs it; the viewer
// empties it when its forecasts are done.
#pragma once

#include <cstddef>

namespace mocast::model {

// Makes the cache LibTorch's CPU allocator (idempotent). Tensors made before keep their deleter.
void installTensorCache();

// Frees every cached block (tensors still alive are untouched); returns the bytes freed.
std::size_t releaseTensorCache();

// Bytes held in the cache right now (for tests and reports).
std::size_t tensorCacheBytes();

}  // namespace mocast::model
