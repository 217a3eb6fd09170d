// BVH reader (see bvh_reader.h). The HIERARCHY is read keyword by keyword with an explicit stack,
// so deep nesting cannot overflow the call stack; the MOTION rows go through a tight from_chars
// loop that checks each row's value count against the declared channels.
#include "motion/bvh_reader.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>

#include <sys/mman.h>

#include "base/file_io.h"
#include "motion/clip_finish.h"
#include "motion/text_scanner.h"

namespace mocast::motion {

namespace {

constexpr int kMaxDepth = 1000;
constexpr int kMaxJoints = 100000;

bool iequals(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(a[i])) !=
        std::tolower(static_cast<unsigned char>(b[i])))
      return false;
  return true;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (TextScanner::isBlank(s.front()))) s.remove_prefix(1);
  while (!s.empty() && (TextScanner::isBlank(s.back()))) s.remove_suffix(1);
  return s;
}

// The six BVH channel keywords, in any case (docs/viewer.md §2.8).
bool parseChannelName(std::string_view s, Channel& out) {
  for (Channel c : kChannelNames.values())
    if (c <= Channel::Zrotation && iequals(s, channelName(c))) return out = c, true;
  return false;
}

std::string quoted(std::string_view s) {
  std::string out = "'";
  for (char c : s.substr(0, 40)) out += std::isprint(static_cast<unsigned char>(c)) ? c : '?';
  if (s.size() > 40) out += "...";
  return out + "'";
}

// A long clip's values are tens of MB of fresh memory, and first touching each 4 KB page costs a
// kernel fault that, on a VM, costs about as much as parsing the numbers on it. Transparent huge
// pages make those faults 512x fewer. Only a hint: where THP is off it changes nothing.
void adviseHugePages(void* data, size_t bytes) {
  constexpr uintptr_t kHuge = uintptr_t(2) << 20;
  uintptr_t first = (reinterpret_cast<uintptr_t>(data) + kHuge - 1) & ~(kHuge - 1);
  uintptr_t last = (reinterpret_cast<uintptr_t>(data) + bytes) & ~(kHuge - 1);
  if (last > first) ::madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
}

const char* kBvhHint = "a BVH file starts with HIERARCHY, then ROOT/JOINT blocks, then MOTION";

class BvhParser {
 public:
  BvhParser(std::string_view path, std::string_view text, const LoadOptions& options)
      : sc_(path, text), text_(text), options_(options) {}

  Result<Clip> run() {
    clip_.path = std::string(sc_.path());
    clip_.format = Format::Bvh;
    if (const void* nul = text_.empty() ? nullptr : std::memchr(text_.data(), '\0', text_.size())) {
      const char* at = static_cast<const char*>(nul);
      return makeError(sc_.path(), sc_.lineOf(at), 0, "file contains binary data (a NUL byte)",
                       "this is not a text BVH file; re-export it as BVH text");
    }
    if (text_.size() >= 3 && std::memcmp(text_.data(), "\xEF\xBB\xBF", 3) == 0)
      sc_.advance(text_.data() + 3);  // UTF-8 byte-order mark
    MOCAST_TRY(parseHierarchy());
    MOCAST_TRY(parseMotionHeader());
    MOCAST_TRY(parseRows());
    finishClip(clip_, options_);
    return std::move(clip_);
  }

 private:
  // `tok`, the token just read, is KEYWORD, "KEYWORD:" or "KEYWORD:value", in any case. Leaves the
  // cursor after the colon, if there is one.
  bool keywordWithColon(std::string_view tok, std::string_view keyword) {
    if (tok.size() < keyword.size() || !iequals(tok.substr(0, keyword.size()), keyword))
      return false;
    if (tok.size() == keyword.size()) {  // the colon may stand apart: "Frames : 10"
      sc_.skipBlanks();
      if (!sc_.atEol() && *sc_.pos() == ':') sc_.advance(sc_.pos() + 1);
      return true;
    }
    if (tok[keyword.size()] != ':') return false;
    sc_.advance(tok.data() + keyword.size() + 1);
    return true;
  }

  void warn(std::string what) { clip_.warnings.push_back({sc_.line(), std::move(what)}); }

