// The readers' fast path for plain decimals (TextScanner::plainDecimal) against std::from_chars,
// the general path it stands in for: on every value it accepts it must give the same double, bit
// for bit, and it must leave everything else (exponents, long digit strings, junk) to number().
#include <charconv>
#include <cstdint>
#include <cstring>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "motion/text_scanner.h"

namespace mocast::testing {
namespace {

using motion::TextScanner;

std::uint64_t bitsOf(double v) {
  std::uint64_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

// What the general path reads for `text`: number()'s value, or nullopt when it refuses.
bool generalRead(const std::string& text, double& out, size_t& used) {
  TextScanner sc("test", text);
  if (sc.number(out) != TextScanner::NumberStatus::Ok) return false;
  used = size_t(sc.pos() - text.data());
  return true;
}

void expectSameAsGeneral(const std::string& text) {
  TextScanner fast("test", text);
  double v = 0.0;
  if (!fast.plainDecimal(v)) {
    EXPECT_EQ(fast.pos(), text.data()) << "a refusal must leave the cursor: " << text;
    return;
  }
  double ref = 0.0;
  size_t used = 0;
  ASSERT_TRUE(generalRead(text, ref, used)) << "fast path accepted what number() refuses: " << text;
  EXPECT_EQ(bitsOf(v), bitsOf(ref)) << text;
  EXPECT_EQ(size_t(fast.pos() - text.data()), used) << text;
}

// A sign, `intDigits` integer digits and `decimals` decimals, then a blank or a line end.
std::string randomDecimal(std::mt19937_64& rng, int intDigits, int decimals) {
  std::string s;
  if (rng() % 2) s += '-';
  for (int d = 0; d < intDigits; ++d) s += char('0' + rng() % 10);
  if (decimals > 0) {
    s += '.';
    for (int d = 0; d < decimals; ++d) s += char('0' + rng() % 10);
  }
  return s + ((rng() % 2) ? " " : "\n");
}

TEST(NumberParsing, PlainDecimalsMatchFromCharsBitForBit) {
  std::mt19937_64 rng(7);
  // Up to 25 digits, so that both sides of the fast path's 2^53 limit are covered.
  for (int i = 0; i < 200000; ++i)
    expectSameAsGeneral(randomDecimal(rng, 1 + int(rng() % 8), int(rng() % 18)));
}

TEST(NumberParsing, FastPathTakesWhatExportersWrite) {
  std::mt19937_64 rng(11);
  for (int i = 0; i < 20000; ++i) {
    // As BVH exporters write values: up to 4 integer digits and 6 decimals.
    std::string s = randomDecimal(rng, 1 + int(rng() % 4), int(rng() % 7));
    TextScanner sc("test", s);
    double v;
    EXPECT_TRUE(sc.plainDecimal(v)) << s;
  }
}

TEST(NumberParsing, EdgeCasesMatchOrDefer) {
  for (const char* s : {"0",
                        "-0",
                        "-0.000000",
                        "+1.5",
                        "7",
                        "0.5",
                        "123456789012345678",
                        "9007199254740993",
                        "9007199254740992.0",
                        "0.0000000000000000000001",
                        "0.00000000000000000000001",
                        "1e5",
                        "1.5E-3",
                        "5.",
                        ".5",
                        "-",
                        "+",
                        "1.2.3",
                        "1,5",
                        "nan",
                        "inf",
                        "12abc",
                        "1.5\t2.5",
                        "99999999999999999999",
                        "1.5\r\n",
                        "3.14159265358979323846",
                        "-1234.5678"})
    expectSameAsGeneral(s);
}

TEST(NumberParsing, DefersWhatOnlyTheGeneralPathReads) {
  for (const char* s : {"1e5", "1.5E-3", "5.", ".5", "99999999999999999999", "12abc", "nan"}) {
    TextScanner sc("test", s);
    double v;
    EXPECT_FALSE(sc.plainDecimal(v)) << s;
  }
}

}  // namespace
}  // namespace mocast::testing
