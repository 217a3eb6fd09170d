// Evaluation protocols: which test windows are scored. H3.6M `ltd8` is LearnTrajDep's 8 windows
// per action (find_indices_srnn), `hri256` is HisRepItself's 256 (find_indices_256); CMU draws 8
// windows per test file. All reproduce numpy's RandomState(1234567890) exactly (docs/models.md §7).
#pragma once

#include <string>
#include <vector>

#include "model/dataset.h"

namespace mocast::model {

enum class Protocol { Ltd8, Hri256 };
inline constexpr EnumNames<Protocol, 2> kProtocolNames{{"ltd8", "hri256"}};
static_assert(kProtocolNames.size() == std::size_t(Protocol::Hri256) + 1, "a name per Protocol");
inline std::string_view protocolName(Protocol p) {
  return kProtocolNames[p];
}

struct TestWindow {
  std::string action;
  int subaction = 0;  // H3.6M 1|2, CMU file number
  std::string file;
  int firstFrame = 0;  // first observed frame, at 25 Hz
  int sequence = 0;    // index into TestSet::sequences
};

struct TestSet {
  Dataset dataset = Dataset::H36m;
  Protocol protocol = Protocol::Ltd8;
  // Observed frames of each window (firstFrame on): a model that observes fewer sees the last of
  // them, so every model predicts the same frames (docs/models.md §12.5).
  int inputN = 10;
  int frameStep = motion::kDatasetFrameStep;  // every frameStep-th frame of the files
  double frameMs = 40.0;  // per frame as labelled: LTD's 40 at its step, the true spacing else
  std::vector<std::string> actions;     // actions with a full set of windows, in LTD's order
  std::vector<std::string> incomplete;  // actions left out because files are missing, or too short
  std::vector<std::string> tooShort;    // those of them whose files hold no window at frameStep
  std::vector<std::string> missingFiles;
  std::vector<TestWindow> windows;
  LoadedSplit split;  // the test sequences
};

// The numpy index draws, exposed for tests: first frames of the windows of one H3.6M action.
std::vector<int> h36mWindowStarts(int frames1, int frames2, int draws, int inputN);
std::vector<int> cmuWindowStarts(int frames, int inputN);

// H3.6M: subject 5 of `dataDir` (the folder holding S1, S5, ...). CMU: `dataDir`/test (no
// subject). The windows are drawn over every `frameStep`-th frame of the files (LTD's: 2).
Result<TestSet> buildTestSet(Dataset dataset, const std::string& dataDir, Protocol protocol,
                             int inputN, int outputN, int subject = 5,
                             int frameStep = motion::kDatasetFrameStep);

}  // namespace mocast::model
