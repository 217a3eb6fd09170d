// GIF writing (see gif_writer.h). Frames after the first store only the rectangle that changed,
// with unchanged pixels in it set to the transparent index: the scenes are mostly still floor and
// background, so this is what keeps a 20-frame 480×360 GIF in the tens of kilobytes.
#include "export/gif_writer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numeric>

#include <gif_lib.h>

namespace mocast::app {

namespace {

constexpr int kTransparent = 255;
constexpr int kBins = 1 << 18;  // 6 bits per channel for the histogram

std::uint32_t pack(const std::uint8_t* p) {
  return std::uint32_t(p[0]) << 16 | std::uint32_t(p[1]) << 8 | p[2];
}
std::uint32_t pack(const Rgb& c) {
  return std::uint32_t(c[0]) << 16 | std::uint32_t(c[1]) << 8 | c[2];
}
int bin(std::uint32_t rgb) {
  return int((rgb >> 18 & 63) << 12 | (rgb >> 10 & 63) << 6 | (rgb >> 2 & 63));
}

struct Bin {
  double count = 0, r = 0, g = 0, b = 0;
};

struct Box {
  std::vector<int> bins;
  double count = 0;
  int axis = 0;
  double score = 0;  // how much splitting it helps: its pixel count times its widest extent
};

void measure(Box& box, const std::vector<Bin>& hist) {
  double lo[3] = {255, 255, 255}, hi[3] = {0, 0, 0};
  box.count = 0;
  for (int i : box.bins) {
    const Bin& h = hist[size_t(i)];
    double c[3] = {h.r / h.count, h.g / h.count, h.b / h.count};
    for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], c[a]), hi[a] = std::max(hi[a], c[a]);
    box.count += h.count;
  }
  box.axis = 0;
  for (int a = 1; a < 3; ++a)
    if (hi[a] - lo[a] > hi[box.axis] - lo[box.axis]) box.axis = a;
  box.score = box.bins.size() > 1 ? box.count * (hi[box.axis] - lo[box.axis]) : -1;
}

std::string gifError(const std::string& path, int code, const char* doing) {
  const char* why = GifErrorString(code);
  return std::string("cannot ") + doing + ": " +
         (why ? why : "giflib error " + std::to_string(code));
}

}  // namespace

std::vector<int> gifDelays(int frames, double fps) {
  std::vector<int> out;
  // A tiny epsilon so that 100 k / fps landing exactly on an integer is not floored one below.
  auto cs = [fps](int k) { return long(std::floor(100.0 * k / fps + 1e-9)); };
  for (int k = 0; k < frames; ++k) out.push_back(int(std::max(1L, cs(k + 1) - cs(k))));
  return out;
}

std::vector<Rgb> buildGifPalette(const std::vector<const render::Image*>& samples,
                                 const std::vector<Rgb>& reserved) {
  std::vector<Rgb> palette;
  std::vector<std::uint32_t> exact;
  for (const Rgb& c : reserved)
    if (std::find(exact.begin(), exact.end(), pack(c)) == exact.end() &&
        palette.size() < size_t(kTransparent))
      palette.push_back(c), exact.push_back(pack(c));
  std::sort(exact.begin(), exact.end());
  std::vector<Bin> hist(kBins);
  for (const render::Image* img : samples)
    for (size_t i = 0; i < img->rgba.size(); i += 4) {
      std::uint32_t c = pack(&img->rgba[i]);
      if (std::binary_search(exact.begin(), exact.end(), c)) continue;
      Bin& h = hist[size_t(bin(c))];
      h.count += 1, h.r += img->rgba[i], h.g += img->rgba[i + 1], h.b += img->rgba[i + 2];
    }
  Box all;
  for (int i = 0; i < kBins; ++i)
    if (hist[size_t(i)].count > 0) all.bins.push_back(i);
  if (all.bins.empty()) return palette;
  measure(all, hist);
  std::vector<Box> boxes{all};
  const size_t free = size_t(kTransparent) - palette.size();
  while (boxes.size() < free) {
    auto it = std::max_element(boxes.begin(), boxes.end(),
                               [](const Box& a, const Box& b) { return a.score < b.score; });
    if (it->score <= 0) break;  // every box is one bin already
    Box box = std::move(*it);
    boxes.erase(it);
    auto key = [&](int i) {
      const Bin& h = hist[size_t(i)];
      return (box.axis == 0 ? h.r : box.axis == 1 ? h.g : h.b) / h.count;
    };
    std::sort(box.bins.begin(), box.bins.end(), [&](int a, int b) { return key(a) < key(b); });
    // Split at the pixel-weighted median, keeping at least one bin on each side.
    double half = box.count / 2, seen = 0;
    size_t cut = 1;
    for (; cut < box.bins.size() - 1; ++cut) {
      seen += hist[size_t(box.bins[cut - 1])].count;
      if (seen >= half) break;
    }
    Box a, b;
    a.bins.assign(box.bins.begin(), box.bins.begin() + long(cut));
    b.bins.assign(box.bins.begin() + long(cut), box.bins.end());
    measure(a, hist);
    measure(b, hist);
    boxes.push_back(std::move(a));
    boxes.push_back(std::move(b));
  }
  for (const Box& box : boxes) {
    double n = 0, r = 0, g = 0, bl = 0;
    for (int i : box.bins) {
      const Bin& h = hist[size_t(i)];
      n += h.count, r += h.r, g += h.g, bl += h.b;
    }
    palette.push_back({std::uint8_t(std::lround(r / n)), std::uint8_t(std::lround(g / n)),
                       std::uint8_t(std::lround(bl / n))});
  }
  return palette;
}

