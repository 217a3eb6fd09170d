// bench_render: offscreen frame time through OSMesa (llvmpipe) for issue 4 §5: a clip, ground
// truth + two models (3 skeletons) and the floor, drawn as `mocast render` draws them. Prints one
// JSON object per size and kind on stdout; scripts/bench render runs it in rounds.
//   bench_render --clip FILE [--dataset cmu|h36m] [--model NAME]... [--size WxH]... [--frames N]
//                [--round N]   (--model: a checkpoint folder or zero-velocity; default two
//                zero-velocity)
// Kinds: "scene" (3D scene, analytic edge AA, copied to the target and read back) and "frame" (+
// legend and caption).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <time.h>

#include "scene/offscreen_frames.h"
#include "scene/scene_builder.h"
#include "session/predictors.h"
#include "session/session.h"

namespace {

using Clock = std::chrono::steady_clock;
using namespace mocast;

double processCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  size_t n = v.size();
  return n == 0 ? 0.0 : (n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]));
}

}  // namespace

int main(int argc, char** argv) {
  std::string clip, dataset = "cmu";
  std::vector<std::string> models;
  std::vector<std::pair<int, int>> sizes;
  int frames = 120, round = 0;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (i + 1 >= argc) {
      std::fprintf(stderr, "bench_render: %s needs a value\n", a.c_str());
      return 2;
    }
    std::string v = argv[++i];
    if (a == "--clip")
      clip = v;
    else if (a == "--model")
      models.push_back(v);
    else if (a == "--dataset")
      dataset = v;
    else if (a == "--frames")
      frames = std::atoi(v.c_str());
    else if (a == "--round")
      round = std::atoi(v.c_str());
    else if (a == "--size") {
      int w = 0, h = 0;
      if (std::sscanf(v.c_str(), "%dx%d", &w, &h) != 2) {
        std::fprintf(stderr, "bench_render: bad size %s\n", v.c_str());
        return 2;
      }
      sizes.push_back({w, h});
    } else {
      std::fprintf(stderr, "bench_render: unknown option %s\n", a.c_str());
      return 2;
    }
  }
  if (clip.empty()) {
    std::fprintf(stderr, "bench_render: --clip is required\n");
    return 2;
  }
  if (sizes.empty()) sizes = {{640, 480}, {1280, 720}};
  if (models.empty()) models = {app::kZeroVelocity, app::kZeroVelocity};

  app::Session session;
  if (auto s = session.openClip(clip); !s) {
    std::fprintf(stderr, "%s\n", s.error().format().c_str());
    return 1;
  }
  for (const std::string& m : models) {
    auto p =
        app::openPredictor(m, model::kDatasetNames.parse(dataset).value_or(model::Dataset::Cmu));
    if (!p) {
      std::fprintf(stderr, "%s\n", p.error().format().c_str());
      return 1;
    }
    if (auto s = session.addTrack(std::move(*p), m); !s) {
      std::fprintf(stderr, "%s\n", s.error().format().c_str());
      return 1;
    }
  }
  session.computeAll();  // forecasts are not part of a frame's cost here

  app::ViewSettings settings;
  // Follow mode (the default) fits each frame to its window, as the viewer does.
  const int outN = session.outputN(), lastStart = session.lastStart();
  for (auto [w, h] : sizes) {
    auto target = app::OffscreenFrames::create(w, h);
    if (!target) {
      std::fprintf(stderr, "%s\n", target.error().format().c_str());
      return 1;
    }
    for (const char* kind : {"scene", "frame"}) {
      app::OverlayOptions overlay;
      overlay.legend = overlay.caption = std::string(kind) == "frame";
      std::vector<double> ms;
      double cpu0 = 0;
      // Frame k shows start 5k and horizon step k (so that every frame differs); the first few
      // frames (shader compiles, buffer growth) are left out of the statistics.
      for (int k = -5; k < frames; ++k) {
        int kk = std::max(k, 0);
        if (k == 0) cpu0 = processCpuSeconds();
        session.setWindowStart(std::min(lastStart, 5 * kk));
        auto start = Clock::now();
        render::Image img = (*target)->render(session, settings, 1 + kk % outN, overlay);
        double t = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
        if (img.rgba.empty()) {
          std::fprintf(stderr, "bench_render: empty frame\n");
          return 1;
        }
        if (k >= 0) ms.push_back(t);
      }
      const double cpuMs = 1000.0 * (processCpuSeconds() - cpu0) / frames;
      double mean = 0;
      for (double t : ms) mean += t;
      mean /= double(ms.size());
      std::printf(
          "{\"impl\": \"mocast\", \"round\": %d, \"kind\": \"offscreen_%s\", \"width\": %d, "
          "\"height\": %d, "
          "\"frames\": %d, \"skeletons\": %zu, \"ms_median\": %.4f, \"ms_mean\": %.4f, "
          "\"cpu_ms_mean\": %.4f}\n",
          round, kind, w, h, frames, 1 + models.size(), median(ms), mean, cpuMs);
      std::fflush(stdout);
    }
  }
  return 0;
}
