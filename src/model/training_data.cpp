// Training sequences and windows (see training_data.h).
#include "model/training_data.h"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "model/bvh_collection.h"
#include "model/dataset.h"
#include "motion/node_mirror.h"

namespace mocast::model {

namespace fs = std::filesystem;

namespace {

NodeSequence toNodes(const motion::Positions& p, const motion::JointSet& set) {
  NodeSequence s;
  s.frames = p.frames;
  const int n = set.nodeCount();
  s.nodes.resize(size_t(p.frames) * n);
  for (int f = 0; f < p.frames; ++f)
    for (size_t k = 0; k < set.used.size(); ++k) {
      const float* q = p.at(f, set.used[k]);
      float* o = &s.nodes[size_t(f) * n + 3 * k];
      o[0] = q[0], o[1] = q[1], o[2] = q[2];
    }
  return s;
}

void addWindows(int sequence, int from, int to, int seqLen, int stride, std::vector<Window>& out) {
  for (int s = from; s + seqLen <= to; s += stride) out.push_back({sequence, s});
}

// The training and validation files of an H3.6M or CMU config, and notes on missing subjects.
void listDatasetFiles(const TrainConfig& c, FileListing& train, FileListing& validation,
                      std::vector<std::string>& notes) {
  if (c.dataset == Dataset::Cmu) {
    train = listCmu(c.dataDir, "train");
    return;
  }
  auto addSubjects = [&](const std::vector<int>& subjects, FileListing& into, const char* role) {
    for (int subject : subjects) {
      FileListing l = listH36m(c.dataDir, {subject});
      if (l.files.empty())
        notes.push_back(std::string(role) + "S" + std::to_string(subject) +
                        " is not in the data folder");
      into.files.insert(into.files.end(), l.files.begin(), l.files.end());
    }
  };
  addSubjects(c.trainSubjects, train, "");
  addSubjects(c.validationSubjects, validation, "validation subject ");
}

Status loadSequences(const FileListing& listing, const motion::JointSet& set, int frameStep,
                     TrainData& d) {
  for (const SequenceFile& f : listing.files) {
    MOCAST_ASSIGN_OR_RETURN(motion::Positions p, loadDatasetSequence(f.path, frameStep));
    d.sequences.push_back(toNodes(p, set));
  }
  return okStatus();
}

// Training (and validation) sequences of a BVH collection, through one joint map or by name.
Status loadBvhFiles(const TrainConfig& c, const std::vector<motion::JointMap>& maps,
                    const motion::JointSet& set, TrainData& d) {
  MOCAST_TRY(checkBvhSplits(c));
  MOCAST_ASSIGN_OR_RETURN(LoadedSplit train,
                          loadBvhSplit(c.dataDir, c.trainFiles, set, maps, c.jointMap, &d.mapUsed));
  for (const auto& p : train.sequences) d.sequences.push_back(toNodes(p, set));
  if (!c.validationFiles.empty()) {
    MOCAST_ASSIGN_OR_RETURN(LoadedSplit validation,
                            loadBvhSplit(c.dataDir, c.validationFiles, set, maps, d.mapUsed));
    for (const auto& p : validation.sequences) d.sequences.push_back(toNodes(p, set));
  }
  d.trainFiles = int(c.trainFiles.size());
  return okStatus();
}

// Windows over the training files; the end of each is held out for validation when no
// validation files are named (CMU: only when the config asks, as LTD validates nothing there).
void addHoldoutWindows(const TrainConfig& c, bool holdout, TrainData& d) {
  const int T = c.spec.seqLen();
  for (int i = 0; i < d.trainFiles; ++i) {
    int frames = d.sequences[i].frames;
    int cut = holdout ? int(frames * (1.0 - c.holdoutFraction)) : frames;
    addWindows(i, 0, cut, T, 1, d.train);
    if (holdout) addWindows(i, cut, frames, T, c.validationStride, d.validation);
  }
  if (!holdout) return;
  char buf[96];
  std::snprintf(buf, sizeof buf, "the last %.0f%% of each training file", c.holdoutFraction * 100);
  d.validationKind = buf;
  d.validationFiles = d.trainFiles;
}

void addNamedValidationWindows(const TrainConfig& c, TrainData& d) {
  d.validationFiles = int(d.sequences.size()) - d.trainFiles;
  for (int i = d.trainFiles; i < int(d.sequences.size()); ++i)
    addWindows(i, 0, d.sequences[i].frames, c.spec.seqLen(), c.validationStride, d.validation);
  if (c.dataset == Dataset::Bvh) {
    d.validationKind = "files";
    for (const std::string& f : c.validationFiles) d.validationKind += " " + f;
  } else {
    d.validationKind = "subjects";
    for (int s : c.validationSubjects) d.validationKind += " S" + std::to_string(s);
  }
}

// "mirror": each training file again, mirrored, with the same training windows over it.
Status addMirroredWindows(const TrainConfig& c, const motion::JointSet& set, TrainData& d) {
  Result<motion::NodeMirror> found = motion::nodeMirror(set);
  if (!found) {
    Error e = found.error();
    e.file = c.dataDir;  // the training files' joints are at fault
    return e;
  }
  const motion::NodeMirror& mirror = *found;
  const size_t windows = d.train.size();
  for (int i = 0; i < d.trainFiles; ++i) {
    const NodeSequence& original = d.sequences[size_t(i)];
    NodeSequence mirrored{std::vector<float>(original.nodes.size()), original.frames};
    motion::mirrorNodes(mirror, original.nodes.data(), original.frames, mirrored.nodes.data());
    d.sequences.push_back(std::move(mirrored));
  }
  const int firstMirrored = int(d.sequences.size()) - d.trainFiles;
  for (size_t w = 0; w < windows; ++w)
    d.train.push_back({firstMirrored + d.train[w].sequence, d.train[w].start});
  return okStatus();
}

// `s`'s first `frames` frames played at `speed` of their pace: frame k lies at time k · speed of
// the original, linearly between its two neighbours, so every pose is kept and the velocity scales
// by `speed`.
NodeSequence slowedDown(const NodeSequence& s, int frames, double speed, int n) {
  NodeSequence out;
  out.frames = int((frames - 1) / speed) + 1;
  out.nodes.resize(size_t(out.frames) * n);
  for (int k = 0; k < out.frames; ++k) {
    const double t = k * speed;
    const int lo = std::min(int(t), frames - 1), hi = std::min(lo + 1, frames - 1);
    const float f = float(t - lo);
    const float* a = &s.nodes[size_t(lo) * n];
    const float* b = &s.nodes[size_t(hi) * n];
    float* o = &out.nodes[size_t(k) * n];
    for (int i = 0; i < n; ++i) o[i] = a[i] + f * (b[i] - a[i]);
  }
  return out;
}

// "slowed": the training part of every sequence that has training windows (mirrored ones too),
// again at each speed, with every window over it. The held-out end is not slowed, so validation
// windows never overlap a training one.
void addSlowedWindows(const TrainConfig& c, int nodeCount, TrainData& d) {
  const int T = c.spec.seqLen();
  std::vector<int> trainedFrames(d.sequences.size(), 0);
  for (const Window& w : d.train)
    trainedFrames[size_t(w.sequence)] = std::max(trainedFrames[size_t(w.sequence)], w.start + T);
  for (double speed : c.slowed)
    for (size_t i = 0; i < trainedFrames.size(); ++i) {
      if (trainedFrames[i] == 0) continue;
      d.sequences.push_back(slowedDown(d.sequences[i], trainedFrames[i], speed, nodeCount));
      const int added = int(d.sequences.size()) - 1;
      addWindows(added, 0, d.sequences.back().frames, T, 1, d.train);
    }
}

}  // namespace

Status checkBvhSplits(const TrainConfig& c) {
  MOCAST_ASSIGN_OR_RETURN(std::vector<std::string> listed, listBvhFolder(c.dataDir));
  for (const auto* split : {&c.trainFiles, &c.validationFiles, &c.testFiles})
    for (const std::string& name : *split)
      if (std::find(listed.begin(), listed.end(), name) == listed.end())
        return makeError((fs::path(c.dataDir) / name).string(), 0, 0,
                         "a split names this file, which is not in data_dir",
                         "splits name .bvh files of data_dir, e.g. " + listed.front());
  return okStatus();
}

Result<TrainData> loadTrainData(const TrainConfig& c, const std::vector<motion::JointMap>& maps,
                                const motion::JointSet& set) {
  TrainData d;
  FileListing trainFiles, validationFiles;
  if (c.dataset == Dataset::Bvh) {
    MOCAST_TRY(loadBvhFiles(c, maps, set, d));
  } else {
    listDatasetFiles(c, trainFiles, validationFiles, d.notes);
    if (trainFiles.files.empty())
      return makeError(c.dataDir, 0, 0, "no training files found",
                       c.dataset == Dataset::H36m
                           ? "data_dir must hold S1/, S6/, ... with <action>_<n>.txt"
                           : "data_dir must hold train/<action>/<action>_<n>.txt");
    MOCAST_TRY(loadSequences(trainFiles, set, c.frameStep, d));
    d.trainFiles = int(trainFiles.files.size());
  }
  const bool namedValidation = !validationFiles.files.empty() || !c.validationFiles.empty();
  const bool holdoutAsked = c.dataset != Dataset::Cmu || c.source.contains("holdout_fraction");
  addHoldoutWindows(c, holdoutAsked && !namedValidation && c.holdoutFraction > 0, d);
  if (namedValidation) {
    if (c.dataset != Dataset::Bvh) MOCAST_TRY(loadSequences(validationFiles, set, c.frameStep, d));
    addNamedValidationWindows(c, d);
  } else if (d.validationKind.empty()) {
    d.validationKind = "none (the test protocol is reported instead)";
  }
  if (c.mirror) MOCAST_TRY(addMirroredWindows(c, set, d));
  if (!c.slowed.empty()) addSlowedWindows(c, set.nodeCount(), d);
  return d;
}

void fillBatch(const TrainData& d, const std::vector<Window>& windows, size_t from, int batch,
               int T, int n, float* out) {
  for (int b = 0; b < batch; ++b) {
    const Window& w = windows[from + b];
    const float* src = &d.sequences[w.sequence].nodes[size_t(w.start) * n];
    std::memcpy(out + size_t(b) * T * n, src, sizeof(float) * size_t(T) * n);
  }
}

}  // namespace mocast::model
