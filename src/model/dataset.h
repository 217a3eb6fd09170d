// The H3.6M and CMU datasets as LearnTrajDep reads them: which files make up a split, and each
// file as zero-rooted world positions at the 25 Hz dataset rate, in mm (docs/data.md §6.1). Windows
// are slices of these sequences; they are read in place from the shared data folder (docs/data.md
// §7).
#pragma once

#include <string>
#include <vector>

#include "base/enum_names.h"
#include "base/result.h"
#include "motion/clip.h"
#include "motion/joint_set.h"
#include "motion/positions.h"

namespace mocast::model {

enum class Dataset { H36m, Cmu, Bvh };  // Bvh: a folder of BVH files (bvh_collection.h)
inline constexpr EnumNames<Dataset, 3> kDatasetNames{{"h36m", "cmu", "bvh"}};
static_assert(kDatasetNames.size() == std::size_t(Dataset::Bvh) + 1, "a name per Dataset");
inline std::string_view datasetName(Dataset d) {
  return kDatasetNames[d];
}

const std::vector<std::string>& h36mActions();  // LTD's order: walking, eating, smoking, ...
const std::vector<std::string>& cmuActions();   // basketball, basketball_signal, ...

struct SequenceFile {
  std::string path;
  std::string action;
  int subject = 0;    // H3.6M subject (S1 → 1); 0 for CMU
  int subaction = 0;  // H3.6M 1|2; CMU file number k
};

struct FileListing {
  std::vector<SequenceFile> files;
  std::vector<std::string> missing;  // expected files that are not there
};

// S{subject}/{action}_{1,2}.txt for each subject and action.
FileListing listH36m(const std::string& dataDir, const std::vector<int>& subjects,
                     const std::vector<std::string>& actions = h36mActions());
// {split}/{action}/{action}_{k}.txt for k = 1, 2, ... as long as files exist.
FileListing listCmu(const std::string& dataDir, const std::string& split,
                    const std::vector<std::string>& actions = cmuActions());

// A file's frames at 25 Hz (every second frame), root translation and rotation zeroed, in mm.
// Another `frameStep` keeps every frameStep-th frame, labelled at its true rate (CMU 5: 24 Hz).
Result<motion::Positions> loadDatasetSequence(const std::string& path,
                                              int frameStep = motion::kDatasetFrameStep);

// A whole split, loaded (sequences[i] belongs to listing.files[i]).
struct LoadedSplit {
  FileListing listing;
  std::vector<motion::Positions> sequences;
  std::vector<int> fileFrames;  // each file's frames before the frame step
};
Result<LoadedSplit> loadSplit(const FileListing& listing,
                              int frameStep = motion::kDatasetFrameStep);

}  // namespace mocast::model
