// Training configuration parsing (see train_config.h). Unknown keys are errors, so a typo never
// silently trains the wrong model.
#include "model/train_config.h"

#include <filesystem>
#include <set>

#include "base/file_io.h"
#include "base/json_text.h"
#include "motion/joint_set.h"

namespace mocast::model {

namespace fs = std::filesystem;

namespace {

// Every key a config may hold, and those only a BVH collection's may.
const std::set<std::string> kKeys = {"name",
                                     "arch",
                                     "preset",
                                     "dataset",
                                     "data_dir",
                                     "input_n",
                                     "output_n",
                                     "dct_n",
                                     "hidden",
                                     "num_stage",
                                     "dropout",
                                     "first_layer",
                                     "growth",
                                     "leaky_slope",
                                     "lr",
                                     "lr_decay_every",
                                     "lr_gamma",
                                     "max_norm",
                                     "weight_decay",
                                     "weight_average_decay",
                                     "att_init",
                                     "batch_size",
                                     "epochs",
                                     "seed",
                                     "threads",
                                     "train_subjects",
                                     "validation_subjects",
                                     "test_subject",
                                     "holdout_fraction",
                                     "max_train_windows",
                                     "mirror",
                                     "slowed",
                                     "frame_step",
                                     "validation_stride",
                                     "half_weights",
                                     "init_weights",
                                     "padding",
                                     "comment"};
const std::set<std::string> kBvhKeys = {"joint_set", "joint_map", "train_files", "validation_files",
                                        "test_files"};

// Reads one config in steps: keys, the model, the schedule, the data, then the checks across
// them. nlohmann's type errors are caught once, around the reading steps.
class ConfigReader {
 public:
  ConfigReader(const nlohmann::json& j, const std::string& path, const std::string& baseDir,
               std::string_view text)
      : j_(j), path_(path), baseDir_(baseDir), text_(text) {}
  Result<TrainConfig> read();

 private:
  std::string relativeToConfig(const std::string& path) const {
    return fs::path(path).is_absolute() ? path
                                        : (fs::path(baseDir_) / path).lexically_normal().string();
  }
  // At the key's line where the config's text is known (a file, not a checkpoint's record).
  Error bad(const std::string& key, const std::string& what) const {
    const TextPlace at = placeOfKey(text_, key.substr(key.rfind('.') + 1));
    return makeError(path_, at.line, at.col, "config '" + key + "' " + what,
                     "see configs/train/*.json for examples");
  }
  Status checkKeys() const;
  Status readModel();
  Status readJointSet();
  Status readPreset();
  Status readSchedule();
  Status readData();
  Status checkValues() const;