  void warnTrailing(std::string_view keyword) {
    std::string_view rest = trim(sc_.restOfLine());
    if (!rest.empty()) warn("ignored " + quoted(rest) + " after " + std::string(keyword));
  }

  Status expectNumbers(double* out, int n, std::string_view what) {
    for (int i = 0; i < n; ++i) {
      sc_.skipBlanks();
      if (sc_.atEol())
        return sc_.error(std::string(what) + " needs " + std::to_string(n) + " numbers, found " +
                             std::to_string(i),
                         "write " + std::string(what) + " followed by x y z");
      MOCAST_TRY(number(out[i], what));
    }
    return okStatus();
  }

  Status number(double& out, std::string_view what) {
    const char* at = sc_.pos();
    switch (sc_.number(out)) {
      case TextScanner::NumberStatus::Ok:
        break;
      case TextScanner::NumberStatus::NotANumber: {
        std::string_view bad = sc_.token();
        return sc_.errorAt(at,
                           "expected a number in " + std::string(what) + ", found " + quoted(bad),
                           "values are decimal numbers such as -12.5 or 1.2e-06");
      }
      case TextScanner::NumberStatus::NotFinite:
        return sc_.errorAt(at, "value in " + std::string(what) + " is not finite (NaN or infinity)",
                           "replace NaN/inf values in the exporter that wrote this file");
      case TextScanner::NumberStatus::TooLarge:
        return sc_.errorAt(at, "value in " + std::string(what) + " is outside the float range",
                           "values must be below 3.4e38 in magnitude");
    }
    if (!sc_.atEol() && !TextScanner::isBlank(*sc_.pos())) {
      return sc_.error("unexpected character " + quoted(std::string_view(sc_.pos(), 1)) +
                           " after a number in " + std::string(what),
                       "separate values with spaces or tabs");
    }
    return okStatus();
  }

  // What parseHierarchy knows between keywords.
  struct Hierarchy {
    std::vector<int> stack;  // open joints
    int pending = -1;        // declared joint waiting for its '{'
    std::vector<bool> hasOffset, hasChannels;
    bool sawRoot = false;
  };

  Status parseHierarchy() {
    sc_.skipWhitespace();
    if (sc_.atEnd()) return makeError(sc_.path(), 1, 1, "file is empty", kBvhHint);
    const char* at = sc_.pos();
    std::string_view kw = sc_.token();
    if (!iequals(kw, "HIERARCHY"))
      return sc_.errorAt(at, "expected HIERARCHY, found " + quoted(kw), kBvhHint);
    warnTrailing("HIERARCHY");
    Hierarchy h;
    for (bool motion = false; !motion;) {
      sc_.skipWhitespace();
      if (sc_.atEnd()) {
        return sc_.error("file ends inside the HIERARCHY section",
                         "the file is truncated: it needs closing braces and a MOTION section");
      }
      at = sc_.pos();
      std::string_view tok = sc_.token();
      if (h.pending >= 0 && tok != "{")
        return sc_.errorAt(
            at,
            "expected '{' after joint " + quoted(joint(h.pending).name) + ", found " + quoted(tok),
            "every ROOT, JOINT and End Site is followed by a { ... } block");
      MOCAST_TRY(hierarchyKeyword(at, tok, h, motion));
    }
    layoutChannels();
    return okStatus();
  }

  // One keyword of the HIERARCHY section; `motion` is set at MOTION, which ends it.
  Status hierarchyKeyword(const char* at, std::string_view tok, Hierarchy& h, bool& motion) {
    if (iequals(tok, "ROOT") || iequals(tok, "JOINT"))
      return parseJoint(at, iequals(tok, "ROOT"), h);
    if (iequals(tok, "End")) return parseEndSite(at, h);
    if (tok == "{") {
      if (h.pending < 0)
        return sc_.errorAt(at, "'{' without a joint",
                           "a { block must follow ROOT, JOINT or End Site");
      h.stack.push_back(h.pending);
      h.pending = -1;
      return okStatus();
    }
    if (tok == "}") return closeJoint(at, h);
    if (iequals(tok, "OFFSET")) return parseOffset(at, h);
    if (iequals(tok, "CHANNELS")) return parseChannels(at, h.stack, h.hasChannels);
    if (iequals(tok, "MOTION")) {
      if (!h.stack.empty())
        return sc_.errorAt(
            at, "MOTION before joint " + quoted(joint(h.stack.back()).name) + " is closed",
            "a '}' is missing above this line");
      if (!h.sawRoot) return sc_.errorAt(at, "MOTION before any ROOT", kBvhHint);
      warnTrailing("MOTION");
      motion = true;
      return okStatus();
    }
    return sc_.errorAt(at, "unknown keyword " + quoted(tok),
                       "expected ROOT, JOINT, End Site, OFFSET, CHANNELS, '{', '}' or MOTION");
  }

