// numpy's legacy RandomState, as far as the evaluation protocols use it: seeding with an int and
// randint(low, high) by masked rejection on 32-bit Mersenne Twister draws (docs/models.md §7).
#pragma once

#include <cstdint>
#include <random>

namespace mocast::model {

class NumpyRandomState {
 public:
  explicit NumpyRandomState(std::uint32_t seed) : mt_(seed) {}
  // Uniform integer in [low, high), as numpy.random.RandomState.randint(low, high).
  std::int64_t randint(std::int64_t low, std::int64_t high);

 private:
  std::mt19937 mt_;  // same init_genrand recurrence as numpy's mt19937_seed
};

}  // namespace mocast::model
