// PNG input/output through Debian's libstb (see image.h).
#include "render/image.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>

#include <stb_image.h>
#include <stb_image_write.h>

#include "base/file_io.h"

namespace mocast::render {

void Image::flipVertically() {
  const size_t row = size_t(width) * 4;
  std::vector<std::uint8_t> tmp(row);
  for (int y = 0; y < height / 2; ++y) {
    std::uint8_t* a = rgba.data() + size_t(y) * row;
    std::uint8_t* b = rgba.data() + size_t(height - 1 - y) * row;
    std::memcpy(tmp.data(), a, row);
    std::memcpy(a, b, row);
    std::memcpy(b, tmp.data(), row);
  }
}

Status savePng(const Image& image, const std::string& path) {
  std::string bytes;
  auto sink = [](void* context, void* data, int size) {
    static_cast<std::string*>(context)->append(static_cast<const char*>(data), size_t(size));
  };
  if (!stbi_write_png_to_func(sink, &bytes, image.width, image.height, 4, image.rgba.data(),
                              image.width * 4))
    return makeError(path, 0, 0, "PNG encoding failed", "check the image size");
  return writeFileAtomic(path, bytes);
}

Result<Image> loadPng(const std::string& path) {
  int w = 0, h = 0, n = 0;
  std::uint8_t* data = stbi_load(path.c_str(), &w, &h, &n, 4);
  if (!data) return makeError(path, 0, 0, "cannot read PNG", "is it a PNG file?");
  Image img;
  img.width = w;
  img.height = h;
  img.rgba.assign(data, data + size_t(w) * h * 4);
  stbi_image_free(data);
  return img;
}

double differingPixelShare(const Image& a, const Image& b, int threshold) {
  if (a.width != b.width || a.height != b.height || a.rgba.empty()) return 1.0;
  size_t differing = 0, pixels = size_t(a.width) * a.height;
  for (size_t i = 0; i < pixels; ++i) {
    const std::uint8_t* p = &a.rgba[i * 4];
    const std::uint8_t* q = &b.rgba[i * 4];
    for (int c = 0; c < 4; ++c)
      if (std::abs(int(p[c]) - int(q[c])) > threshold) {
        ++differing;
        break;
      }
  }
  return double(differing) / double(pixels);
}

}  // namespace mocast::render
