// `mocast train` (see trainer.h): a Trainer whose steps are named after what they do. Adam at
// 5e-4, ×0.96 every 2 epochs, gradient-norm clip 1, the loss over all window frames on the used
// joints (docs/models.md §4.2–§4.4).
//
// [SECTION] helpers
// [SECTION] the trainer: config, data, model, resume
// [SECTION] the trainer: epoch, validate, test, write
#include "model/trainer.h"

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <sstream>

#include <torch/torch.h>

#include "base/file_io.h"
#include "base/json_text.h"
#include "base/user_error.h"
#include "model/bvh_collection.h"
#include "model/evaluate.h"
#include "model/gcn_predictor.h"
#include "model/protocol.h"
#include "model/train_config.h"
#include "model/train_progress.h"
#include "model/training_data.h"
#include "model/weight_average.h"
#include "motion/joint_set.h"

namespace mocast::model {

namespace fs = std::filesystem;

// [SECTION] helpers ------------------------------------------------------------------------------

namespace {

std::atomic<bool> gInterrupted{false};
extern "C" void onInterrupt(int) {
  gInterrupted = true;
}

// LTD's mpjpe_error_p3d: mean over batch, frames and used joints of the L2 distance.
torch::Tensor trajectoryLoss(const torch::Tensor& predicted, const torch::Tensor& target) {
  auto diff = (predicted - target).reshape({predicted.size(0), predicted.size(1), -1, 3});
  return diff.norm(2, 3).mean();
}

std::string gitRevision() {
  std::FILE* p = popen("git rev-parse --short HEAD 2>/dev/null", "r");
  if (!p) return "unknown";
  char buf[64] = {0};
  bool got = std::fgets(buf, sizeof buf, p) != nullptr;
  pclose(p);
  std::string s = got ? buf : "unknown";
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
  return s.empty() ? "unknown" : s;
}

nlohmann::json tableToJson(const EvalTable& t) {
  nlohmann::json rows = nlohmann::json::array();
  for (const EvalRow& r : t.rows) {
    nlohmann::json values = nlohmann::json::array();
    for (const auto& v : r.mpjpe)
      values.push_back(v ? nlohmann::json(*v) : nlohmann::json(nullptr));
    rows.push_back(
        {{"model", r.model}, {"action", r.action}, {"mpjpe_mm", values}, {"windows", r.windows}});
  }
  return {{"protocol", protocolName(t.protocol)},
          {"horizons_ms", t.horizonsMs},
          {"rows", rows},
          {"incomplete_actions", t.incomplete}};
}

// runs/NAME → runs/NAME-best: the lowest-validation epoch, which LTD keeps. A sibling, because
// each epoch's write replaces DIR whole.
std::string bestCheckpointFolder(const std::string& outDir) {
  std::string dir = fs::path(outDir).lexically_normal().string();
  while (dir.size() > 1 && dir.back() == '/') dir.pop_back();
  return dir + "-best";
}

// Beside weights.pt in a run folder whose weights.pt is the average (weight_average.h).
constexpr const char* kTrainingWeightsFile = "training_weights.pt";

bool isAdjacency(const std::string& parameterName) {
  return parameterName == "att" || fs::path(parameterName).extension() == ".att";
}

// What one epoch measured.
struct EpochResult {
  double trainLossMm = 0;
  std::optional<double> validationMm;
  EvalTable test;
  double seconds = 0;
};

// Restores the signal handlers when training ends, however it ends.
class InterruptScope {
 public:
  InterruptScope() : previous_(std::signal(SIGINT, onInterrupt)) {
    std::signal(SIGTERM, onInterrupt);
    gInterrupted = false;
  }
  ~InterruptScope() {
    std::signal(SIGINT, previous_);
    std::signal(SIGTERM, SIG_DFL);
  }

