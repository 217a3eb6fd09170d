// Demo preparation (see demo.h).
#include "session/demo.h"

#include <cstdlib>
#include <filesystem>

#include "model/checkpoint_meta.h"
#include "motion/synthetic_walk.h"
#include "session/resources.h"

namespace mocast::app {

namespace fs = std::filesystem;

namespace {
std::string cacheDir() {
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x) return std::string(x) + "/mocast";
  if (const char* h = std::getenv("HOME"); h && *h) return std::string(h) + "/.cache/mocast";
  return (fs::temp_directory_path() / "mocast").string();
}
}  // namespace

Status writeDemoClip(const std::string& path, double seconds) {
  motion::WalkSettings s;
  s.seconds = seconds;
  return motion::saveExpmap(motion::syntheticWalk(s), path);
}

Result<Demo> prepareDemo() {
  Demo d;
  std::error_code ec;
  d.clip = resourcePath(kDemoClip);
  if (!fs::is_regular_file(d.clip, ec)) {  // an install without assets/clips: the generated walk
    std::string dir = cacheDir();
    fs::create_directories(dir, ec);
    d.clip = dir + "/demo-walk-cmu.txt";
    if (!fs::exists(d.clip, ec)) MOCAST_TRY(writeDemoClip(d.clip));
  }
  std::string root = resourcePath("assets/checkpoints");
  std::vector<std::string> found;
  if (fs::is_directory(root, ec))
    for (const auto& e : fs::directory_iterator(root, ec)) {
      if (!e.is_directory()) continue;
      auto meta = model::readMeta(e.path().string());
      // The demo clip is CMU text, shown at LTD's step: models of other steps cannot read it.
      if (meta && meta->spec.jointSet == "cmu-25" && meta->frameStep == motion::kDatasetFrameStep)
        found.push_back(e.path().string());
    }
  std::sort(found.begin(), found.end());
  d.checkpoints = found;
  return d;
}

}  // namespace mocast::app
