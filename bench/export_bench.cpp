// GIF encoding speed of mocast's writer on PNG frames that `mocast export --format png-seq`
// rendered: palette (reserved colours + median cut), mapping and LZW, timed from decoded frames
// to the renamed file, the same work ffmpeg's palettegen + paletteuse do on the same PNGs.
//   bench_export --frames DIR --out F.gif --round N --min-seconds S [--fps 25]  → one JSON line
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "export/gif_writer.h"
#include "export/job.h"
#include "render/image.h"

namespace fs = std::filesystem;
using namespace mocast;

int main(int argc, char** argv) {
  std::string dir, out;
  int round = 1;
  double minSeconds = 0.2, fps = 25;
  for (int i = 1; i + 1 < argc; i += 2) {
    std::string a = argv[i];
    if (a == "--frames")
      dir = argv[i + 1];
    else if (a == "--out")
      out = argv[i + 1];
    else if (a == "--round")
      round = std::atoi(argv[i + 1]);
    else if (a == "--min-seconds")
      minSeconds = std::atof(argv[i + 1]);
    else if (a == "--fps")
      fps = std::atof(argv[i + 1]);
  }
  std::vector<std::string> names;
  for (auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".png") names.push_back(e.path().string());
  std::sort(names.begin(), names.end());
  std::vector<render::Image> frames;
  for (auto& n : names) {
    auto img = render::loadPng(n);
    if (!img) return std::fprintf(stderr, "%s\n", img.error().format().c_str()), 2;
    frames.push_back(std::move(*img));
  }
  if (frames.empty()) return std::fprintf(stderr, "no PNG frames in %s\n", dir.c_str()), 2;
  // The reserved colours as the export uses them: background, floor, ground truth, zero-velocity.
  std::vector<app::Rgb> reserved = {{0x2a, 0x2c, 0x31}, {0x4b, 0x4e, 0x54}, {0x57, 0x5a, 0x61},
                                    {0xa9, 0xa9, 0xa9}, {0xcc, 0x79, 0xa7}, {235, 235, 235}};
  std::vector<int> delays = app::gifDelays(int(frames.size()), fps);
  int reps = 0;
  double best = 1e30, total = 0;
  while (total < minSeconds || reps < 3) {
    auto t0 = std::chrono::steady_clock::now();
    std::vector<const render::Image*> samples;
    for (auto& f : frames) samples.push_back(&f);
    app::GifWriter gif(out, frames[0].width, frames[0].height,
                       app::buildGifPalette(samples, reserved));
    for (size_t k = 0; k < frames.size(); ++k)
      if (Status s = gif.add(frames[k], delays[k]); !s.ok())
        return std::fprintf(stderr, "%s\n", s.error().format().c_str()), 1;
    if (Status s = gif.finish(); !s.ok())
      return std::fprintf(stderr, "%s\n", s.error().format().c_str()), 1;
    double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    best = std::min(best, dt), total += dt, ++reps;
  }
  std::printf(
      "{\"tool\": \"mocast\", \"round\": %d, \"frames\": %zu, \"width\": %d, \"height\": %d, "
      "\"reps\": %d, "
      "\"best_s\": %.6f, \"mean_s\": %.6f, \"bytes\": %llu}\n",
      round, frames.size(), frames[0].width, frames[0].height, reps, best, total / reps,
      (unsigned long long)fs::file_size(out));
  return 0;
}
