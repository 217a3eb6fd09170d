// The arithmetic a GCN predicts with. float32 is exact to the PyTorch reference; bfloat16 runs
// the graph convolutions' matrix products on bfloat16 inputs (float32 accumulation; DCT, BN,
// activations and residuals stay float32), which CPUs with AVX512_BF16 do several times faster.
// "auto" picks bfloat16 only on such a CPU. No LibTorch here, so the app can parse the flag.
#pragma once

#include <optional>
#include <string_view>

#include "base/enum_names.h"

namespace mocast::model {

enum class Precision { Auto, Float32, BFloat16 };
// Exactly these spellings, for the flag, the settings file and errors.
inline constexpr EnumNames<Precision, 3> kPrecisionNames{{"auto", "float32", "bfloat16"}};
static_assert(kPrecisionNames.size() == std::size_t(Precision::BFloat16) + 1,
              "a name per Precision");
inline std::string_view precisionName(Precision precision) {
  return kPrecisionNames[precision];
}
inline std::optional<Precision> parsePrecision(std::string_view text) {
  return kPrecisionNames.parse(text);
}

inline constexpr const char* kPrecisionHelp =
    "model arithmetic: float32, bfloat16 (matrix products only) or auto (bfloat16 where the CPU "
    "has native bfloat16 dot products, AVX512_BF16)";

// AVX512_BF16 (CPUID leaf 7, sub-leaf 1, EAX bit 5) with the OS saving AVX-512 state.
bool cpuHasNativeBfloat16();

// Auto → BFloat16 where cpuHasNativeBfloat16(), else Float32; the others stay as they are.
Precision resolvePrecision(Precision precision);

}  // namespace mocast::model
