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

}  // namespace

Result<Clip> parseExpmap(std::string_view path, std::string_view text, std::optional<Format> format,
                         const LoadOptions& options) {
  TextScanner sc(path, text);
  if (const void* nul = text.empty() ? nullptr : std::memchr(text.data(), '\0', text.size()))
    return makeError(std::string(path), sc.lineOf(static_cast<const char*>(nul)), 0,
                     "file contains binary data (a NUL byte)",
                     "exp-map clips are text files with one comma-separated frame per line");
  sc.skipWhitespace();
  if (sc.atEnd()) return makeError(std::string(path), 1, 1, "file is empty", kHint);

  if (!format) {
    int n = firstRowValueCount(text);
    if (n == kH36mValues)
      format = Format::H36m;
    else if (n == kCmuValues)
      format = Format::Cmu;
    else
      return sc.error(
          "first row has " + std::to_string(n) + " values; cannot tell H3.6M (99) from CMU (117)",
          kHint);
  }
  Clip clip;
  clip.path = std::string(path);
  clip.format = *format;
  clip.skeleton = *format == Format::H36m ? h36mSkeleton() : cmuSkeleton();
  // H3.6M is 50 Hz; the CMU files state no rate and look like CMU's native 120 Hz (data README).
  clip.fps = datasetFileHz(*format);
  clip.fpsEstimated = *format == Format::Cmu;
  clip.frameTime = 1.0 / clip.fps;
  clip.datasetStep = 2;
  clip.datasetFps = 25.0;
  const int channels = clip.skeleton.channelCount;
  clip.values.reserve(text.size() / (channels * 8) * channels + channels);

  int rows = 0;
  for (;;) {
    sc.skipWhitespace();
    if (sc.atEnd()) break;
    int rowLine = sc.line();
    size_t base = clip.values.size();
    clip.values.resize(base + channels);
    float* out = clip.values.data() + base;
    int got = 0;
    for (; got < channels; ++got) {
      sc.skipBlanks();
      if (got > 0) {
        if (sc.atEol()) break;
        if (*sc.pos() != ',') return sc.error("expected ',' between values", kHint);
        sc.advance(sc.pos() + 1);
        sc.skipBlanks();
      }
      if (sc.atEol()) break;
      const char* at = sc.pos();
      double v;
      switch (sc.number(v)) {
        case TextScanner::NumberStatus::Ok:
          break;
        case TextScanner::NumberStatus::NotANumber: {
          std::string_view bad = sc.token();
          bad = bad.substr(0, std::min(bad.find(','), size_t(30)));
          std::string shown;
          for (char c : bad) shown += std::isprint(static_cast<unsigned char>(c)) ? c : '?';
          return sc.errorAt(at, "expected a number, found '" + shown + "'", kHint);
        }
        case TextScanner::NumberStatus::NotFinite:
          return sc.errorAt(at, "value is not finite (NaN or infinity)",
                            "the file is corrupt; re-create it from the dataset");
        case TextScanner::NumberStatus::TooLarge:
          return sc.errorAt(at, "value is outside the float range", "the file is corrupt");
      }
      // The root translation is scaled when read (CMU: x 70), and must stay a float then.
      if (got < 3 && !std::isfinite(float(v * clip.skeleton.rootTranslationScale)))
        return sc.errorAt(at,
                          "root position is outside the float range once scaled x" +
                              std::to_string(int(clip.skeleton.rootTranslationScale)),
                          "the file is corrupt; re-create it from the dataset");
      out[got] = static_cast<float>(v);
    }
    if (got < channels) {
      clip.values.resize(base);
      int col = sc.col();
      sc.skipWhitespace();
      if (sc.atEnd()) {
        clip.warnings.push_back({rowLine, "dropped the partial last row (" + std::to_string(got) +
                                              " of " + std::to_string(channels) + " values)"});
        break;
      }
      return makeError(
          std::string(path), rowLine, col,
          "row has " + std::to_string(got) + " values, expected " + std::to_string(channels),
          kHint);
    }
    sc.skipBlanks();
    if (!sc.atEol())
      return sc.error("row has more than " + std::to_string(channels) + " values", kHint);
    if (rows == std::numeric_limits<int>::max())
      return sc.error("more than 2147483647 rows", "split the clip into smaller files");
    ++rows;
  }
  clip.frameCount = rows;
  finishClip(clip, options);
  if (!options.units) {
    clip.units.units = clip.units.detected = Units::Millimetre;
    clip.units.unusualHeight = false;  // the dataset defines its unit
    clip.units.reason = clip.format == Format::H36m
                            ? "the H3.6M skeleton is defined in mm"
                            : "the CMU skeleton (offsets x 70) is read as mm, as LearnTrajDep does";
  }
  return clip;
}

Result<Clip> loadExpmap(const std::string& path, std::optional<Format> format,
                        const LoadOptions& options) {
  MOCAST_ASSIGN_OR_RETURN(auto text, readWholeFile(path));
  return parseExpmap(path, text, format, options);
}

}  // namespace mocast::motion