 private:
  void (*previous_)(int);
};

class Trainer {
 public:
  explicit Trainer(const TrainRequest& request) : request_(request), revision_(gitRevision()) {}
  Result<TrainOutcome> run();

 private:
  Status readConfig();
  Status readResumeState();
  Status chooseJointSet();
  Status loadData();
  void makeModel();
  Status resume();
  Status initFromCheckpoint();
  void printSummary() const;
  double trainEpoch(int epoch);
  std::optional<double> validate();
  EvalTable test();
  nlohmann::json epochRecord(int epoch, const EpochResult& r) const;
  void printEpoch(int epoch, const EpochResult& r, const nlohmann::json& record) const;
  CheckpointMeta checkpointMeta(int epoch, const EpochResult& r,
                                const nlohmann::json& record) const;
  Status write(int epoch, const EpochResult& r, const nlohmann::json& record,
               const std::string& trainingWeights);
  Status startWeightAverage();

  const TrainRequest& request_;
  // The revision of the tree when training starts: the code that runs (HEAD may move on while
  // a long run goes, and its later epochs would otherwise name commits that never trained it).
  const std::string revision_;
  TrainConfig config_;
  std::string configDir_;  // relative paths in the config are taken from here
  std::string resumeDir_, outDir_;
  nlohmann::json resumeState_;
  motion::JointSet set_;
  std::vector<motion::JointMap> maps_;
  TrainData data_;
  std::optional<TestSet> testSet_;
  std::shared_ptr<GcnNet> net_;
  std::unique_ptr<torch::optim::Adam> optimizer_;
  std::unique_ptr<WeightAverage> average_;  // "weight_average_decay" > 0
  DctBasis dct_;
  PredictorInfo info_;
  int firstEpoch_ = 0;
  double lr_ = 0;
  double wallBefore_ = 0;
  double bestValidation_ = 1e30;  // the -best checkpoint's validation error
  double lastEpochSeconds_ = 0;
  nlohmann::json history_ = nlohmann::json::array();
};

}  // namespace

// [SECTION] the trainer: config, data, model, resume ---------------------------------------------

namespace {

// The config file, or the one recorded in the checkpoint being resumed; flags override it.
Status Trainer::readConfig() {
  resumeDir_ = request_.resumeDir.empty() ? "" : resolveCheckpointFolder(request_.resumeDir);
  if (!request_.configPath.empty()) {
    MOCAST_ASSIGN_OR_RETURN(config_, readTrainConfig(request_.configPath));
    configDir_ = fs::absolute(fs::path(request_.configPath)).parent_path().string();
  } else if (!resumeDir_.empty()) {
    MOCAST_ASSIGN_OR_RETURN(CheckpointMeta meta, readMeta(resumeDir_));
    if (!meta.training.contains("config") || !meta.training.contains("config_dir") ||
        !meta.training["config_dir"].is_string())
      return makeError(resumeDir_ + "/meta.json", 0, 0,
                       "this checkpoint records no training config", "pass --config too");
    configDir_ = meta.training["config_dir"].get<std::string>();
    MOCAST_ASSIGN_OR_RETURN(config_, trainConfigFromJson(meta.training["config"],
                                                         resumeDir_ + "/meta.json", configDir_));
  } else {
    return usageError("mocast train needs --config or --resume",
                      "mocast train --config configs/train/NAME.json");
  }
  if (request_.epochs > 0) config_.epochs = request_.epochs;
  if (request_.threads > 0) config_.threads = request_.threads;
  outDir_ = !request_.outDir.empty() ? request_.outDir
            : !resumeDir_.empty()    ? request_.resumeDir
                                     : "runs/" + config_.name;
  return readResumeState();
}

Status Trainer::readResumeState() {
  if (resumeDir_.empty()) return okStatus();
  MOCAST_ASSIGN_OR_RETURN(std::string text,
                          readWholeFile(resumeDir_ + "/train_state.json", 64 << 20));
  MOCAST_ASSIGN_OR_RETURN(resumeState_,
                          parseJsonText(resumeDir_ + "/train_state.json", text, "train_state.json",
                                        "resume from an intact checkpoint"));
  return okStatus();
}

// A shipped set, or a collection's own: the first training file's joints.
Status Trainer::chooseJointSet() {
  if (config_.spec.jointSet != motion::kCollectionJointSet) {
    set_ = *motion::findJointSet(config_.spec.jointSet);
    return okStatus();
  }
  MOCAST_TRY(checkBvhSplits(config_));
  MOCAST_ASSIGN_OR_RETURN(set_, collectionJointSet(config_.dataDir, config_.trainFiles.front()));
  config_.spec.nodeCount = set_.nodeCount();
  return okStatus();
}

// The training and validation windows, and the test set the epochs are scored on.
Status Trainer::loadData() {
  std::fprintf(stderr, "loading %s data from %s ...\n",
               std::string(datasetName(config_.dataset)).c_str(), config_.dataDir.c_str());
  if (config_.dataset == Dataset::Bvh) {
    const std::string dir =
        request_.jointMapsDir.empty() ? "configs/jointmaps" : request_.jointMapsDir;
    MOCAST_ASSIGN_OR_RETURN(maps_, motion::loadJointMaps(dir));
  }
  MOCAST_ASSIGN_OR_RETURN(data_, loadTrainData(config_, maps_, set_));
  for (const std::string& note : data_.notes) std::fprintf(stderr, "note: %s\n", note.c_str());
  if (set_.own)
    std::fprintf(stderr,
                 "joint set: the collection's own %d joints below %s (%zu predicted), matched by "
                 "name\n",
                 set_.skeletonJoints, set_.own->joints.front().name.c_str(), set_.used.size());
  else if (!data_.mapUsed.empty())
    std::fprintf(stderr, "joint map: %s\n", data_.mapUsed.c_str());
  const ModelSpec& s = config_.spec;
  auto testSet = config_.dataset == Dataset::H36m
                     ? buildTestSet(Dataset::H36m, config_.dataDir, Protocol::Ltd8, s.inputN,
                                    s.outputN, config_.testSubject, config_.frameStep)
                 : config_.dataset == Dataset::Cmu
                     ? buildTestSet(Dataset::Cmu, config_.dataDir, Protocol::Ltd8, s.inputN,
                                    s.outputN, 0, config_.frameStep)
                     : buildBvhTestSet(config_.dataDir, config_.testFiles, set_, maps_,
                                       data_.mapUsed, s.inputN);
  if (!testSet) return testSet.error();
  testSet_ = std::move(*testSet);
  return okStatus();
}

// The net from the seed (the adjacencies from the identity if asked) and its optimizer.
void Trainer::makeModel() {
  net_ = makeNet(config_.spec);
  net_->seeds.step = config_.seed;
  if (config_.attIdentityInit) {
    torch::NoGradGuard guard;
    for (auto& p : net_->named_parameters())
      if (isAdjacency(p.key())) p.value().add_(torch::eye(p.value().size(0)));
  }
  optimizer_ = std::make_unique<torch::optim::Adam>(
      net_->parameters(), torch::optim::AdamOptions(config_.lr).weight_decay(config_.weightDecay));
  lr_ = config_.lr;
  dct_ = DctBasis::make(config_.spec.seqLen(), config_.spec.dctN);
  info_.name = config_.name;
  info_.spec = config_.spec;
  info_.jointSet = set_;
  // BVH collections are sampled at the rate prediction feeds the set's models (MappedMotion);
  // dataset frames are labelled 40 ms apart at LTD's step, at their true rate at another.
  info_.frameStep = config_.frameStep;
  const bool labelled =
      config_.dataset != Dataset::Bvh && config_.frameStep == motion::kDatasetFrameStep;
  info_.fps = labelled ? 25.0 : motion::trainingFramesHz(set_, config_.frameStep);
}

// Weights, optimizer state and the schedule where the resumed run stopped; a new run that
// fine-tunes starts from its init_weights checkpoint instead.
Status Trainer::resume() {
  if (resumeDir_.empty()) return initFromCheckpoint();
  // With an average, weights.pt holds the average and training_weights.pt what training moves.
  const std::string live =
      resumeDir_ + "/" + (config_.weightAverageDecay > 0 ? kTrainingWeightsFile : "weights.pt");
  MOCAST_ASSIGN_OR_RETURN(auto weights, readStateDict(live));
  MOCAST_TRY(applyStateDict(*net_, weights, live));
  try {
    torch::serialize::InputArchive archive;
    archive.load_from(resumeDir_ + "/optimizer.pt");
    optimizer_->load(archive);
    firstEpoch_ = resumeState_.at("epochs_done").get<int>();
    lr_ = resumeState_.at("lr").get<double>();
    net_->seeds.step = resumeState_.at("dropout_seed").get<std::uint64_t>();
    wallBefore_ = resumeState_.value("wall_time_s", 0.0);
    bestValidation_ = resumeState_.value("best_validation_mm", bestValidation_);
    history_ = resumeState_.value("history", nlohmann::json::array());
  } catch (const std::exception& e) {
    return makeError(resumeDir_, 0, 0, std::string("cannot resume: ") + e.what(),
                     "resume from a folder written by mocast train");
  }
  for (auto& group : optimizer_->param_groups())
    static_cast<torch::optim::AdamOptions&>(group.options()).lr(lr_);
  std::fprintf(stderr, "resuming after epoch %d (lr %.6g)\n", firstEpoch_, lr_);
  return okStatus();
}

// The average starts from the weights training starts from, or from the resumed run's.
Status Trainer::startWeightAverage() {
  if (config_.weightAverageDecay <= 0) return okStatus();
  average_ = std::make_unique<WeightAverage>(*net_, config_.weightAverageDecay);
  if (resumeDir_.empty()) return okStatus();
  AveragedWeightsScope averaged(average_.get());
  MOCAST_ASSIGN_OR_RETURN(auto weights, readStateDict(resumeDir_ + "/weights.pt"));
  MOCAST_TRY(applyStateDict(*net_, weights, resumeDir_ + "/weights.pt"));
  average_->setSteps(resumeState_.value("weight_average_steps", 0LL));
  return okStatus();
}

Status Trainer::initFromCheckpoint() {
  if (config_.initWeights.empty()) return okStatus();
  const std::string dir = resolveCheckpointFolder(config_.initWeights);
  MOCAST_ASSIGN_OR_RETURN(CheckpointMeta meta, readMeta(dir));
  MOCAST_ASSIGN_OR_RETURN(auto weights, readStateDict(dir + "/" + meta.weightsFile));
  MOCAST_TRY(applyStateDict(*net_, weights, dir + "/" + meta.weightsFile));
  std::fprintf(stderr, "starting from the weights of %s (%s)\n", meta.name.c_str(), dir.c_str());
  return okStatus();
}

void Trainer::printSummary() const {
  std::fprintf(stderr,
               "%s: %s, %lld parameters, %zu training windows from %d files%s%s, validation: %s "
               "(%zu windows), %d threads\n",
               config_.name.c_str(), std::string(archName(config_.spec.arch)).c_str(),
               parameterCount(config_.spec), data_.train.size(), data_.trainFiles,
               config_.mirror ? " and their mirror images" : "",
               config_.slowed.empty() ? "" : ", also played slower", data_.validationKind.c_str(),
               data_.validation.size(), config_.threads);
}

}  // namespace

// [SECTION] the trainer: epoch, validate, test, write --------------------------------------------

namespace {

// One pass over this epoch's shuffled windows (or the first max_train_windows of them); the mean
// training loss. Stops early, leaving gInterrupted set, on SIGINT or SIGTERM.
double Trainer::trainEpoch(int epoch) {
  if ((epoch + 1) % config_.lrDecayEvery == 0) {  // LTD: decay at the start of every 2nd epoch
    lr_ *= config_.lrGamma;
    for (auto& group : optimizer_->param_groups())
      static_cast<torch::optim::AdamOptions&>(group.options()).lr(lr_);
  }
  std::vector<Window> order = data_.train;
  std::mt19937_64 shuffleRng(config_.seed * 1000003ull + std::uint64_t(epoch));
  std::shuffle(order.begin(), order.end(), shuffleRng);
  if (config_.maxTrainWindows > 0 && int(order.size()) > config_.maxTrainWindows)
    order.resize(size_t(config_.maxTrainWindows));
  const int T = config_.spec.seqLen(), n = set_.nodeCount(), B = config_.batchSize;
  int batches = int(order.size() / size_t(B)) + (order.size() % size_t(B) > 1 ? 1 : 0);
  net_->train();
  ProgressBar bar(epoch, config_.epochs, batches, lastEpochSeconds_);
  double lossSum = 0;
  int lossCount = 0;
  std::vector<float> buffer(size_t(B) * T * n);
  for (int k = 0; k < batches && !gInterrupted; ++k) {
    size_t from = size_t(k) * B;
    int batch = int(std::min(size_t(B), order.size() - from));
    if (batch < 2) continue;  // LTD skips batches of one (BatchNorm needs two)
    fillBatch(data_, order, from, batch, T, n, buffer.data());
    auto target = torch::from_blob(buffer.data(), {batch, T, n}, torch::kFloat32);
    auto observed = target.slice(1, 0, config_.spec.inputN);
    auto out = net_->forward(
        toCoefficients(padObserved(observed, config_.spec.outputN, config_.spec.padding), dct_));
    auto loss = trajectoryLoss(toTrajectories(out, dct_), target);
    optimizer_->zero_grad();
    loss.backward();
    torch::nn::utils::clip_grad_norm_(net_->parameters(), config_.maxNorm);
    optimizer_->step();
    if (average_) average_->update();
    lossSum += loss.item<double>() * batch;
    lossCount += batch;
    bar.update(k + 1, lossSum / std::max(lossCount, 1));
  }
  return lossSum / std::max(lossCount, 1);
}

// LTD's val: the training loss over every validation window, in eval mode.
std::optional<double> Trainer::validate() {
  net_->eval();
  const int T = config_.spec.seqLen(), n = set_.nodeCount();
  double sum = 0;
  size_t count = 0;
  torch::NoGradGuard guard;
  std::vector<float> buffer(size_t(256) * T * n);
  for (size_t from = 0; from < data_.validation.size(); from += 256) {
    int batch = int(std::min<size_t>(256, data_.validation.size() - from));
    fillBatch(data_, data_.validation, from, batch, T, n, buffer.data());
    auto target = torch::from_blob(buffer.data(), {batch, T, n}, torch::kFloat32);
    auto out = net_->forward(toCoefficients(padObserved(target.slice(1, 0, config_.spec.inputN),
                                                        config_.spec.outputN, config_.spec.padding),
                                            dct_));
    sum += trajectoryLoss(toTrajectories(out, dct_), target).item<double>() * batch;
    count += size_t(batch);
  }
  if (count == 0) return std::nullopt;
  return sum / double(count);
}

// The test protocol's table (ltd8 on the test subject or files), as `mocast eval` prints it.
EvalTable Trainer::test() {
  GcnPredictor predictor(net_, info_);
  EvalTable table = evaluate({&predictor}, *testSet_);
  net_->train();
  return table;
}

nlohmann::json Trainer::epochRecord(int epoch, const EpochResult& r) const {
  nlohmann::json test = nlohmann::json::array();
  for (const auto& v : r.test.rows.back().mpjpe)
    test.push_back(v ? nlohmann::json(*v) : nlohmann::json(nullptr));
  return {
      {"epoch", epoch + 1},
      {"lr", lr_},
      {"train_loss_mm", r.trainLossMm},
      {"validation_mm", r.validationMm ? nlohmann::json(*r.validationMm) : nlohmann::json(nullptr)},
      {"test_mpjpe_mm", test},
      {"seconds", r.seconds}};
}

void Trainer::printEpoch(int epoch, const EpochResult& r, const nlohmann::json& record) const {
  std::string testText, horizons;
  for (const auto& v : r.test.rows.back().mpjpe) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "%s%.1f", testText.empty() ? "" : "/", v ? *v : 0.0);
    testText += buf;
  }
  for (int ms : r.test.horizonsMs) horizons += (horizons.empty() ? "" : "/") + std::to_string(ms);
  const std::string validation =
      r.validationMm ? std::to_string(*r.validationMm).substr(0, 6) + " mm" : "-";
  std::fprintf(stderr, "epoch %d/%d  lr %.6f  train %.2f mm  val %s  test %s mm (%s ms)  %s\n",
               epoch + 1, config_.epochs, lr_, r.trainLossMm, validation.c_str(), testText.c_str(),
               horizons.c_str(), clockText(r.seconds).c_str());
  if (request_.json) std::printf("%s\n", record.dump().c_str()), std::fflush(stdout);
}

