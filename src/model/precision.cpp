// Precision names and the CPU check behind "auto" (see precision.h).
#include "model/precision.h"

#if defined(__x86_64__) || defined(__i386__)
#include <cpuid.h>
#endif

namespace mocast::model {

bool cpuHasNativeBfloat16() {
#if defined(__x86_64__) || defined(__i386__)
  // __builtin_cpu_supports checks that the OS enabled the AVX-512 register state as well.
  if (!__builtin_cpu_supports("avx512f")) return false;
  unsigned eax = 0, ebx = 0, ecx = 0, edx = 0;
  if (!__get_cpuid_count(7, 1, &eax, &ebx, &ecx, &edx)) return false;
  return (eax >> 5) & 1u;
#else
  return false;
#endif
}

Precision resolvePrecision(Precision precision) {
  if (precision != Precision::Auto) return precision;
  return cpuHasNativeBfloat16() ? Precision::BFloat16 : Precision::Float32;
}

}  // namespace mocast::model