GifWriter::GifWriter(std::string path, int width, int height, std::vector<Rgb> palette, bool dither)
    : path_(std::move(path)),
      width_(width),
      height_(height),
      palette_(std::move(palette)),
      dither_(dither) {
  if (palette_.size() > size_t(kTransparent)) palette_.resize(size_t(kTransparent));
  if (palette_.empty()) palette_.push_back({0, 0, 0});
}

GifWriter::~GifWriter() {
  if (gif_) {
    int err = 0;
    EGifCloseFile(static_cast<GifFileType*>(gif_), &err);
  }
  if (!tmp_.empty()) {
    std::error_code ec;
    std::filesystem::remove(tmp_, ec);
  }
}

Status GifWriter::open() {
  tmp_ = temporaryPathFor(path_);
  int err = 0;
  GifFileType* gif = EGifOpenFileName(tmp_.c_str(), false, &err);
  if (!gif)
    return makeError(path_, 0, 0, gifError(path_, err, "create the file"),
                     "check that the folder exists and is writable");
  gif_ = gif;
  EGifSetGifVersion(gif, true);
  GifColorType colors[256] = {};
  for (size_t i = 0; i < palette_.size(); ++i)
    colors[i] = {palette_[i][0], palette_[i][1], palette_[i][2]};
  ColorMapObject* map = GifMakeMapObject(256, colors);
  int ok = EGifPutScreenDesc(gif, width_, height_, 8, 0, map);
  GifFreeMapObject(map);
  if (ok != GIF_OK)
    return makeError(path_, 0, 0, gifError(path_, gif->Error, "write the header"),
                     "check the disk");
  // NETSCAPE2.0 application extension: loop count 0 = forever.
  const GifByteType loop[3] = {1, 0, 0};
  if (EGifPutExtensionLeader(gif, APPLICATION_EXT_FUNC_CODE) != GIF_OK ||
      EGifPutExtensionBlock(gif, 11, "NETSCAPE2.0") != GIF_OK ||
      EGifPutExtensionBlock(gif, 3, loop) != GIF_OK || EGifPutExtensionTrailer(gif) != GIF_OK)
    return makeError(path_, 0, 0, gifError(path_, gif->Error, "write the loop extension"),
                     "check the disk");
  lookup_.assign(size_t(1) << 24, 0xffff);
  previous_.assign(size_t(width_) * height_, 0);
  indices_.resize(previous_.size());
  return okStatus();
}

int GifWriter::nearest(std::uint32_t rgb) {
  std::uint16_t& cached = lookup_[rgb];
  if (cached != 0xffff) return cached;
  int r = int(rgb >> 16), g = int(rgb >> 8 & 255), b = int(rgb & 255);
  int best = 0;
  long bestD = 1L << 40;
  for (size_t i = 0; i < palette_.size(); ++i) {
    long dr = r - palette_[i][0], dg = g - palette_[i][1], db = b - palette_[i][2];
    long d = dr * dr + dg * dg + db * db;
    if (d < bestD) bestD = d, best = int(i);  // first wins ties: the reserved colours come first
  }
  cached = std::uint16_t(best);
  return best;
}