CheckpointMeta Trainer::checkpointMeta(int epoch, const EpochResult& r,
                                       const nlohmann::json& record) const {
  CheckpointMeta meta;
  meta.name = config_.name;
  meta.spec = config_.spec;
  meta.jointSet = set_;
  meta.dataset = datasetName(config_.dataset);
  meta.skeleton = meta.dataset;
  meta.skeletonJoints = set_.skeletonJoints;
  meta.frameStep = info_.frameStep;
  if (config_.dataset == Dataset::Cmu)
    meta.fpsConvention =
        "every second frame of the (about 120 Hz) CMU files, labelled 40 ms apart (LearnTrajDep)";
  if (config_.dataset != Dataset::Bvh && info_.frameStep != motion::kDatasetFrameStep) {
    meta.fps = info_.fps;
    char files[96];
    std::snprintf(files, sizeof files, " of the %g Hz files, at their true rate",
                  motion::datasetFileHz(set_.skeleton));
    meta.fpsConvention = motion::everyNthFrame(info_.frameStep) + files;
  }
  if (config_.dataset == Dataset::Bvh) {
    meta.skeleton = set_.own ? "bvh" : set_.skeleton == motion::Format::H36m ? "h36m" : "cmu";
    meta.fps = info_.fps;
    meta.fpsConvention =
        (set_.own ? std::string("BVH clips by joint name (the collection's own joints)")
                  : "BVH clips through joint map " + data_.mapUsed) +
        ", resampled to the set's training rate";
  }
  meta.training = {{"command", request_.commandLine},
                   {"config", config_.source},
                   {"config_dir", configDir_},
                   {"epochs", epoch + 1},
                   {"wall_time_s", wallBefore_},
                   {"threads", config_.threads},
                   {"seed", config_.seed},
                   {"batch_size", config_.batchSize},
                   {"git_revision", revision_},
                   {"train_files", data_.trainFiles},
                   {"train_windows", data_.train.size()},
                   {"validation", data_.validationKind},
                   {"validation_windows", data_.validation.size()},
                   {"notes", data_.notes},
                   {"final_validation_mpjpe_mm", record["validation_mm"]},
                   {"final_test_mpjpe_mm", record["test_mpjpe_mm"]},
                   {"history", history_}};
  if (config_.dataset == Dataset::Bvh)
    meta.training["bvh"] = {{"folder", fs::absolute(config_.dataDir).lexically_normal().string()},
                            {"joint_set", set_.name},
                            {"joint_map", data_.mapUsed},
                            {"train_files", config_.trainFiles},
                            {"validation_files", config_.validationFiles},
                            {"test_files", config_.testFiles}};
  if (!config_.initWeights.empty())
    meta.training["init_weights"] = fs::absolute(config_.initWeights).lexically_normal().string();
  meta.evaluation = tableToJson(r.test);
  return meta;
}

