// Exp-map text reader (see expmap_reader.h). One pass with from_chars; each row's value count is
// checked, and a cut-off last row is dropped with a warning, as for BVH.
#include "motion/expmap_reader.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <limits>

#include "base/file_io.h"
#include "motion/clip_finish.h"
#include "motion/dataset_skeletons.h"
#include "motion/joint_set.h"
#include "motion/text_scanner.h"

namespace mocast::motion {

namespace {

constexpr int kH36mValues = 99;
constexpr int kCmuValues = 117;
const char* kHint = "H3.6M rows have 99 and CMU rows 117 comma-separated numbers";

bool isSeparator(char c) {
  return c == ',' || TextScanner::isBlank(c);
}

// Counts the values on the first non-empty line (for format detection).
int firstRowValueCount(std::string_view text) {
  size_t i = 0;
  while (i < text.size() && (text[i] == '\n' || text[i] == '\r' || isSeparator(text[i]))) ++i;
  int count = 0;
  bool inValue = false;
  for (; i < text.size() && text[i] != '\n' && text[i] != '\r'; ++i) {
    bool sep = isSeparator(text[i]);
    if (!sep && !inValue) ++count;
    inValue = !sep;
  }
  return count;
}

// One parse: refuse binary or empty text, settle the format, then read row after row.
class ExpmapParser {
 public:
  ExpmapParser(std::string_view path, std::string_view text, std::optional<Format> format,
               const LoadOptions& options)
      : path_(path), text_(text), format_(format), options_(options), sc_(path, text) {}

  Result<Clip> parse() {
    MOCAST_TRY(refuseNonText());
    MOCAST_TRY(settleFormat());
    startClip();
    int rows = 0;
    for (;;) {
      MOCAST_ASSIGN_OR_RETURN(bool more, readRow());
      if (!more) break;
      if (rows == std::numeric_limits<int>::max())
        return sc_.error("more than 2147483647 rows", "split the clip into smaller files");
      ++rows;
    }
    clip_.frameCount = rows;
    finishClip(clip_, options_);
    if (!options_.units) describeUnits();
    return std::move(clip_);
  }

 private:
  Status refuseNonText() {
    if (const void* nul = text_.empty() ? nullptr : std::memchr(text_.data(), '\0', text_.size()))
      return makeError(std::string(path_), sc_.lineOf(static_cast<const char*>(nul)), 0,
                       "file contains binary data (a NUL byte)",
                       "exp-map clips are text files with one comma-separated frame per line");
    sc_.skipWhitespace();
    if (sc_.atEnd()) return makeError(std::string(path_), 1, 1, "file is empty", kHint);
    return okStatus();
  }

  // Without a format named, the first row's value count decides.
  Status settleFormat() {
    if (format_) return okStatus();
    int n = firstRowValueCount(text_);
    if (n == kH36mValues) {
      format_ = Format::H36m;
    } else if (n == kCmuValues) {
      format_ = Format::Cmu;
    } else {
      return sc_.error(
          "first row has " + std::to_string(n) + " values; cannot tell H3.6M (99) from CMU (117)",
          kHint);
    }
    return okStatus();
  }

  void startClip() {
    clip_.path = std::string(path_);
    clip_.format = *format_;
    clip_.skeleton = *format_ == Format::H36m ? h36mSkeleton() : cmuSkeleton();
    // H3.6M is 50 Hz; the CMU files state no rate and look like CMU's native 120 Hz (data README).
    clip_.fps = datasetFileHz(*format_);
    clip_.fpsEstimated = *format_ == Format::Cmu;
    clip_.frameTime = 1.0 / clip_.fps;
    clip_.datasetStep = kDatasetFrameStep;
    clip_.datasetFps = 25.0;
    channels_ = clip_.skeleton.channelCount;
    clip_.values.reserve(text_.size() / (size_t(channels_) * 8) * size_t(channels_) +
                         size_t(channels_));
  }

