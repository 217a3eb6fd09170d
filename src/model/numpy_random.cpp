// numpy RandomState.randint reproduction (see numpy_random.h).
#include "model/numpy_random.h"

#include <cassert>

namespace mocast::model {

std::int64_t NumpyRandomState::randint(std::int64_t low, std::int64_t high) {
  assert(high > low && "randint needs high > low (numpy raises ValueError)");
  std::uint64_t range = std::uint64_t(high - low - 1);
  if (range == 0) return low;
  assert(range <= 0xFFFFFFFFull && "only 32-bit ranges are reproduced");
  std::uint32_t mask = std::uint32_t(range);
  mask |= mask >> 1, mask |= mask >> 2, mask |= mask >> 4, mask |= mask >> 8, mask |= mask >> 16;
  for (;;) {
    std::uint32_t v = std::uint32_t(mt_()) & mask;
    if (v <= range) return low + std::int64_t(v);
  }
}

}  // namespace mocast::model