  // A declared joint, open at once when its '{' is on the same line.
  void declareJoint(Hierarchy& h, int joint, bool braceOnLine) {
    h.pending = joint;
    h.hasOffset.push_back(false);
    h.hasChannels.push_back(false);
    if (braceOnLine) h.stack.push_back(h.pending), h.pending = -1;
  }

  Status parseJoint(const char* at, bool isRoot, Hierarchy& h) {
    if (isRoot && !h.stack.empty())
      return sc_.errorAt(at, "ROOT inside another joint",
                         "close the previous ROOT with '}' first, or use JOINT");
    if (!isRoot && h.stack.empty())
      return sc_.errorAt(
          at, h.sawRoot ? "JOINT after the ROOT block was closed" : "JOINT before any ROOT",
          "a JOINT must be inside a ROOT's { } block; check the braces");
    if (!h.stack.empty() && joint(h.stack.back()).endSite)
      return sc_.errorAt(at, "joint inside an End Site", "End Site blocks hold only an OFFSET");
    if (int(h.stack.size()) >= kMaxDepth)
      return sc_.errorAt(at, "joints nest more than " + std::to_string(kMaxDepth) + " deep",
                         "a real skeleton nests a few dozen joints; this file is malformed");
    if (clip_.skeleton.jointCount() >= kMaxJoints)
      return sc_.errorAt(at, "more than " + std::to_string(kMaxJoints) + " joints",
                         "this file is malformed or not a character skeleton");
    std::string_view name = trim(sc_.restOfLine());
    bool braceOnLine = false;
    if (!name.empty() && name.back() == '{') {
      name.remove_suffix(1);
      name = trim(name);
      braceOnLine = true;
    }
    if (name.empty())
      return sc_.errorAt(at, std::string(isRoot ? "ROOT" : "JOINT") + " has no name",
                         "write the joint's name after the keyword");
    h.sawRoot = h.sawRoot || isRoot;
    declareJoint(h,
                 clip_.skeleton.addJoint(std::string(name), h.stack.empty() ? -1 : h.stack.back(),
                                         glm::dvec3(0.0), {}),
                 braceOnLine);
    return okStatus();
  }

  Status parseEndSite(const char* at, Hierarchy& h) {
    sc_.skipBlanks();
    const char* siteAt = sc_.pos();
    std::string_view site = sc_.token();
    if (!iequals(site, "Site"))
      return sc_.errorAt(siteAt, "expected 'Site' after 'End', found " + quoted(site),
                         "End Site blocks are written 'End Site'");
    if (h.stack.empty())
      return sc_.errorAt(at, "End Site outside any joint", "check the braces above this line");
    if (joint(h.stack.back()).endSite)
      return sc_.errorAt(at, "End Site inside an End Site", "check the braces above this line");
    std::string_view rest = trim(sc_.restOfLine());
    bool braceOnLine = !rest.empty() && rest.back() == '{';
    if (braceOnLine) rest = trim(rest.substr(0, rest.size() - 1));
    if (!rest.empty()) warn("ignored " + quoted(rest) + " after End Site");
    declareJoint(h,
                 clip_.skeleton.addJoint(joint(h.stack.back()).name + "_End", h.stack.back(),
                                         glm::dvec3(0.0), {}, true),
                 braceOnLine);
    return okStatus();
  }

