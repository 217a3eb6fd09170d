// libFuzzer target for model::readStateDictBytes: the checks are in fuzz_entry_points.h, shared
// with the ctest that replays tests/fuzz/regressions. Built with MOCAST_FUZZ=ON and run by
// scripts/fuzz. by scripts/fuzz.
#include "fuzz_entry_points.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return mocast::fuzz::fuzzStateDict(data, size);
}
