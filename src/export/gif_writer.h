// Animated GIF output with giflib: one global palette that holds the reserved colours (legend,
// heat ramp, background) exactly and fills the rest by median cut of the frames' other colours;
// no dithering unless asked (Floyd–Steinberg); centisecond delays with the rounding carried;
// NETSCAPE2.0 loop forever.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "base/file_io.h"
#include "base/result.h"
#include "render/image.h"

namespace mocast::app {

using Rgb = std::array<std::uint8_t, 3>;

// Delays in centiseconds for `frames` frames shown at `fps`: delay_k = floor(100 (k+1) / fps) -
// floor(100 k / fps), so the total never drifts (25 fps → 4 4 4…, 30 fps → 3 3 4 3 3 4…).
std::vector<int> gifDelays(int frames, double fps);

// At most 255 colours (index 255 is kept for "unchanged" pixels): `reserved` first, exactly
// (duplicates dropped), then median-cut boxes of the other colours of `samples`.
std::vector<Rgb> buildGifPalette(const std::vector<const render::Image*>& samples,
                                 const std::vector<Rgb>& reserved);

// Writes frames one at a time into a temporary file; finish() renames it into place. Destroying
// an unfinished writer (an error, a cancel) removes the temporary file. With `dither`, each
// frame's quantisation error is diffused Floyd–Steinberg style; flat areas in a palette colour
// (background, legend) carry no error and stay exact.
class GifWriter {
 public:
  GifWriter(std::string path, int width, int height, std::vector<Rgb> palette, bool dither = false);
  ~GifWriter();
  GifWriter(const GifWriter&) = delete;
  GifWriter& operator=(const GifWriter&) = delete;

  Status add(const render::Image& frame, int delayCs);
  Status finish();

 private:
  Status open();
  int nearest(std::uint32_t rgb);
  void ditherIndices(const render::Image& frame);

  std::string path_, tmp_;
  int width_, height_;
  std::vector<Rgb> palette_;
  void* gif_ = nullptr;                // GifFileType*
  std::vector<std::uint16_t> lookup_;  // 24-bit colour → palette index, 0xffff = not yet known
  std::vector<std::uint8_t> previous_, indices_;  // the canvas so far, and this frame's indices
  int frames_ = 0;
  bool dither_ = false;
};

}  // namespace mocast::app
