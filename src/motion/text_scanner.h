// A cursor over a whole text file held in memory, shared by the BVH and exp-map readers. It knows
// line and column (for `FILE:LINE:COL` errors), treats CR, LF and CRLF alike, and parses numbers
// with std::from_chars, reading underflow (below float's normal range) as 0 and refusing NaN,
// infinity and float overflow.
#pragma once

#include <cfloat>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>

#include "base/result.h"

namespace mocast::motion {

class TextScanner {
 public:
  TextScanner(std::string_view path, std::string_view text)
      : path_(path),
        begin_(text.data()),
        p_(text.data()),
        end_(text.data() + text.size()),
        lineStart_(text.data()) {}

  bool atEnd() const { return p_ >= end_; }
  bool atEol() const { return p_ >= end_ || *p_ == '\n' || *p_ == '\r'; }
  const char* pos() const { return p_; }
  int line() const { return line_; }
  int col() const { return static_cast<int>(p_ - lineStart_) + 1; }
  int colOf(const char* at) const { return static_cast<int>(at - lineStart_) + 1; }
  const std::string& path() const { return path_; }

  static bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\v' || c == '\f'; }

  // Spaces and tabs, not newlines.
  void skipBlanks() {
    while (p_ < end_ && isBlank(*p_)) ++p_;
  }
  // One newline of any flavour, if there is one.
  bool skipNewline() {
    if (p_ >= end_) return false;
    if (*p_ == '\r') {
      ++p_;
      if (p_ < end_ && *p_ == '\n') ++p_;
    } else if (*p_ == '\n') {
      ++p_;
    } else {
      return false;
    }
    ++line_;
    lineStart_ = p_;
    return true;
  }
  // Blanks and newlines.
  void skipWhitespace() {
    for (;;) {
      skipBlanks();
      if (!skipNewline()) return;
    }
  }
  // The rest of the current line (without its newline), leaving the cursor before the newline.
  std::string_view restOfLine() {
    const char* s = p_;
    while (p_ < end_ && *p_ != '\n' && *p_ != '\r') ++p_;
    return {s, size_t(p_ - s)};
  }
  // The next run of non-whitespace characters on this line ("" at end of line).
  std::string_view token() {
    skipBlanks();
    const char* s = p_;
    while (p_ < end_ && !isBlank(*p_) && *p_ != '\n' && *p_ != '\r') ++p_;
    return {s, size_t(p_ - s)};
  }
  void skipToEol() {
    while (p_ < end_ && *p_ != '\n' && *p_ != '\r') ++p_;
  }
  void advance(const char* to) { p_ = to; }

  enum class NumberStatus { Ok, NotANumber, NotFinite, TooLarge };

  // Parses a number starting at the cursor (no leading blanks skipped). On success the cursor
  // moves past it. Underflow reads as 0, as docs/viewer.md §2 asks.
  NumberStatus number(double& out) {
    const char* s = p_;
    if (s < end_ && *s == '+') ++s;  // from_chars rejects a leading '+'
    auto [q, ec] = std::from_chars(s, end_, out);
    if (q == s) return NumberStatus::NotANumber;
    if (ec == std::errc::result_out_of_range) {
      if (exponentIsNegative(s, q)) {
        out = 0.0;
      } else {
        p_ = q;
        return NumberStatus::TooLarge;
      }
    }
    p_ = q;
    if (!std::isfinite(out)) return NumberStatus::NotFinite;
    if (std::fabs(out) > FLT_MAX) return NumberStatus::TooLarge;
    // Values are stored as float: below float's normal range (1e-40, say) is underflow too.
    if (std::fabs(out) < FLT_MIN) out = 0.0;
    return NumberStatus::Ok;
  }

  // The common case of a plain decimal ("-12.3456", "7", "0.5") that ends at a blank or a line
  // end, read to exactly what number() gives: with at most 2^53 as the digits and at most 22
  // decimals, digits / 10^decimals is one correctly rounded division of two exact doubles
  // (Clinger's fast path), so it equals from_chars' result. Anything else returns false with the
  // cursor unmoved, for number() to read or refuse. Faster than from_chars (bench motion).
  bool plainDecimal(double& out) {
    static constexpr double kPow10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                        1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                        1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
    const char* s = p_;
    bool negative = false;
    if (s < end_ && (*s == '-' || *s == '+')) negative = *s == '-', ++s;
    std::uint64_t digits = 0;
    int count = 0, decimals = 0;
    const char* intStart = s;
    while (s < end_ && unsigned(*s - '0') < 10)
      digits = digits * 10 + unsigned(*s++ - '0'), ++count;
    if (s == intStart) return false;
    if (s < end_ && *s == '.') {
      const char* fracStart = ++s;
      while (s < end_ && unsigned(*s - '0') < 10)
        digits = digits * 10 + unsigned(*s++ - '0'), ++count;
      decimals = int(s - fracStart);
      if (decimals == 0) return false;
    }
    // 19 digits cannot overflow 64 bits; past that, or past the fast path's range, defer.
    if (count > 19 || digits > (std::uint64_t(1) << 53) || decimals > 22) return false;
    if (s < end_ && !isBlank(*s) && *s != '\n' && *s != '\r') return false;
    double v = double(digits) / kPow10[decimals];
    out = digits == 0 ? 0.0 : (negative ? -v : v);  // number() also reads -0 as 0
    p_ = s;
    return true;
  }

  Error errorAt(const char* at, std::string what, std::string hint) const {
    return makeError(path_, line_, colOf(at), std::move(what), std::move(hint));
  }
  Error error(std::string what, std::string hint) const {
    return errorAt(p_, std::move(what), std::move(hint));
  }

  // 1-based line of a position before the cursor (CR, LF and CRLF each end one line).
  int lineOf(const char* at) const {
    int line = 1;
    for (const char* c = begin_; c < at; ++c)
      if (*c == '\n' || (*c == '\r' && !(c + 1 < end_ && c[1] == '\n'))) ++line;
    return line;
  }

 private:
  static bool exponentIsNegative(const char* s, const char* e) {
    for (const char* c = s; c + 1 < e; ++c)
      if ((*c == 'e' || *c == 'E') && c[1] == '-') return true;
    return false;
  }

  std::string path_;
  const char* begin_;
  const char* p_;
  const char* end_;
  const char* lineStart_;
  int line_ = 1;
};

}  // namespace mocast::motion
