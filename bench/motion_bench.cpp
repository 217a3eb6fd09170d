// bench_motion: single-thread speed of the motion layer (BVH parse, exp-map parse, forward
// kinematics) on real files read into memory first. Prints one JSON object per measurement on
// stdout; scripts/bench runs it in rounds interleaved with the three.js peer and takes medians.
//   bench_motion [--round N] [--min-seconds S] [--bvh FILE]... [--big-bvh FILE]...
//                [--expmap FILE]... [--fk-expmap FILE]... [--fk-bvh FILE]...
// --big-bvh files are parsed once per round, untimed warm-up skipped (a parse takes long enough).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include <sys/resource.h>
#include <time.h>

#include "base/file_io.h"
#include "motion/bvh_reader.h"
#include "motion/expmap_reader.h"
#include "motion/fk.h"

namespace {

using Clock = std::chrono::steady_clock;
using mocast::motion::Clip;

struct Options {
  int round = 0;
  double minSeconds = 0.2;  // each timed batch runs at least this long
  std::vector<std::string> bvhFiles;
  std::vector<std::string> bigBvhFiles;
  std::vector<std::string> expmapFiles;
  std::vector<std::string> fkExpmapFiles;
  std::vector<std::string> fkBvhFiles;
};

// Keeps results observable so that the optimiser cannot drop a parse.
volatile long long gSink = 0;

std::string jsonString(std::string_view s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\')
      out += '\\', out += c;
    else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
    } else
      out += c;
  }
  return out + "\"";
}

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// CPU time of this thread: on a loaded machine it leaves out the time the thread waited for a
// core, so it shows what one uncontended core would do (the wall time is what the ratios use).
double threadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

// Kernel time and page faults of this thread so far: first touches of fresh output memory.
struct KernelUsage {
  double systemSeconds = 0.0;
  long long pageFaults = 0;
};
KernelUsage kernelUsage() {
  rusage u{};
  getrusage(RUSAGE_THREAD, &u);
  return {double(u.ru_stime.tv_sec) + 1e-6 * double(u.ru_stime.tv_usec),
          static_cast<long long>(u.ru_minflt + u.ru_majflt)};
}

struct Timing {
  long long iterations = 0;
  double secondsPerIteration = 0.0;     // wall clock
  double cpuSecondsPerIteration = 0.0;  // this thread's CPU time (user + system)
  double systemSecondsPerIteration = 0.0;
  double pageFaultsPerIteration = 0.0;
};

// One calibration call, then a batch of calls that lasts at least `minSeconds`; returns the
// batch's mean wall and CPU time per call. `minSeconds` <= 0 times one call, uncalibrated.
Timing timeBatch(double minSeconds, const std::function<void()>& call) {
  long long iterations = 1;
  if (minSeconds > 0) {
    Clock::time_point start = Clock::now();
    call();
    double once = std::max(secondsSince(start), 1e-9);
    iterations = std::max(1LL, static_cast<long long>(std::ceil(minSeconds / once)));
  }
  KernelUsage kernelStart = kernelUsage();
  double cpuStart = threadCpuSeconds();
  Clock::time_point start = Clock::now();
  for (long long i = 0; i < iterations; ++i) call();
  double wall = secondsSince(start), cpu = threadCpuSeconds() - cpuStart;
  KernelUsage kernelEnd = kernelUsage();
  double n = double(iterations);
  return {iterations, wall / n, cpu / n, (kernelEnd.systemSeconds - kernelStart.systemSeconds) / n,
          double(kernelEnd.pageFaults - kernelStart.pageFaults) / n};
}

void printError(const Options& o, std::string_view kind, std::string_view file,
                std::string_view what) {
  std::printf("{\"impl\":\"mocast\",\"round\":%d,\"kind\":\"%.*s\",\"file\":%s,\"error\":%s}\n",
              o.round, int(kind.size()), kind.data(), jsonString(file).c_str(),
              jsonString(what).c_str());
}

void printParse(const Options& o, std::string_view kind, const std::string& file, size_t bytes,
                int frames, const Timing& t) {
  std::printf(
      "{\"impl\":\"mocast\",\"round\":%d,\"kind\":\"%.*s\",\"file\":%s,\"bytes\":%zu,"
      "\"frames\":%d,\"iterations\":%lld,\"seconds\":%.9g,\"cpu_seconds\":%.9g,"
      "\"system_seconds\":%.9g,\"page_faults\":%.6g}\n",
      o.round, int(kind.size()), kind.data(), jsonString(file).c_str(), bytes, frames, t.iterations,
      t.secondsPerIteration, t.cpuSecondsPerIteration, t.systemSecondsPerIteration,
      t.pageFaultsPerIteration);
}