  Status closeJoint(const char* at, Hierarchy& h) {
    if (h.stack.empty())
      return sc_.errorAt(at, "unmatched '}'", "remove it, or add the joint it was meant to close");
    int j = h.stack.back();
    if (!h.hasOffset[j])
      return sc_.errorAt(at, "joint " + quoted(joint(j).name) + " has no OFFSET",
                         "every joint and End Site needs an OFFSET x y z line");
    h.stack.pop_back();
    return okStatus();
  }

  Status parseOffset(const char* at, Hierarchy& h) {
    if (h.stack.empty())
      return sc_.errorAt(at, "OFFSET outside any joint", "OFFSET belongs inside a joint's { }");
    int j = h.stack.back();
    if (h.hasOffset[j])
      return sc_.errorAt(at, "second OFFSET for joint " + quoted(joint(j).name),
                         "a joint has exactly one OFFSET");
    double v[3];
    MOCAST_TRY(expectNumbers(v, 3, "OFFSET"));
    sc_.skipBlanks();
    if (!sc_.atEol()) return sc_.error("OFFSET has more than 3 values", "write OFFSET x y z");
    joint(j).offset = glm::dvec3(v[0], v[1], v[2]);
    h.hasOffset[j] = true;
    return okStatus();
  }

  Status parseChannels(const char* at, const std::vector<int>& stack,
                       std::vector<bool>& hasChannels) {
    if (stack.empty())
      return sc_.errorAt(at, "CHANNELS outside any joint", "CHANNELS belongs inside a joint's { }");
    int j = stack.back();
    if (joint(j).endSite)
      return sc_.errorAt(at, "CHANNELS inside an End Site", "End Sites have no channels");
    if (hasChannels[j])
      return sc_.errorAt(at, "second CHANNELS line for joint " + quoted(joint(j).name),
                         "a joint has one CHANNELS line");
    sc_.skipBlanks();
    const char* countAt = sc_.pos();
    double count = 0;
    if (sc_.number(count) != TextScanner::NumberStatus::Ok || count != std::floor(count) ||
        !(sc_.atEol() || TextScanner::isBlank(*sc_.pos())))
      return sc_.errorAt(countAt, "CHANNELS needs a whole channel count",
                         "write CHANNELS 3 Zrotation Xrotation Yrotation");
    if (count < 0 || count > 6)
      return sc_.errorAt(countAt,
                         "CHANNELS count " + std::string(countAt, sc_.pos()) + " is not 0 to 6",
                         "a joint has up to 3 position and 3 rotation channels");
    std::vector<Channel> channels;
    for (int i = 0; i < int(count); ++i) {
      sc_.skipBlanks();
      const char* nameAt = sc_.pos();
      std::string_view name = sc_.token();
      if (name.empty())
        return sc_.errorAt(nameAt,
                           "CHANNELS lists " + std::to_string(i) + " names but declares " +
                               std::to_string(int(count)),
                           "make the count match the channel names");
      Channel c;
      if (!parseChannelName(name, c))
        return sc_.errorAt(
            nameAt, "unknown channel " + quoted(name),
            "channels are Xposition Yposition Zposition Xrotation Yrotation Zrotation");
      if (std::find(channels.begin(), channels.end(), c) != channels.end())
        return sc_.errorAt(nameAt, "channel " + quoted(name) + " appears twice",
                           "each channel may appear once per joint");
      channels.push_back(c);
    }
    sc_.skipBlanks();
    if (!sc_.atEol())
      return sc_.error("CHANNELS declares " + std::to_string(int(count)) + " but lists more names",
                       "make the count match the channel names");
    joint(j).channels = std::move(channels);
    joint(j).firstChannel = declaredChannels_;  // columns follow the order of CHANNELS lines
    declaredChannels_ += int(count);
    hasChannels[j] = true;
    return okStatus();
  }

  void layoutChannels() {
    Skeleton& s = clip_.skeleton;
    s.channelCount = declaredChannels_;
    bool nonRootPosition = false;
    for (const Joint& j : s.joints)
      if (j.parent >= 0)
        for (Channel c : j.channels) nonRootPosition = nonRootPosition || isPosition(c);
    if (nonRootPosition)
      warn(std::string("non-root joints have position channels; they ") +
           (options_.nonRootPositions == NonRootPositions::Replace ? "replace" : "add to") +
           " the OFFSET values");
  }