  const nlohmann::json& j_;
  const std::string& path_;
  const std::string& baseDir_;
  std::string_view text_;  // the file as written, for the places of refused keys
  TrainConfig c_;
  bool ownJoints_ = false;  // "joint_set": "collection"
};

Status ConfigReader::checkKeys() const {
  if (!j_.is_object()) return bad("(top level)", "must be a JSON object");
  for (auto it = j_.begin(); it != j_.end(); ++it)
    if (!kKeys.count(it.key()) && !kBvhKeys.count(it.key()))
      return bad(it.key(), "is not a known setting");
  return okStatus();
}

// The architecture, the dataset and the joint set, the window and the layer sizes.
Status ConfigReader::readModel() {
  c_.name = j_.value("name", std::string());
  std::optional<Arch> arch = parseTrainableArch(j_.value("arch", std::string("ltd")));
  if (!arch || *arch == Arch::Simlpe)
    return bad("arch", arch ? "is simlpe, which mocast imports (import-pytorch --arch simlpe) and "
                              "does not train"
                            : "must be ltd or dense");
  c_.spec.arch = *arch;
  std::optional<Dataset> dataset = kDatasetNames.parse(j_.value("dataset", std::string("h36m")));
  if (!dataset) return bad("dataset", "must be " + kDatasetNames.choices());
  c_.dataset = *dataset;
  MOCAST_TRY(readJointSet());
  MOCAST_TRY(readPreset());
  c_.spec.nodeCount = ownJoints_ ? 0 : motion::findJointSet(c_.spec.jointSet)->nodeCount();
  c_.spec.inputN = j_.value("input_n", c_.spec.inputN);
  c_.spec.outputN = j_.value("output_n", c_.spec.outputN);
  c_.spec.dctN = j_.value("dct_n", c_.spec.dctN);
  c_.spec.hidden = j_.value("hidden", c_.spec.hidden);
  c_.spec.numStage = j_.value("num_stage", c_.spec.numStage);
  c_.spec.dropout = j_.value("dropout", c_.spec.dropout);
  std::optional<DenseFirstLayer> first =
      kDenseFirstLayerNames.parse(j_.value("first_layer", std::string("bottleneck")));
  if (!first) return bad("first_layer", "must be " + kDenseFirstLayerNames.choices());
  c_.spec.firstLayer = *first;
  c_.spec.growth = j_.value("growth", c_.spec.growth);
  c_.spec.leakySlope = j_.value("leaky_slope", c_.spec.leakySlope);
  std::optional<ObservedPadding> padding =
      kObservedPaddingNames.parse(j_.value("padding", std::string("last-frame")));
  if (!padding) return bad("padding", "must be " + kObservedPaddingNames.choices());
  c_.spec.padding = *padding;
  return okStatus();
}

Status ConfigReader::readJointSet() {
  const bool bvh = c_.dataset == Dataset::Bvh;
  for (const std::string& key : kBvhKeys)
    if (!bvh && j_.contains(key)) return bad(key, "is for \"dataset\": \"bvh\" only");
  c_.spec.jointSet = bvh                           ? j_.value("joint_set", std::string("h36m-22"))
                     : c_.dataset == Dataset::H36m ? "h36m-22"
                                                   : "cmu-25";
  // "collection": the first training file's own joints (motion/own_joints.h); its node count is
  // known once that file is read (the trainer fills it in).
  ownJoints_ = bvh && c_.spec.jointSet == motion::kCollectionJointSet;
  if (!ownJoints_ && !motion::findJointSet(c_.spec.jointSet))
    return bad("joint_set", bvh ? "must be h36m-22, cmu-25 or collection (the files' own joints)"
                                : "must be h36m-22 or cmu-25");
  if (ownJoints_ && j_.contains("joint_map"))
    return bad("joint_map",
               "is for the shipped joint sets; \"joint_set\": \"collection\" uses the files' "
               "own joints, matched by name");
  return okStatus();
}

// A preset gives the window and the DCT; it must be one for the config's dataset and set.
Status ConfigReader::readPreset() {
  if (!j_.contains("preset")) return okStatus();
  const bool bvh = c_.dataset == Dataset::Bvh;
  const std::string dataset(datasetName(c_.dataset));
  std::string presetDataset, set = c_.spec.jointSet;
  if (!applyPreset(j_["preset"].get<std::string>(), c_.spec, &presetDataset))
    return bad("preset", "must be " + presetChoices());
  if (ownJoints_)
    c_.spec.jointSet = set;
  else if (bvh && c_.spec.jointSet != set)
    return bad("preset", "is for " + c_.spec.jointSet + ", not " + set);
  if (!bvh && presetDataset != dataset)
    return bad("preset", "is for " + presetDataset + ", not " + dataset);
  return okStatus();
}

Status ConfigReader::readSchedule() {
  c_.lr = j_.value("lr", c_.lr);
  c_.lrDecayEvery = j_.value("lr_decay_every", c_.lrDecayEvery);
  c_.lrGamma = j_.value("lr_gamma", c_.lrGamma);
  c_.maxNorm = j_.value("max_norm", c_.maxNorm);
  c_.weightDecay = j_.value("weight_decay", c_.weightDecay);
  c_.weightAverageDecay = j_.value("weight_average_decay", c_.weightAverageDecay);
  std::string attInit = j_.value("att_init", std::string("uniform"));
  if (attInit != "uniform" && attInit != "identity")
    return bad("att_init", "must be uniform or identity");
  c_.attIdentityInit = attInit == "identity";
  c_.batchSize = j_.value("batch_size", c_.batchSize);
  c_.epochs = j_.value("epochs", c_.epochs);
  c_.seed = j_.value("seed", c_.seed);
  c_.threads = j_.value("threads", c_.threads);
  c_.halfWeights = j_.value("half_weights", c_.halfWeights);
  return okStatus();
}

// Where the data is and how it splits: subjects (H3.6M), files (BVH), hold-out and sampling.
Status ConfigReader::readData() {
  c_.jointMap = j_.value("joint_map", c_.jointMap);
  c_.trainFiles = j_.value("train_files", c_.trainFiles);
  c_.validationFiles = j_.value("validation_files", c_.validationFiles);
  c_.testFiles = j_.value("test_files", c_.testFiles);
  c_.trainSubjects = j_.value("train_subjects", c_.trainSubjects);
  c_.validationSubjects = j_.value("validation_subjects", c_.validationSubjects);
  c_.testSubject = j_.value("test_subject", c_.testSubject);
  c_.holdoutFraction = j_.value("holdout_fraction", c_.holdoutFraction);
  c_.maxTrainWindows = j_.value("max_train_windows", c_.maxTrainWindows);
  c_.mirror = j_.value("mirror", c_.mirror);
  c_.slowed = j_.value("slowed", c_.slowed);
  c_.frameStep = j_.value("frame_step", c_.frameStep);
  c_.validationStride = j_.value("validation_stride", c_.validationStride);
  std::string dataDir = j_.value("data_dir", std::string());
  if (dataDir.empty()) return bad("data_dir", "is missing");
  c_.dataDir = relativeToConfig(dataDir);
  if (std::string init = j_.value("init_weights", std::string()); !init.empty())
    c_.initWeights = relativeToConfig(init);
  return okStatus();
}

Status ConfigReader::checkValues() const {
  const TrainConfig& c = c_;
  if (c.name.empty()) return bad("name", "is missing");
  if (c.spec.dctN < 1 || c.spec.dctN > c.spec.seqLen())
    return bad("dct_n", "must be 1 to input_n + output_n");
  if (c.spec.inputN < 1 || c.spec.outputN < 1) return bad("input_n/output_n", "must be at least 1");
  if (c.batchSize < 2) return bad("batch_size", "must be at least 2 (BatchNorm needs two samples)");
  if (c.epochs < 1) return bad("epochs", "must be at least 1");
  if (c.threads < 1 || c.threads > 256) return bad("threads", "must be 1 to 256");
  if (c.lr <= 0) return bad("lr", "must be positive");
  if (c.weightDecay < 0) return bad("weight_decay", "must be 0 or more");
  if (c.weightAverageDecay < 0 || c.weightAverageDecay >= 1)
    return bad("weight_average_decay", "must be in [0, 1)");
  if (c.holdoutFraction < 0 || c.holdoutFraction >= 1)
    return bad("holdout_fraction", "must be in [0, 1)");
  if (c.validationStride < 1) return bad("validation_stride", "must be at least 1");
  if (c.frameStep < 1 || c.frameStep > 12) return bad("frame_step", "must be 1 to 12");
  for (double speed : c.slowed)
    if (!(speed >= 0.1 && speed < 1))
      return bad("slowed", "lists fractions of the speed from 0.1 up to (not including) 1");
  if (c.dataset != Dataset::Bvh) return okStatus();
  if (c.frameStep != motion::kDatasetFrameStep)
    return bad("frame_step", "applies to the H3.6M and CMU files; BVH clips are resampled");
  if (c.trainFiles.empty())
    return bad("train_files", "must name at least one .bvh file in data_dir");
  if (c.testFiles.empty()) return bad("test_files", "must name at least one .bvh file in data_dir");
  std::set<std::string> train(c.trainFiles.begin(), c.trainFiles.end());
  for (const auto& f : c.testFiles)
    if (train.count(f)) return bad("test_files", "names " + f + ", which is also a training file");
  for (const auto& f : c.validationFiles)
    if (train.count(f))
      return bad("validation_files", "names " + f + ", which is also a training file");
  return okStatus();
}

Result<TrainConfig> ConfigReader::read() {
  MOCAST_TRY(checkKeys());
  c_.source = j_;
  try {
    MOCAST_TRY(readModel());
    MOCAST_TRY(readSchedule());
    MOCAST_TRY(readData());
  } catch (const nlohmann::json::exception& e) {
    return makeError(path_, 0, 0, std::string("config has a value of the wrong type: ") + e.what(),
                     "numbers are numbers, names are strings; see configs/train/*.json");
  }
  MOCAST_TRY(checkValues());
  return c_;
}

}  // namespace

Result<TrainConfig> trainConfigFromJson(const nlohmann::json& j, const std::string& path,
                                        const std::string& baseDir, std::string_view text) {
  return ConfigReader(j, path, baseDir, text).read();
}

Result<TrainConfig> readTrainConfig(const std::string& path) {
  MOCAST_ASSIGN_OR_RETURN(auto text, readWholeFile(path, 16 << 20));
  MOCAST_ASSIGN_OR_RETURN(
      auto j, parseJsonText(path, text, "the config", "check for a missing comma or quote there"));
  std::string base = fs::path(path).has_parent_path() ? fs::path(path).parent_path().string() : ".";
  return trainConfigFromJson(j, path, base, text);
}

}  // namespace mocast::model