void GifWriter::ditherIndices(const render::Image& frame) {
  // Two rows of carried error (this one and the next), one float per channel, with a pixel of
  // padding each side so the 7/16, 3/16, 5/16, 1/16 taps need no bounds checks.
  const size_t w = size_t(width_);
  std::vector<float> here(3 * (w + 2), 0.0f), below(3 * (w + 2), 0.0f);
  for (int y = 0; y < height_; ++y) {
    std::fill(below.begin(), below.end(), 0.0f);
    for (size_t x = 0; x < w; ++x) {
      const std::uint8_t* p = &frame.rgba[(size_t(y) * w + x) * 4];
      float want[3];
      std::uint8_t got[3];
      for (int c = 0; c < 3; ++c) {
        want[c] = float(p[c]) + here[3 * (x + 1) + size_t(c)];
        got[c] = std::uint8_t(std::clamp(std::lround(want[c]), 0L, 255L));
      }
      const int index = nearest(std::uint32_t(got[0]) << 16 | std::uint32_t(got[1]) << 8 | got[2]);
      indices_[size_t(y) * w + x] = std::uint8_t(index);
      for (int c = 0; c < 3; ++c) {
        const float e = want[c] - float(palette_[size_t(index)][size_t(c)]);
        here[3 * (x + 2) + size_t(c)] += e * 7.0f / 16.0f;
        below[3 * x + size_t(c)] += e * 3.0f / 16.0f;
        below[3 * (x + 1) + size_t(c)] += e * 5.0f / 16.0f;
        below[3 * (x + 2) + size_t(c)] += e * 1.0f / 16.0f;
      }
    }
    here.swap(below);
  }
}

Status GifWriter::add(const render::Image& frame, int delayCs) {
  if (frame.width != width_ || frame.height != height_)
    return makeError(path_, 0, 0,
                     "frame size " + std::to_string(frame.width) + "x" +
                         std::to_string(frame.height) + " differs from the GIF's",
                     "render every frame at one size");
  if (!gif_) MOCAST_TRY(open());
  GifFileType* gif = static_cast<GifFileType*>(gif_);
  const size_t n = indices_.size();
  if (dither_)
    ditherIndices(frame);
  else
    for (size_t i = 0; i < n; ++i) indices_[i] = std::uint8_t(nearest(pack(&frame.rgba[i * 4])));
  int x0 = 0, y0 = 0, x1 = width_, y1 = height_;  // the rectangle written, [x0, x1) × [y0, y1)
  bool delta = frames_ > 0;
  if (delta) {
    x0 = width_, y0 = height_, x1 = 0, y1 = 0;
    for (int y = 0; y < height_; ++y)
      for (int x = 0; x < width_; ++x) {
        size_t i = size_t(y) * width_ + x;
        if (indices_[i] != previous_[i])
          x0 = std::min(x0, x), x1 = std::max(x1, x + 1), y0 = std::min(y0, y),
          y1 = std::max(y1, y + 1);
      }
    if (x1 <= x0) x0 = y0 = 0, x1 = y1 = 1;  // nothing changed: one transparent pixel
  }
  GraphicsControlBlock gcb{};
  gcb.DisposalMode = DISPOSE_DO_NOT;
  gcb.UserInputFlag = false;
  gcb.DelayTime = std::clamp(delayCs, 0, 65535);
  gcb.TransparentColor = delta ? kTransparent : NO_TRANSPARENT_COLOR;
  GifByteType ext[4];
  size_t len = EGifGCBToExtension(&gcb, ext);
  if (EGifPutExtension(gif, GRAPHICS_EXT_FUNC_CODE, int(len), ext) != GIF_OK ||
      EGifPutImageDesc(gif, x0, y0, x1 - x0, y1 - y0, false, nullptr) != GIF_OK)
    return makeError(path_, 0, 0, gifError(path_, gif->Error, "write a frame"), "check the disk");
  std::vector<GifPixelType> line(size_t(x1 - x0));
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) {
      size_t i = size_t(y) * width_ + x;
      line[size_t(x - x0)] =
          delta && indices_[i] == previous_[i] ? GifPixelType(kTransparent) : indices_[i];
    }
    if (EGifPutLine(gif, line.data(), x1 - x0) != GIF_OK)
      return makeError(path_, 0, 0, gifError(path_, gif->Error, "write a frame"), "check the disk");
  }
  previous_.swap(indices_);
  ++frames_;
  return okStatus();
}

Status GifWriter::finish() {
  if (frames_ == 0)
    return makeError(path_, 0, 0, "a GIF needs at least one frame", "export a non-empty range");
  int err = 0;
  int ok = EGifCloseFile(static_cast<GifFileType*>(gif_), &err);
  gif_ = nullptr;
  if (ok != GIF_OK)
    return makeError(path_, 0, 0, gifError(path_, err, "finish the file"), "check the disk");
  std::error_code ec;
  // giflib creates files 0600; give the GIF the mode every other output gets.
  namespace fs = std::filesystem;
  fs::permissions(tmp_,
                  fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read |
                      fs::perms::others_read,
                  ec);
  std::filesystem::rename(tmp_, path_, ec);
  if (ec)
    return makeError(path_, 0, 0, "cannot move the GIF into place: " + ec.message(),
                     "check the folder's permissions");
  tmp_.clear();
  return okStatus();
}

}  // namespace mocast::app