// The epoch's checkpoint (weights, optimizer, schedule state) and, when its validation error is
// the lowest so far, the -best copy.
Status Trainer::write(int epoch, const EpochResult& r, const nlohmann::json& record,
                      const std::string& trainingWeights) {
  CheckpointMeta meta = checkpointMeta(epoch, r, record);
  std::ostringstream optimizerBytes;
  {
    torch::serialize::OutputArchive archive;
    optimizer_->save(archive);
    archive.save_to(optimizerBytes);
  }
  const bool isBest = r.validationMm && *r.validationMm < bestValidation_;
  if (isBest) bestValidation_ = *r.validationMm;
  nlohmann::json state = {{"epochs_done", epoch + 1},
                          {"lr", lr_},
                          {"dropout_seed", net_->seeds.step},
                          {"wall_time_s", wallBefore_},
                          {"best_validation_mm", bestValidation_},
                          {"history", history_},
                          {"config_dir", configDir_}};
  std::map<std::string, std::string> extras = {{"optimizer.pt", optimizerBytes.str()}};
  if (average_) {
    state["weight_average_steps"] = average_->steps();
    extras[kTrainingWeightsFile] = trainingWeights;
  }
  extras["train_state.json"] = state.dump(2);
  MOCAST_TRY(saveCheckpoint(outDir_, *net_, meta, false, extras));
  if (!isBest) return okStatus();
  meta.training["kept_epoch"] = "the lowest validation error of the epochs so far";
  return saveCheckpoint(bestCheckpointFolder(outDir_), *net_, meta, false);
}

