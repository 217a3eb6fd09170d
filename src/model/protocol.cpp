// Test-window selection (see protocol.h).
#include "model/protocol.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "model/numpy_random.h"

namespace mocast::model {

namespace {
constexpr std::uint32_t kSeed = 1234567890;
}

std::vector<int> h36mWindowStarts(int frames1, int frames2, int draws, int inputN) {
  NumpyRandomState rng(kSeed);
  std::vector<int> first, second;
  for (int i = 0; i < draws; ++i) {
    first.push_back(int(rng.randint(16, frames1 - 150)) + 50 - inputN);
    second.push_back(int(rng.randint(16, frames2 - 150)) + 50 - inputN);
  }
  first.insert(first.end(), second.begin(), second.end());
  return first;
}

namespace {

void leaveOutAction(TestSet& set, const std::string& action) {
  auto it = std::find(set.actions.begin(), set.actions.end(), action);
  if (it == set.actions.end()) return;
  set.actions.erase(it);
  set.incomplete.push_back(action);
  set.tooShort.push_back(action);
}

}  // namespace

std::vector<int> cmuWindowStarts(int frames, int inputN) {
  NumpyRandomState rng(kSeed);
  std::vector<int> out;
  for (int i = 0; i < 8; ++i) out.push_back(int(rng.randint(0, frames - 75)) + 50 - inputN);
  return out;
}

namespace {

// Subaction 1 and 2 of each complete action of `subject`, with the protocol's draws in each.
Status addH36mWindows(TestSet& set, const std::string& dataDir, int subject) {
  FileListing all = listH36m(dataDir, {subject});
  set.missingFiles = all.missing;
  std::map<std::string, std::map<int, size_t>> byAction;
  for (size_t i = 0; i < all.files.size(); ++i)
    byAction[all.files[i].action][all.files[i].subaction] = i;
  FileListing used;
  for (const std::string& a : h36mActions()) {
    auto it = byAction.find(a);
    if (it == byAction.end() || it->second.size() < 2) {
      set.incomplete.push_back(a);
      continue;
    }
    set.actions.push_back(a);
    used.files.push_back(all.files[it->second[1]]);
    used.files.push_back(all.files[it->second[2]]);
  }
  MOCAST_ASSIGN_OR_RETURN(auto split, loadSplit(used, set.frameStep));
  set.split = std::move(split);
  const int draws = set.protocol == Protocol::Ltd8 ? 4 : 128;
  for (size_t a = 0; a < set.actions.size(); ++a) {
    int s1 = int(2 * a), s2 = int(2 * a + 1);
    int n1 = set.split.sequences[s1].frames, n2 = set.split.sequences[s2].frames;
    if (n1 < 167 || n2 < 167)
      return makeError(used.files[s1].path, 0, 0, "sequence too short for the test protocol",
                       "the H3.6M protocol needs at least 167 frames at 25 Hz");
    std::vector<int> starts = h36mWindowStarts(n1, n2, draws, set.inputN);
    for (size_t k = 0; k < starts.size(); ++k) {
      int seq = k < size_t(draws) ? s1 : s2;
      set.windows.push_back(
          {set.actions[a], seq == s1 ? 1 : 2, used.files[seq].path, starts[k], seq});
    }
  }
  return okStatus();
}

// Eight draws in each CMU test file. The draws are over LTD's frames; at another step each window
// predicts from the same moment of the file, kept inside it (docs/models.md §7.2).
Status addCmuWindows(TestSet& set, const std::string& dataDir) {
  if (set.protocol != Protocol::Ltd8)
    return makeError("", 0, 0, "the hri256 protocol is defined for H3.6M only",
                     "use --protocol ltd8 for CMU");
  FileListing test = listCmu(dataDir, "test");
  set.missingFiles = test.missing;
  for (const std::string& a : cmuActions()) {
    bool found = false;
    for (const auto& f : test.files) found = found || f.action == a;
    (found ? set.actions : set.incomplete).push_back(a);
  }
  MOCAST_ASSIGN_OR_RETURN(auto split, loadSplit(test, set.frameStep));
  set.split = std::move(split);
  const int ltdStep = motion::kDatasetFrameStep, inputN = set.inputN, horizon = 25;
  for (size_t i = 0; i < set.split.sequences.size(); ++i) {
    const int n = set.split.sequences[i].frames;
    const int ltdFrames = (set.split.fileFrames[i] + ltdStep - 1) / ltdStep;
    if (ltdFrames <= 75)
      return makeError(test.files[i].path, 0, 0, "sequence too short for the CMU protocol",
                       "the CMU protocol needs more than 75 frames at 25 Hz");
    if (n < inputN + horizon) {  // at another step: its action is left out, as a missing one
      leaveOutAction(set, test.files[i].action);
      continue;
    }
    for (int predictFrom : cmuWindowStarts(ltdFrames, 0)) {
      if (set.frameStep != ltdStep)
        predictFrom = std::clamp(int(std::lround(predictFrom * double(ltdStep) / set.frameStep)),
                                 inputN, n - horizon);
      set.windows.push_back({test.files[i].action, test.files[i].subaction, test.files[i].path,
                             predictFrom - inputN, int(i)});
    }
  }
  return okStatus();
}

}  // namespace

Result<TestSet> buildTestSet(Dataset dataset, const std::string& dataDir, Protocol protocol,
                             int inputN, int outputN, int subject, int frameStep) {
  TestSet set;
  set.dataset = dataset;
  set.protocol = protocol;
  set.inputN = inputN;
  set.frameStep = frameStep;
  if (frameStep != motion::kDatasetFrameStep)
    set.frameMs =
        1000.0 * frameStep /
        motion::datasetFileHz(dataset == Dataset::Cmu ? motion::Format::Cmu : motion::Format::H36m);
  if (dataset == Dataset::H36m)
    MOCAST_TRY(addH36mWindows(set, dataDir, subject));
  else
    MOCAST_TRY(addCmuWindows(set, dataDir));
  (void)outputN;
  return set;
}

}  // namespace mocast::model
