// Training configuration parsing (see train_config.h). Unknown keys are errors, so a typo never
// silently trains the wrong model.
#include "model/train_config.h"

#include <filesystem>
#include <set>

#include "base/file_io.h"
#include "motion/joint_set.h"

namespace mocast::model {

namespace fs = std::filesystem;

Result<TrainConfig> trainConfigFromJson(const nlohmann::json& j, const std::string& path,
                                        const std::string& baseDir) {
  auto bad = [&](const std::string& key, const std::string& what) {
    return makeError(path, 0, 0, "config '" + key + "' " + what,
                     "see configs/train/*.json for examples");
  };
  if (!j.is_object()) return bad("(top level)", "must be a JSON object");
  static const std::set<std::string> kKeys = {"name",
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
                                              "validation_stride",
                                              "half_weights",
                                              "comment"};
  static const std::set<std::string> kBvhKeys = {"joint_set", "joint_map", "train_files",
                                                 "validation_files", "test_files"};
  for (auto it = j.begin(); it != j.end(); ++it)
    if (!kKeys.count(it.key()) && !kBvhKeys.count(it.key()))
      return bad(it.key(), "is not a known setting");
  TrainConfig c;
  c.source = j;
  try {
    c.name = j.value("name", std::string());
    std::optional<Arch> arch = parseTrainableArch(j.value("arch", std::string("ltd")));
    if (!arch) return bad("arch", "must be ltd or dense");
    c.spec.arch = *arch;
    const std::string dataset = j.value("dataset", std::string("h36m"));
    std::optional<Dataset> parsedDataset = kDatasetNames.parse(dataset);
    if (!parsedDataset) return bad("dataset", "must be " + kDatasetNames.choices());
    c.dataset = *parsedDataset;
    const bool bvh = c.dataset == Dataset::Bvh;
    for (const std::string& key : kBvhKeys)
      if (!bvh && j.contains(key)) return bad(key, "is for \"dataset\": \"bvh\" only");
    c.spec.jointSet = bvh                          ? j.value("joint_set", std::string("h36m-22"))
                      : c.dataset == Dataset::H36m ? "h36m-22"
                                                   : "cmu-25";
    // "collection": the first training file's own joints (motion/own_joints.h); its node count
    // is known once that file is read (the trainer fills it in).
    const bool own = bvh && c.spec.jointSet == motion::kCollectionJointSet;
    if (!own && !motion::findJointSet(c.spec.jointSet))
      return bad("joint_set", bvh ? "must be h36m-22, cmu-25 or collection (the files' own joints)"
                                  : "must be h36m-22 or cmu-25");
    if (own && j.contains("joint_map"))
      return bad("joint_map",
                 "is for the shipped joint sets; \"joint_set\": \"collection\" uses the files' "
                 "own joints, matched by name");
    if (j.contains("preset")) {
      std::string presetDataset, set = c.spec.jointSet;
      if (!applyPreset(j["preset"].get<std::string>(), c.spec, &presetDataset))
        return bad("preset", "must be h36m-3d-10-10, h36m-3d-10-25 or cmu-3d-10-25");
      if (own)
        c.spec.jointSet = set;  // the preset gives the window and the DCT only
      else if (bvh && c.spec.jointSet != set)
        return bad("preset", "is for " + c.spec.jointSet + ", not " + set);
      if (!bvh && presetDataset != dataset)
        return bad("preset", "is for " + presetDataset + ", not " + dataset);
    }
    c.jointMap = j.value("joint_map", c.jointMap);
    c.trainFiles = j.value("train_files", c.trainFiles);
    c.validationFiles = j.value("validation_files", c.validationFiles);
    c.testFiles = j.value("test_files", c.testFiles);
    c.spec.nodeCount = own ? 0 : motion::findJointSet(c.spec.jointSet)->nodeCount();
    c.spec.inputN = j.value("input_n", c.spec.inputN);
    c.spec.outputN = j.value("output_n", c.spec.outputN);
    c.spec.dctN = j.value("dct_n", c.spec.dctN);
    c.spec.hidden = j.value("hidden", c.spec.hidden);
    c.spec.numStage = j.value("num_stage", c.spec.numStage);
    c.spec.dropout = j.value("dropout", c.spec.dropout);
    std::optional<DenseFirstLayer> first =
        kDenseFirstLayerNames.parse(j.value("first_layer", std::string("bottleneck")));
    if (!first) return bad("first_layer", "must be " + kDenseFirstLayerNames.choices());
    c.spec.firstLayer = *first;
    c.spec.growth = j.value("growth", c.spec.growth);
    c.spec.leakySlope = j.value("leaky_slope", c.spec.leakySlope);
    c.lr = j.value("lr", c.lr);
    c.lrDecayEvery = j.value("lr_decay_every", c.lrDecayEvery);
    c.lrGamma = j.value("lr_gamma", c.lrGamma);
    c.maxNorm = j.value("max_norm", c.maxNorm);
    c.weightDecay = j.value("weight_decay", c.weightDecay);
    std::string attInit = j.value("att_init", std::string("uniform"));
    if (attInit != "uniform" && attInit != "identity")
      return bad("att_init", "must be uniform or identity");
    c.attIdentityInit = attInit == "identity";
    c.batchSize = j.value("batch_size", c.batchSize);
    c.epochs = j.value("epochs", c.epochs);
    c.seed = j.value("seed", c.seed);
    c.threads = j.value("threads", c.threads);
    c.trainSubjects = j.value("train_subjects", c.trainSubjects);
    c.validationSubjects = j.value("validation_subjects", c.validationSubjects);
    c.testSubject = j.value("test_subject", c.testSubject);
    c.holdoutFraction = j.value("holdout_fraction", c.holdoutFraction);
    c.maxTrainWindows = j.value("max_train_windows", c.maxTrainWindows);
    c.validationStride = j.value("validation_stride", c.validationStride);
    c.halfWeights = j.value("half_weights", c.halfWeights);
    std::string dataDir = j.value("data_dir", std::string());
    if (dataDir.empty()) return bad("data_dir", "is missing");
    c.dataDir = fs::path(dataDir).is_absolute()
                    ? dataDir
                    : (fs::path(baseDir) / dataDir).lexically_normal().string();
  } catch (const nlohmann::json::exception& e) {
    return makeError(path, 0, 0, std::string("config has a value of the wrong type: ") + e.what(),
                     "numbers are numbers, names are strings; see configs/train/*.json");
  }
  if (c.name.empty()) return bad("name", "is missing");
  if (c.spec.dctN < 1 || c.spec.dctN > c.spec.seqLen())
    return bad("dct_n", "must be 1 to input_n + output_n");
  if (c.spec.inputN < 1 || c.spec.outputN < 1) return bad("input_n/output_n", "must be at least 1");
  if (c.batchSize < 2) return bad("batch_size", "must be at least 2 (BatchNorm needs two samples)");
  if (c.epochs < 1) return bad("epochs", "must be at least 1");
  if (c.threads < 1 || c.threads > 256) return bad("threads", "must be 1 to 256");
  if (c.lr <= 0) return bad("lr", "must be positive");
  if (c.weightDecay < 0) return bad("weight_decay", "must be 0 or more");
  if (c.holdoutFraction < 0 || c.holdoutFraction >= 1)
    return bad("holdout_fraction", "must be in [0, 1)");
  if (c.validationStride < 1) return bad("validation_stride", "must be at least 1");
  if (c.dataset == Dataset::Bvh) {
    if (c.trainFiles.empty())
      return bad("train_files", "must name at least one .bvh file in data_dir");
    if (c.testFiles.empty())
      return bad("test_files", "must name at least one .bvh file in data_dir");
    std::set<std::string> train(c.trainFiles.begin(), c.trainFiles.end());
    for (const auto& f : c.testFiles)
      if (train.count(f))
        return bad("test_files", "names " + f + ", which is also a training file");
    for (const auto& f : c.validationFiles)
      if (train.count(f))
        return bad("validation_files", "names " + f + ", which is also a training file");
  }
  return c;
}

Result<TrainConfig> readTrainConfig(const std::string& path) {
  MOCAST_ASSIGN_OR_RETURN(auto text, readWholeFile(path, 16 << 20));
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    return makeError(path, 0, int(e.byte), std::string("config is not valid JSON: ") + e.what(),
                     "check for a missing comma or quote near that position");
  }
  std::string base = fs::path(path).has_parent_path() ? fs::path(path).parent_path().string() : ".";
  return trainConfigFromJson(j, path, base);
}

}  // namespace mocast::model
