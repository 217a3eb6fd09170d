// Dataset file listing and loading (see dataset.h).
#include "model/dataset.h"

#include <algorithm>
#include <filesystem>

#include "motion/fk.h"
#include "motion/load.h"

namespace mocast::model {

namespace fs = std::filesystem;

const std::vector<std::string>& h36mActions() {
  static const std::vector<std::string> a = {
      "walking",     "eating",      "smoking", "discussion", "directions",
      "greeting",    "phoning",     "posing",  "purchases",  "sitting",
      "sittingdown", "takingphoto", "waiting", "walkingdog", "walkingtogether"};
  return a;
}

const std::vector<std::string>& cmuActions() {
  static const std::vector<std::string> a = {"basketball", "basketball_signal", "directing_traffic",
                                             "jumping",    "running",           "soccer",
                                             "walking",    "washwindow"};
  return a;
}

FileListing listH36m(const std::string& dataDir, const std::vector<int>& subjects,
                     const std::vector<std::string>& actions) {
  FileListing out;
  for (int s : subjects)
    for (const std::string& a : actions)
      for (int sub = 1; sub <= 2; ++sub) {
        std::string path =
            dataDir + "/S" + std::to_string(s) + "/" + a + "_" + std::to_string(sub) + ".txt";
        if (fs::is_regular_file(path))
          out.files.push_back({path, a, s, sub});
        else
          out.missing.push_back(path);
      }
  return out;
}

FileListing listCmu(const std::string& dataDir, const std::string& split,
                    const std::vector<std::string>& actions) {
  FileListing out;
  for (const std::string& a : actions) {
    std::string folder = dataDir + "/" + split + "/" + a;
    if (!fs::is_directory(folder)) {
      out.missing.push_back(folder);
      continue;
    }
    // LTD reads k = 1..count; files with gaps (directing_traffic_1, _4) are found by scanning.
    std::vector<int> ks;
    for (const auto& e : fs::directory_iterator(folder)) {
      std::string name = e.path().filename().string();
      std::string prefix = a + "_";
      if (name.rfind(prefix, 0) != 0 || e.path().extension() != ".txt") continue;
      std::string k = name.substr(prefix.size(), name.size() - prefix.size() - 4);
      if (!k.empty() && k.find_first_not_of("0123456789") == std::string::npos)
        ks.push_back(std::stoi(k));
    }
    std::sort(ks.begin(), ks.end());
    for (int k : ks)
      out.files.push_back({folder + "/" + a + "_" + std::to_string(k) + ".txt", a, 0, k});
  }
  return out;
}

namespace {

Result<motion::Clip> loadDatasetClip(const std::string& path) {
  MOCAST_ASSIGN_OR_RETURN(auto clip, motion::loadClip(path));
  if (clip.format == motion::Format::Bvh)
    return makeError(path, 0, 0, "expected an H3.6M or CMU exp-map file",
                     "dataset folders hold .txt exp-map clips");
  return clip;
}

motion::Positions datasetPositions(motion::Clip& clip, int frameStep) {
  if (frameStep != clip.datasetStep) {  // not LTD's step: the frames keep their true rate
    clip.datasetStep = frameStep;
    clip.datasetFps = clip.fps / frameStep;
  }
  motion::FkOptions fk;
  fk.zeroRoot = true;
  fk.datasetRate = true;
  return motion::forwardKinematics(clip, fk);
}

}  // namespace

Result<motion::Positions> loadDatasetSequence(const std::string& path, int frameStep) {
  MOCAST_ASSIGN_OR_RETURN(auto clip, loadDatasetClip(path));
  return datasetPositions(clip, frameStep);
}

Result<LoadedSplit> loadSplit(const FileListing& listing, int frameStep) {
  LoadedSplit out;
  out.listing = listing;
  for (const SequenceFile& f : listing.files) {
    MOCAST_ASSIGN_OR_RETURN(auto clip, loadDatasetClip(f.path));
    out.fileFrames.push_back(clip.frameCount);
    out.sequences.push_back(datasetPositions(clip, frameStep));
  }
  return out;
}

}  // namespace mocast::model
