// What each fuzz target does with one input, shared by the libFuzzer binaries and by the ctest
// that replays tests/fuzz/regressions/<target>/*: read the bytes, and when the reader accepts
// them, push the clip through FK, the Euler conversion and the writer, and check that what was
// written reads back the same. A reader may refuse any input; it may not crash, hang or lie.
#pragma once

#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "model/state_dict.h"
#include "motion/bvh_reader.h"
#include "motion/bvh_writer.h"
#include "motion/expmap_reader.h"
#include "motion/fk.h"

namespace mocast::fuzz {

// A broken promise between reader and writer: report it as a crash.
inline void require(bool ok, const char* what) {
  if (!ok) {
    std::fprintf(stderr, "fuzz check failed: %s\n", what);
    std::abort();
  }
}

// FK on a handful of frames under every option (bounded: frames × joints can be large).
inline void exerciseFk(const motion::Clip& clip) {
  for (int variant = 0; variant < 4; ++variant) {
    motion::FkOptions o;
    o.zeroRoot = variant & 1;
    o.datasetRate = variant & 2;
    o.yUp = variant == 3;
    o.nonRootPositions =
        variant & 1 ? motion::NonRootPositions::Add : motion::NonRootPositions::Replace;
    o.frames = {0, 4, variant + 1};
    motion::Positions p = motion::forwardKinematics(clip, o);
    require(p.xyz.size() == size_t(p.frames) * p.joints * 3, "positions have their shape");
  }
}

// formatBvh → parseBvh gives back the same skeleton and values.
inline void requireBvhRoundTrip(const motion::Clip& clip) {
  auto text = motion::formatBvh(clip);
  require(text.ok(), "an Euler clip can be written");
  auto back = motion::parseBvh("rewritten.bvh", *text);
  if (!back.ok()) std::fprintf(stderr, "%s\n", back.error().format().c_str());
  require(back.ok(), "what formatBvh writes, parseBvh reads");
  const motion::Skeleton &a = clip.skeleton, &b = back->skeleton;
  require(a.jointCount() == b.jointCount() && a.channelCount == b.channelCount,
          "the skeleton survives a round trip");
  for (int j = 0; j < a.jointCount(); ++j) {
    require(a.joints[j].name == b.joints[j].name || a.joints[j].endSite, "joint names survive");
    require(a.joints[j].parent == b.joints[j].parent, "parents survive");
    require(a.joints[j].channels == b.joints[j].channels, "channel orders survive");
  }
  require(back->frameCount == clip.frameCount, "the frame count survives");
  // Exactly, except that values below float's normal range are written and read as 0.
  auto flushed = [](float v) { return std::fabs(v) < FLT_MIN ? 0.0f : v; };
  for (int f = 0; f < clip.frameCount; ++f)
    for (int j = 0; j < a.jointCount(); ++j)
      for (size_t k = 0; k < a.joints[j].channels.size(); ++k)
        require(flushed(clip.row(f)[a.joints[j].firstChannel + int(k)]) ==
                    back->row(f)[b.joints[j].firstChannel + int(k)],
                "channel values survive exactly");
}

inline int fuzzBvh(const std::uint8_t* data, std::size_t size) {
  std::string_view text(reinterpret_cast<const char*>(data), size);
  auto clip = motion::parseBvh("fuzz.bvh", text);
  if (!clip.ok()) {
    require(!clip.error().what.empty() && !clip.error().hint.empty(),
            "errors have text and a hint");
    return 0;
  }
  exerciseFk(*clip);
  requireBvhRoundTrip(*clip);
  motion::Clip euler = motion::toEulerClip(*clip);
  exerciseFk(euler);
  require(motion::formatBvh(euler).ok(), "toEulerClip gives a writable clip");
  return 0;
}

inline int fuzzExpmap(const std::uint8_t* data, std::size_t size) {
  std::string_view text(reinterpret_cast<const char*>(data), size);
  auto clip = motion::parseExpmap("fuzz.txt", text);
  if (!clip.ok()) {
    require(!clip.error().what.empty() && !clip.error().hint.empty(),
            "errors have text and a hint");
    return 0;
  }
  require(clip->values.size() == size_t(clip->frameCount) * clip->skeleton.channelCount,
          "one row of values per frame");
  exerciseFk(*clip);
  requireBvhRoundTrip(motion::toEulerClip(*clip));
  return 0;
}

inline int fuzzStateDict(const std::uint8_t* data, std::size_t size) {
  std::string_view bytes(reinterpret_cast<const char*>(data), size);
  (void)model::sniffCheckpointFile(bytes);
  auto dict = model::readStateDictBytes(bytes, "fuzz.pt");
  if (!dict.ok()) {
    require(!dict.error().what.empty(), "errors have text");
    return 0;
  }
  for (const model::TensorData& t : dict->tensors) {
    require(t.numel() >= 0 && size_t(t.numel()) == t.values.size(), "a tensor holds numel values");
    require(dict->find(t.name) != nullptr, "every tensor can be found by name");
  }
  return 0;
}

struct Target {
  const char* name;  // the folder under tests/fuzz/regressions/ and the fuzz_<name> binary
  int (*run)(const std::uint8_t*, std::size_t);
};
inline constexpr Target kTargets[] = {
    {"bvh", fuzzBvh}, {"expmap", fuzzExpmap}, {"state_dict", fuzzStateDict}};

}  // namespace mocast::fuzz