  Status parseMotionHeader() {
    sc_.skipWhitespace();
    const char* at = sc_.pos();
    std::string_view tok = sc_.token();
    if (tok.empty())
      return sc_.errorAt(at, "file ends after MOTION",
                         "the MOTION section needs Frames: and Frame Time:");
    if (!keywordWithColon(tok, "Frames"))
      return sc_.errorAt(at, "expected 'Frames:' after MOTION, found " + quoted(tok),
                         "write 'Frames: N' on the line after MOTION");
    sc_.skipBlanks();
    const char* numAt = sc_.pos();
    double frames = 0;
    if (sc_.number(frames) != TextScanner::NumberStatus::Ok || frames < 0 ||
        frames != std::floor(frames))
      return sc_.errorAt(numAt, "Frames: needs a whole number of frames",
                         "write 'Frames: N' with N the number of motion rows");
    if (frames > double(std::numeric_limits<int>::max()))
      return sc_.errorAt(numAt, "Frames: claims more than 2147483647 frames",
                         "write 'Frames: N' with N the number of motion rows");
    claimedFrames_ = frames;
    warnTrailing("Frames:");

    sc_.skipWhitespace();
    at = sc_.pos();
    std::string_view frame = sc_.token();
    std::string_view time = sc_.token();
    if (!iequals(frame, "Frame") || !keywordWithColon(time, "Time"))
      return sc_.errorAt(at, "expected 'Frame Time:' after Frames:, found " + quoted(frame),
                         "write 'Frame Time: 0.0333333' (seconds per frame)");
    sc_.skipBlanks();
    double dt = 0;
    MOCAST_TRY(number(dt, "Frame Time"));
    warnTrailing("Frame Time:");
    if (!(dt > 0)) {
      warn("Frame Time is " + std::to_string(dt) + "; using 1/60 s");
      dt = 1.0 / 60.0;
    }
    clip_.frameTime = dt;
    clip_.fps = snapFrameRate(1.0 / dt);
    clip_.datasetFps = clip_.fps;
    return okStatus();
  }

  Status parseRows() {
    const int channels = clip_.skeleton.channelCount;
    std::vector<float>& values = clip_.values;
    if (channels == 0) return parseEmptyRows();
    reserveRows(channels);
    int rows = 0;
    for (;;) {
      sc_.skipWhitespace();
      if (sc_.atEnd()) break;
      const int rowLine = sc_.line();
      const size_t base = values.size();
      values.resize(base + channels);
      int got = 0;
      MOCAST_TRY(readRow(values.data() + base, channels, got));
      if (got < channels) {
        values.resize(base);
        MOCAST_ASSIGN_OR_RETURN(bool lastRow, shortRow(rowLine, got, channels));
        if (lastRow) break;
      }
      sc_.skipBlanks();
      if (!sc_.atEol())
        return sc_.error("motion row has more than " + std::to_string(channels) + " values",
                         "every row needs exactly one value per declared channel");
      if (rows == std::numeric_limits<int>::max())
        return sc_.error("more than 2147483647 motion rows", "split the clip into smaller files");
      ++rows;
    }
    clip_.frameCount = rows;
    if (double(rows) != claimedFrames_)
      clip_.warnings.push_back({0, "Frames: says " + std::to_string(int64_t(claimedFrames_)) +
                                       " but the file has " + std::to_string(rows) + " rows"});
    return okStatus();
  }

  // Trust the Frames: claim only as far as the bytes left could hold it (a "2 GB" claim must not
  // allocate 2 GB).
  void reserveRows(int channels) {
    std::vector<float>& values = clip_.values;
    double remaining = double(text_.size() - size_t(sc_.pos() - text_.data()));
    double plausible = std::min(claimedFrames_, remaining / (2.0 * channels) + 1);
    values.reserve(size_t(plausible) * channels);
    adviseHugePages(values.data(), values.capacity() * sizeof(float));
  }

