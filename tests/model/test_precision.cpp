// The --precision names, and "auto" against the kernel's own report of the CPU: bfloat16 exactly
// where /proc/cpuinfo lists avx512_bf16 (an independent reading of the same CPUID bit).
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "model/precision.h"

namespace mocast::model {
namespace {

TEST(Precision, NamesParseAndPrintBack) {
  for (Precision p : {Precision::Auto, Precision::Float32, Precision::BFloat16})
    EXPECT_EQ(parsePrecision(precisionName(p)), p);
  // No aliases: the flag's check and the settings file accept the same three names.
  EXPECT_FALSE(parsePrecision("bf16").has_value());
  EXPECT_FALSE(parsePrecision("fp32").has_value());
  EXPECT_FALSE(parsePrecision("half").has_value());
  EXPECT_FALSE(parsePrecision("").has_value());
}

TEST(Precision, AutoIsBfloat16ExactlyWhereTheKernelListsAvx512Bf16) {
  std::ifstream in("/proc/cpuinfo");
  if (!in) GTEST_SKIP() << "no /proc/cpuinfo";
  std::string line;
  bool listed = false, sawFlags = false;
  while (std::getline(in, line))
    if (line.rfind("flags", 0) == 0) {
      sawFlags = true;
      std::istringstream words(line);
      for (std::string w; words >> w;) listed = listed || w == "avx512_bf16";
      break;
    }
  if (!sawFlags) GTEST_SKIP() << "/proc/cpuinfo has no flags line on this architecture";
  EXPECT_EQ(cpuHasNativeBfloat16(), listed);
  EXPECT_EQ(resolvePrecision(Precision::Auto), listed ? Precision::BFloat16 : Precision::Float32);
  EXPECT_EQ(resolvePrecision(Precision::Float32), Precision::Float32);
  EXPECT_EQ(resolvePrecision(Precision::BFloat16), Precision::BFloat16);
}

}  // namespace
}  // namespace mocast::model
