// RGBA8 images: what the renderer reads back, what PNG files hold, and the tolerant comparison
// the golden-image tests use (the share of pixels whose channels differ by more than a threshold).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "base/result.h"

namespace mocast::render {

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  // top row first

  std::uint8_t* pixel(int x, int y) { return rgba.data() + (size_t(y) * width + x) * 4; }
  const std::uint8_t* pixel(int x, int y) const {
    return rgba.data() + (size_t(y) * width + x) * 4;
  }
  void flipVertically();
};

Status savePng(const Image& image, const std::string& path);  // atomic
Result<Image> loadPng(const std::string& path);

// Share of pixels (0..1) where any channel differs by more than `threshold` (0..255).
// Images of different sizes differ everywhere (1.0).
double differingPixelShare(const Image& a, const Image& b, int threshold);

}  // namespace mocast::render
