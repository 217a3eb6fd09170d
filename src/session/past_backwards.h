// The clip's past played backwards (docs/viewer.md §3.10): its frames, last first, read as a clip
// of their own, so that every window of it lies in the past. A gesture's past mostly holds motion
// starting from rest; played backwards, it holds motion coming to rest, as the gesture's end does.
// The picker fits its blend on both pasts, and judges its average on both where the figure stands.
#pragma once

#include "motion/clip.h"
#include "session/clip_benchmark.h"

namespace mocast::app {

// `past` (the windows ending before past.endFrame, a session frame) played backwards.
ClipBenchmarkOptions playedBackwards(const ClipBenchmarkOptions& past, const motion::Clip& clip);

// Whether the figure stays in place over the clip's first `frames` session frames: its centre (the
// mean of its joints) stays within kInPlaceTravel of its height in the first frame of where it
// stood, over the ground (a fraction, so that the clip's units do not matter). Played backwards, a
// gesture in place is a gesture still; walking backwards is no motion the models know.
inline constexpr double kInPlaceTravel = 0.125;
bool staysInPlace(const motion::Clip& clip, int frames);

// `forward`'s rows with `backward`'s windows added, row by row (the same models in the same order):
// each error becomes the mean over the windows of both. A row either could not score keeps its own.
ClipScore withWindowsOf(ClipScore forward, const ClipScore& backward);

}  // namespace mocast::app
