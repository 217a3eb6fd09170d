// BVH collections as datasets (see bvh_collection.h).
#include "model/bvh_collection.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>

#include "motion/load.h"
#include "motion/mapped_motion.h"
#include "motion/own_joints.h"
#include "motion/structure_map.h"

namespace mocast::model {

namespace fs = std::filesystem;

Result<std::vector<std::string>> listBvhFolder(const std::string& folder) {
  std::error_code ec;
  if (!fs::is_directory(folder, ec))
    return makeError(folder, 0, 0, "BVH folder not found",
                     "data_dir must name a folder of .bvh files");
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(folder, ec))
    if (e.is_regular_file() && e.path().extension() == ".bvh")
      names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  if (names.empty())
    return makeError(folder, 0, 0, "no .bvh files in this folder",
                     "data_dir must name a folder of .bvh files");
  return names;
}

namespace {

Result<motion::Clip> loadBvh(const std::string& path) {
  MOCAST_ASSIGN_OR_RETURN(auto clip, motion::loadClip(path));
  if (clip.format != motion::Format::Bvh)
    return makeError(path, 0, 0, "not a BVH file", "a BVH collection holds .bvh files only");
  return clip;
}

// Same joints in the same tree; offsets may differ (subjects differ in size).
bool sameHierarchy(const motion::Skeleton& a, const motion::Skeleton& b) {
  if (a.jointCount() != b.jointCount()) return false;
  for (int j = 0; j < a.jointCount(); ++j)
    if (a.joints[size_t(j)].name != b.joints[size_t(j)].name ||
        a.parents()[size_t(j)] != b.parents()[size_t(j)])
      return false;
  return true;
}

}  // namespace

Result<motion::JointSet> collectionJointSet(const std::string& folder, const std::string& file) {
  MOCAST_ASSIGN_OR_RETURN(auto clip, loadBvh((fs::path(folder) / file).string()));
  return motion::ownJointSet(clip);
}

Result<LoadedSplit> loadBvhSplit(const std::string& folder, const std::vector<std::string>& files,
                                 const motion::JointSet& set,
                                 const std::vector<motion::JointMap>& maps, const std::string& map,
                                 std::string* mapUsed) {
  LoadedSplit out;
  std::optional<motion::Skeleton> first;
  std::string firstPath, chosen = map;
  for (const std::string& name : files) {
    std::string path = (fs::path(folder) / name).string();
    MOCAST_ASSIGN_OR_RETURN(auto clip, loadBvh(path));
    if (!first)
      first = clip.skeleton, firstPath = path;
    else if (!sameHierarchy(*first, clip.skeleton))
      return makeError(
          path, 0, 0,
          "this file's skeleton differs from " + fs::path(firstPath).filename().string() + "'s",
          "a collection's files must share one skeleton (same joint names and tree); split the "
          "folder");
    auto binding = set.own ? motion::bindOwnJoints(set, clip.skeleton, path)
                           : motion::bindClipSkeleton(maps, clip, set, chosen);
    if (!binding && set.own) return binding.error();
    if (!binding) {
      // A collection names its map in the config, not with --map.
      Error e = binding.error();
      e.hint =
          "name a map that covers this skeleton in the config's \"joint_map\" (or leave it out to "
          "detect one), or write one in configs/jointmaps";
      return e;
    }
    chosen = binding->map.name;  // every file goes through the first file's map
    // The conversion prediction uses, with its defaults (bone scaling on, the set's rate).
    MOCAST_ASSIGN_OR_RETURN(auto mapped, motion::MappedMotion::make(clip, std::move(*binding),
                                                                    motion::MappingOptions{}));
    const double fm = mapped.modelFps(), seconds = (mapped.clipFrames() - 1) / mapped.clipFps();
    const int frames = int(std::floor(seconds * fm + 1e-9)) + 1;
    motion::Positions p;
    p.resize(frames, set.skeletonJoints);
    p.fps = fm;
    for (int f = 0; f < frames; ++f) {
      motion::MappedSample s = mapped.sample(f / fm);
      for (int j = 0; j < set.skeletonJoints; ++j)
        for (int a = 0; a < 3; ++a) p.at(f, j)[a] = float(s.dataset[size_t(j)][a]);
      p.frameIndex[size_t(f)] = f;
    }
    out.listing.files.push_back({path, fs::path(name).stem().string(), 0, 0});
    out.sequences.push_back(std::move(p));
  }
  if (mapUsed) *mapUsed = chosen;
  return out;
}

Result<TestSet> buildBvhTestSet(const std::string& folder, const std::vector<std::string>& files,
                                const motion::JointSet& set,
                                const std::vector<motion::JointMap>& maps, const std::string& map,
                                int inputN) {
  TestSet t;
  t.dataset = Dataset::Bvh;
  t.inputN = inputN;
  MOCAST_ASSIGN_OR_RETURN(auto split, loadBvhSplit(folder, files, set, maps, map));
  t.split = std::move(split);
  for (size_t i = 0; i < t.split.sequences.size(); ++i) {
    const SequenceFile& f = t.split.listing.files[i];
    int n = t.split.sequences[i].frames;
    if (n <= 75)
      return makeError(
          f.path, 0, 0,
          "too short for a test file (" + std::to_string(n) + " frames at the model rate)",
          "test files need more than 75 frames at the model rate; move it to the training files");
    t.actions.push_back(f.action);
    for (int s : cmuWindowStarts(n, inputN)) t.windows.push_back({f.action, 0, f.path, s, int(i)});
  }
  return t;
}

}  // namespace mocast::model