  // Up to `channels` values of the row into `out`; `got` says how many were there before the line
  // ended. A file that ends inside a number ("0.5e") is a truncated last row: its line is skipped.
  Status readRow(float* out, int channels, int& got) {
    for (; got < channels; ++got) {
      sc_.skipBlanks();
      if (sc_.atEol()) return okStatus();
      double v;
      if (sc_.plainDecimal(v)) {
        out[got] = static_cast<float>(v);
        continue;
      }
      const char* valueAt = sc_.pos();
      Status parsed = number(v, "the motion row");
      if (!parsed.ok()) {
        if (!isCutOffNumberAtEnd(valueAt)) return parsed.error();
        sc_.skipToEol();
        return okStatus();
      }
      out[got] = static_cast<float>(v);
    }
    return okStatus();
  }

  // A row of `got` < `channels` values: the cut-off last row of the file is dropped with a warning
  // (true: stop reading), any other is an error.
  Result<bool> shortRow(int rowLine, int got, int channels) {
    const int eolCol = sc_.col();
    sc_.skipWhitespace();
    if (sc_.atEnd()) {
      clip_.warnings.push_back({rowLine, "dropped the partial last row (" + std::to_string(got) +
                                             " of " + std::to_string(channels) + " values)"});
      return true;
    }
    return makeError(
        sc_.path(), rowLine, eolCol,
        "motion row has " + std::to_string(got) + " values, expected " + std::to_string(channels),
        "every row needs one value per declared channel; rows may not wrap");
  }

  // Without channels every row is an empty line: count the lines after the Frame Time line (so
  // that a claim cannot make more frames than the file holds) and refuse values on them.
  Status parseEmptyRows() {
    int rows = -1;  // the first line end closes the Frame Time line
    for (;;) {
      sc_.skipBlanks();
      if (!sc_.atEol())
        return sc_.error("motion row has a value, but no joint declares channels",
                         "remove the values, or declare the joints' CHANNELS");
      if (!sc_.skipNewline()) break;
      if (rows == std::numeric_limits<int>::max())
        return sc_.error("more than 2147483647 motion rows", "split the clip into smaller files");
      ++rows;
    }
    clip_.frameCount = std::max(rows, 0);
    if (double(clip_.frameCount) != claimedFrames_)
      clip_.warnings.push_back({0, "Frames: says " + std::to_string(int64_t(claimedFrames_)) +
                                       " but the file has " + std::to_string(clip_.frameCount) +
                                       " rows"});
    return okStatus();
  }

  // True when the token at `at` is the last thing in the file and only the start of a number
  // ("-", "1e", "2.5e-"), as when a file is cut off in the middle of a value.
  bool isCutOffNumberAtEnd(const char* at) const {
    const char* end = text_.data() + text_.size();
    const char* e = at;
    while (e < end && std::strchr("0123456789+-.eE", *e) && *e != '\0') ++e;
    for (const char* c = e; c < end; ++c)
      if (!std::isspace(static_cast<unsigned char>(*c))) return false;
    if (e == at) return false;
    const char* digits = *at == '+' ? at + 1 : at;
    if (digits == e) return true;
    double v;
    auto [q, ec] = std::from_chars(digits, e, v);
    return q != e && ec != std::errc::result_out_of_range;
  }

  Joint& joint(int i) { return clip_.skeleton.joints[i]; }

  TextScanner sc_;
  std::string_view text_;
  const LoadOptions& options_;
  Clip clip_;
  int declaredChannels_ = 0;
  double claimedFrames_ = 0;
};

}  // namespace

double snapFrameRate(double fps) {
  static constexpr double kCommon[] = {23.976, 24, 25,  29.97,  30,  50,
                                       59.94,  60, 100, 119.88, 120, 240};
  // The nearest within 0.1%: 0.041667 s (24 fps written with 6 decimals) is 23.9998 fps, which
  // is within 0.1% of 23.976 too.
  double best = fps, gap = 1e300;
  for (double c : kCommon)
    if (std::fabs(fps - c) <= c * 1e-3 && std::fabs(fps - c) < gap)
      best = c, gap = std::fabs(fps - c);
  return best;
}

Result<Clip> parseBvh(std::string_view path, std::string_view text, const LoadOptions& options) {
  return BvhParser(path, text, options).run();
}

Result<Clip> loadBvh(const std::string& path, const LoadOptions& options) {
  MOCAST_ASSIGN_OR_RETURN(auto text, readWholeFile(path));
  return parseBvh(path, text, options);
}

}  // namespace mocast::motion