Result<TrainOutcome> Trainer::run() {
  MOCAST_TRY(readConfig());
  torch::manual_seed(config_.seed);
  at::set_num_threads(config_.threads);
  MOCAST_TRY(chooseJointSet());
  MOCAST_TRY(loadData());
  makeModel();
  MOCAST_TRY(resume());
  MOCAST_TRY(startWeightAverage());
  printSummary();
  InterruptScope interrupts;
  TrainOutcome outcome{outDir_, firstEpoch_, false};
  for (int epoch = firstEpoch_; epoch < config_.epochs; ++epoch) {
    auto start = std::chrono::steady_clock::now();
    EpochResult r;
    r.trainLossMm = trainEpoch(epoch);
    if (gInterrupted) {
      std::fprintf(stderr,
                   "\ninterrupted: epoch %d was not finished; the checkpoint in %s holds %d "
                   "complete epochs.\nhint: continue with mocast train --resume %s\n",
                   epoch + 1, outDir_.c_str(), epoch, outDir_.c_str());
      outcome.interrupted = true;
      return outcome;
    }
    // What training moved, for --resume; everything after sees the average (if any).
    const std::string trainingWeights = average_ ? stateDictBytes(*net_, false) : std::string();
    AveragedWeightsScope averaged(average_.get());
    r.validationMm = validate();
    r.test = test();
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    lastEpochSeconds_ = r.seconds;
    wallBefore_ += r.seconds;
    nlohmann::json record = epochRecord(epoch, r);
    history_.push_back(record);
    printEpoch(epoch, r, record);
    MOCAST_TRY(write(epoch, r, record, trainingWeights));
    outcome.epochsDone = epoch + 1;
  }
  std::fprintf(stderr, "done: %s\n", outDir_.c_str());
  return outcome;
}

}  // namespace

Result<TrainOutcome> runTraining(const TrainRequest& request) {
  return Trainer(request).run();
}

}  // namespace mocast::model