// Parse throughput of one file held in memory. Returns false when the file fails to read/parse.
bool benchParse(const Options& o, std::string_view kind, const std::string& file, double minSeconds,
                const std::function<mocast::Result<Clip>(std::string_view)>& parse) {
  auto text = mocast::readWholeFile(file);
  if (!text) return printError(o, kind, file, text.error().format()), false;
  std::string_view view(*text);
  bool parsed = true;
  std::string failure;
  int frames = 0;
  Timing t = timeBatch(minSeconds, [&] {
    auto clip = parse(view);
    if (!clip)
      parsed = false, failure = clip.error().format();
    else
      frames = clip->frameCount, gSink = gSink + frames;
  });
  if (!parsed) return printError(o, kind, file, failure), false;
  printParse(o, kind, file, text->size(), frames, t);
  return true;
}

// Frames per second of forwardKinematics over the whole clip (default options: every frame).
bool benchFk(const Options& o, const std::string& file, mocast::Result<Clip> clip) {
  if (!clip) return printError(o, "fk", file, clip.error().format()), false;
  Timing t = timeBatch(o.minSeconds, [&] {
    mocast::motion::Positions p = mocast::motion::forwardKinematics(*clip);
    gSink = gSink + static_cast<long long>(p.xyz.back());
  });
  std::printf(
      "{\"impl\":\"mocast\",\"round\":%d,\"kind\":\"fk\",\"file\":%s,\"frames\":%d,"
      "\"joints\":%d,\"iterations\":%lld,\"seconds\":%.9g,\"cpu_seconds\":%.9g}\n",
      o.round, jsonString(file).c_str(), clip->frameCount, clip->skeleton.jointCount(),
      t.iterations, t.secondsPerIteration, t.cpuSecondsPerIteration);
  return true;
}

int usage(const char* why) {
  if (why) std::fprintf(stderr, "bench_motion: error: %s\n", why);
  std::fprintf(why ? stderr : stdout,
               "usage: bench_motion [--round N] [--min-seconds S] [--bvh FILE]... "
               "[--big-bvh FILE]... [--expmap FILE]... [--fk-expmap FILE]... [--fk-bvh FILE]...\n");
  return why ? 2 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    std::string_view a = argv[i];
    if (a == "-h" || a == "--help") return usage(nullptr);
    if (i + 1 >= argc) return usage(("missing value after " + std::string(a)).c_str());
    const char* v = argv[++i];
    if (a == "--round")
      o.round = std::atoi(v);
    else if (a == "--min-seconds")
      o.minSeconds = std::atof(v);
    else if (a == "--bvh")
      o.bvhFiles.push_back(v);
    else if (a == "--big-bvh")
      o.bigBvhFiles.push_back(v);
    else if (a == "--expmap")
      o.expmapFiles.push_back(v);
    else if (a == "--fk-expmap")
      o.fkExpmapFiles.push_back(v);
    else if (a == "--fk-bvh")
      o.fkBvhFiles.push_back(v);
    else
      return usage(("unknown option " + std::string(a)).c_str());
  }

  bool ok = true;
  for (const std::string& f : o.bvhFiles)
    ok &= benchParse(o, "bvh_parse", f, o.minSeconds,
                     [&](std::string_view text) { return mocast::motion::parseBvh(f, text); });
  for (const std::string& f : o.bigBvhFiles)
    ok &= benchParse(o, "bvh_parse_big", f, 0.0,
                     [&](std::string_view text) { return mocast::motion::parseBvh(f, text); });
  for (const std::string& f : o.expmapFiles)
    ok &= benchParse(o, "expmap_parse", f, o.minSeconds,
                     [&](std::string_view text) { return mocast::motion::parseExpmap(f, text); });
  for (const std::string& f : o.fkExpmapFiles) ok &= benchFk(o, f, mocast::motion::loadExpmap(f));
  for (const std::string& f : o.fkBvhFiles) ok &= benchFk(o, f, mocast::motion::loadBvh(f));
  return ok ? 0 : 1;
}