  // One row into clip_.values: true when read, false at the end (a cut-off last row is dropped
  // with a warning).
  Result<bool> readRow() {
    sc_.skipWhitespace();
    if (sc_.atEnd()) return false;
    const int rowLine = sc_.line();
    const size_t base = clip_.values.size();
    clip_.values.resize(base + size_t(channels_));
    int got = 0;
    for (; got < channels_; ++got) {
      MOCAST_ASSIGN_OR_RETURN(bool read, readValue(got, clip_.values[base + size_t(got)]));
      if (!read) break;
    }
    if (got < channels_) {
      clip_.values.resize(base);
      int col = sc_.col();
      sc_.skipWhitespace();
      if (!sc_.atEnd())
        return makeError(
            std::string(path_), rowLine, col,
            "row has " + std::to_string(got) + " values, expected " + std::to_string(channels_),
            kHint);
      clip_.warnings.push_back({rowLine, "dropped the partial last row (" + std::to_string(got) +
                                             " of " + std::to_string(channels_) + " values)"});
      return false;
    }
    sc_.skipBlanks();
    if (!sc_.atEol())
      return sc_.error("row has more than " + std::to_string(channels_) + " values", kHint);
    return true;
  }

  // The row's value number `index` (after its comma): false at the end of the line.
  Result<bool> readValue(int index, float& out) {
    sc_.skipBlanks();
    if (index > 0) {
      if (sc_.atEol()) return false;
      if (*sc_.pos() != ',') return sc_.error("expected ',' between values", kHint);
      sc_.advance(sc_.pos() + 1);
      sc_.skipBlanks();
    }
    if (sc_.atEol()) return false;
    const char* at = sc_.pos();
    double v;
    switch (sc_.number(v)) {
      case TextScanner::NumberStatus::Ok:
        break;
      case TextScanner::NumberStatus::NotANumber:
        return sc_.errorAt(at, "expected a number, found '" + shownToken() + "'", kHint);
      case TextScanner::NumberStatus::NotFinite:
        return sc_.errorAt(at, "value is not finite (NaN or infinity)",
                           "the file is corrupt; re-create it from the dataset");
      case TextScanner::NumberStatus::TooLarge:
        return sc_.errorAt(at, "value is outside the float range", "the file is corrupt");
    }
    // The root translation is scaled when read (CMU: x 70), and must stay a float then.
    if (index < 3 && !std::isfinite(float(v * clip_.skeleton.rootTranslationScale)))
      return sc_.errorAt(at,
                         "root position is outside the float range once scaled x" +
                             std::to_string(int(clip_.skeleton.rootTranslationScale)),
                         "the file is corrupt; re-create it from the dataset");
    out = static_cast<float>(v);
    return true;
  }

  // The offending token, cut at its comma and 30 characters, unprintables shown as '?'.
  std::string shownToken() {
    std::string_view bad = sc_.token();
    bad = bad.substr(0, std::min(bad.find(','), size_t(30)));
    std::string shown;
    for (char c : bad) shown += std::isprint(static_cast<unsigned char>(c)) ? c : '?';
    return shown;
  }

  void describeUnits() {
    clip_.units.units = clip_.units.detected = Units::Millimetre;
    clip_.units.unusualHeight = false;  // the dataset defines its unit
    clip_.units.reason =
        clip_.format == Format::H36m
            ? "the H3.6M skeleton is defined in mm"
            : "the CMU skeleton (offsets x 70) is read as mm, as LearnTrajDep does";
  }

  std::string_view path_, text_;
  std::optional<Format> format_;
  const LoadOptions& options_;
  TextScanner sc_;
  Clip clip_;
  int channels_ = 0;
};

}  // namespace

Result<Clip> parseExpmap(std::string_view path, std::string_view text, std::optional<Format> format,
                         const LoadOptions& options) {
  return ExpmapParser(path, text, format, options).parse();
}

Result<Clip> loadExpmap(const std::string& path, std::optional<Format> format,
                        const LoadOptions& options) {
  MOCAST_ASSIGN_OR_RETURN(auto text, readWholeFile(path));
  return parseExpmap(path, text, format, options);
}

}  // namespace mocast::motion
