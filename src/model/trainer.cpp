// `mocast train`: LearnTrajDep's schedule for either architecture (docs/models.md §4.2–§4.4). Adam at
// 5e-4, ×0.96 every 2 epochs, gradient-norm clip 1, the loss over all window frames on the used
// joints; a checkpoint after every epoch (atomic, resumable), a progress bar with ETA, and the
// validation and test errors each epoch. Deterministic for a seed and a thread count.
//
// [SECTION] data: windows over the loaded sequences
// [SECTION] progress and interruption
// [SECTION] the loop
#include "model/trainer.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <random>
#include <sstream>

#include <torch/torch.h>

#include "model/bvh_collection.h"
#include "model/evaluate.h"
#include "model/gcn_predictor.h"
#include "model/protocol.h"
#include "base/file_io.h"
#include "motion/joint_set.h"

namespace mocast::model {

namespace fs = std::filesystem;

// [SECTION] data ---------------------------------------------------------------------------------

namespace {

struct NodeSequence {
  std::vector<float> nodes;  // frames × nodeCount
  int frames = 0;
};

struct Window {
  int sequence, start;
};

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

struct TrainData {
  std::vector<NodeSequence> sequences;
  std::vector<Window> train, validation;
  std::string validationKind;  // "S11", "holdout 10% of each training file", "none"
  int trainFiles = 0, validationFiles = 0;
  std::vector<std::string> notes;
  std::string mapUsed;  // BVH collections: the joint map every file went through
};

// Every file a BVH collection's splits name is in its folder.
Status checkBvhSplits(const TrainConfig& c) {
  auto listed = listBvhFolder(c.dataDir);
  if (!listed) return listed.error();
  for (const auto* split : {&c.trainFiles, &c.validationFiles, &c.testFiles})
    for (const std::string& name : *split)
      if (std::find(listed->begin(), listed->end(), name) == listed->end())
        return makeError((fs::path(c.dataDir) / name).string(), 0, 0,
                         "a split names this file, which is not in data_dir",
                         "splits name .bvh files of data_dir, e.g. " + listed->front());
  return okStatus();
}

// Training (and validation) sequences of a BVH collection, through one joint map or by name.
Status loadBvhFiles(const TrainConfig& c, const std::vector<motion::JointMap>& maps,
                    const motion::JointSet& set, TrainData& d) {
  MOCAST_TRY(checkBvhSplits(c));
  auto train = loadBvhSplit(c.dataDir, c.trainFiles, set, maps, c.jointMap, &d.mapUsed);
  if (!train) return train.error();
  for (const auto& p : train->sequences) d.sequences.push_back(toNodes(p, set));
  if (!c.validationFiles.empty()) {
    auto validation = loadBvhSplit(c.dataDir, c.validationFiles, set, maps, d.mapUsed);
    if (!validation) return validation.error();
    for (const auto& p : validation->sequences) d.sequences.push_back(toNodes(p, set));
  }
  d.trainFiles = int(c.trainFiles.size());
  return okStatus();
}

Result<TrainData> loadTrainData(const TrainConfig& c, const std::vector<motion::JointMap>& maps,
                                const motion::JointSet& set) {
  TrainData d;
  const int T = c.spec.seqLen();
  auto addWindows = [&](int seq, int from, int to, std::vector<Window>& out, int stride) {
    for (int s = from; s + T <= to; s += stride) out.push_back({seq, s});
  };
  FileListing trainFiles, validationFiles;
  if (c.dataset == Dataset::H36m) {
    for (int subject : c.trainSubjects) {
      FileListing l = listH36m(c.dataDir, {subject});
      if (l.files.empty())
        d.notes.push_back("S" + std::to_string(subject) + " is not in the data folder");
      trainFiles.files.insert(trainFiles.files.end(), l.files.begin(), l.files.end());
    }
    for (int subject : c.validationSubjects) {
      FileListing l = listH36m(c.dataDir, {subject});
      if (l.files.empty())
        d.notes.push_back("validation subject S" + std::to_string(subject) +
                          " is not in the data folder");
      validationFiles.files.insert(validationFiles.files.end(), l.files.begin(), l.files.end());
    }
  } else if (c.dataset == Dataset::Cmu) {
    trainFiles = listCmu(c.dataDir, "train");
  }
  if (c.dataset != Dataset::Bvh && trainFiles.files.empty())
    return makeError(c.dataDir, 0, 0, "no training files found",
                     c.dataset == Dataset::H36m
                         ? "data_dir must hold S1/, S6/, ... with <action>_<n>.txt"
                         : "data_dir must hold train/<action>/<action>_<n>.txt");
  auto loadAll = [&](const FileListing& l) -> Status {
    for (const SequenceFile& f : l.files) {
      auto p = loadDatasetSequence(f.path);
      if (!p) return p.error();
      d.sequences.push_back(toNodes(*p, set));
    }
    return okStatus();
  };
  if (c.dataset == Dataset::Bvh) {
    MOCAST_TRY(loadBvhFiles(c, maps, set, d));
  } else {
    MOCAST_TRY(loadAll(trainFiles));
    d.trainFiles = int(trainFiles.files.size());
  }
  const bool namedValidation = !validationFiles.files.empty() || !c.validationFiles.empty();
  const bool holdoutAsked = c.dataset != Dataset::Cmu || c.source.contains("holdout_fraction");
  bool holdout = holdoutAsked && !namedValidation && c.holdoutFraction > 0;
  for (int i = 0; i < d.trainFiles; ++i) {
    int frames = d.sequences[i].frames;
    int cut = holdout ? int(frames * (1.0 - c.holdoutFraction)) : frames;
    addWindows(i, 0, cut, d.train, 1);
    if (holdout) addWindows(i, cut, frames, d.validation, c.validationStride);
  }
  if (holdout) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "the last %.0f%% of each training file",
                  c.holdoutFraction * 100);
    d.validationKind = buf;
    d.validationFiles = d.trainFiles;
  } else if (namedValidation) {
    if (c.dataset != Dataset::Bvh) MOCAST_TRY(loadAll(validationFiles));
    d.validationFiles = int(d.sequences.size()) - d.trainFiles;
    for (int i = d.trainFiles; i < int(d.sequences.size()); ++i)
      addWindows(i, 0, d.sequences[i].frames, d.validation, c.validationStride);
    if (c.dataset == Dataset::Bvh) {
      d.validationKind = "files";
      for (const std::string& f : c.validationFiles) d.validationKind += " " + f;
    } else {
      d.validationKind = "subjects";
      for (int s : c.validationSubjects) d.validationKind += " S" + std::to_string(s);
    }
  } else {
    d.validationKind = "none (the test protocol is reported instead)";
  }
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

// LTD's mpjpe_error_p3d: mean over batch, frames and used joints of the L2 distance.
torch::Tensor trajectoryLoss(const torch::Tensor& predicted, const torch::Tensor& target) {
  auto diff = (predicted - target).reshape({predicted.size(0), predicted.size(1), -1, 3});
  return diff.norm(2, 3).mean();
}

// [SECTION] progress and interruption -----------------------------------------------------------

std::atomic<bool> gInterrupted{false};
extern "C" void onInterrupt(int) {
  gInterrupted = true;
}

std::string clock(double seconds) {
  int s = int(seconds + 0.5);
  char buf[32];
  if (s >= 3600)
    std::snprintf(buf, sizeof buf, "%d:%02d:%02d", s / 3600, s / 60 % 60, s % 60);
  else
    std::snprintf(buf, sizeof buf, "%d:%02d", s / 60, s % 60);
  return buf;
}

class ProgressBar {
 public:
  ProgressBar(int epoch, int epochs, int total, double secondsPerEpochSoFar)
      : epoch_(epoch),
        epochs_(epochs),
        total_(total),
        previousEpochSeconds_(secondsPerEpochSoFar),
        tty_(isatty(2)),
        start_(std::chrono::steady_clock::now()) {}

  void update(int done, double loss) {
    auto now = std::chrono::steady_clock::now();
    double elapsed = std::chrono::duration<double>(now - start_).count();
    double sinceLast = std::chrono::duration<double>(now - last_).count();
    bool finalUpdate = done == total_;
    if (!finalUpdate && sinceLast < (tty_ ? 0.25 : 30.0)) return;
    last_ = now;
    double rate = done / std::max(elapsed, 1e-9);
    double epochEta = (total_ - done) / std::max(rate, 1e-9);
    double perEpoch =
        previousEpochSeconds_ > 0 ? previousEpochSeconds_ : total_ / std::max(rate, 1e-9);
    double totalEta = epochEta + perEpoch * (epochs_ - epoch_ - 1);
    const int width = 24;
    int filled = total_ ? int(double(done) / total_ * width) : width;
    std::string bar(size_t(filled), '#');
    bar += std::string(size_t(width - filled), '.');
    std::fprintf(stderr,
                 "%sepoch %d/%d [%s] %d/%d batches  loss %.2f mm  %.1f batch/s  ETA %s (all %s)%s",
                 tty_ ? "\r" : "", epoch_ + 1, epochs_, bar.c_str(), done, total_, loss, rate,
                 clock(epochEta).c_str(), clock(totalEta).c_str(), tty_ ? "\033[K" : "\n");
    if (finalUpdate && tty_) std::fprintf(stderr, "\n");
    std::fflush(stderr);
  }

 private:
  int epoch_, epochs_, total_;
  double previousEpochSeconds_;
  bool tty_;
  std::chrono::steady_clock::time_point start_, last_{};
};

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

// runs/NAME → runs/NAME-best
std::string bestCheckpointFolder(const std::string& outDir) {
  std::string dir = fs::path(outDir).lexically_normal().string();
  while (dir.size() > 1 && dir.back() == '/') dir.pop_back();
  return dir + "-best";
}

}  // namespace

// [SECTION] the loop -----------------------------------------------------------------------------

int runTraining(const TrainRequest& request) {
  // The revision of the tree when training starts: the code that runs (HEAD may move on while a
  // long run goes, and its later epochs would otherwise name commits that never trained it).
  const std::string revision = gitRevision();
  // Configuration: the file, or the one recorded in the checkpoint being resumed.
  TrainConfig config;
  std::string configDir;  // relative paths in the config are taken from here
  nlohmann::json resumeState;
  std::string resumeDir =
      request.resumeDir.empty() ? "" : resolveCheckpointFolder(request.resumeDir);
  if (!request.configPath.empty()) {
    auto c = readTrainConfig(request.configPath);
    if (!c) return std::fprintf(stderr, "%s\n", c.error().format().c_str()), 2;
    config = std::move(*c);
    configDir = fs::absolute(fs::path(request.configPath)).parent_path().string();
  } else if (!resumeDir.empty()) {
    auto meta = readMeta(resumeDir);
    if (!meta) return std::fprintf(stderr, "%s\n", meta.error().format().c_str()), 2;
    if (!meta->training.contains("config") || !meta->training.contains("config_dir") ||
        !meta->training["config_dir"].is_string()) {
      std::fprintf(stderr,
                   "%s/meta.json:0:0: error: this checkpoint records no training config\nhint: "
                   "pass --config too\n",
                   resumeDir.c_str());
      return 2;
    }
    configDir = meta->training["config_dir"].get<std::string>();
    auto c = trainConfigFromJson(meta->training["config"], resumeDir + "/meta.json", configDir);
    if (!c) return std::fprintf(stderr, "%s\n", c.error().format().c_str()), 2;
    config = std::move(*c);
  } else {
    std::fprintf(stderr,
                 "command-line:1:0: error: mocast train needs --config or --resume\nhint: mocast "
                 "train --config configs/train/NAME.json\n");
    return 2;
  }
  if (request.epochs > 0) config.epochs = request.epochs;
  if (request.threads > 0) config.threads = request.threads;
  std::string outDir = !request.outDir.empty() ? request.outDir
                       : !resumeDir.empty()    ? request.resumeDir
                                               : "runs/" + config.name;
  if (!resumeDir.empty()) {
    auto text = readWholeFile(resumeDir + "/train_state.json", 64 << 20);
    if (!text) return std::fprintf(stderr, "%s\n", text.error().format().c_str()), 2;
    try {
      resumeState = nlohmann::json::parse(*text);
    } catch (const std::exception&) {
      std::fprintf(stderr,
                   "%s/train_state.json:0:0: error: not valid JSON\nhint: resume from an intact "
                   "checkpoint\n",
                   resumeDir.c_str());
      return 2;
    }
  }

  torch::manual_seed(config.seed);
  at::set_num_threads(config.threads);
  // A shipped set, or a collection's own: the first training file's joints.
  motion::JointSet set;
  if (config.spec.jointSet == motion::kCollectionJointSet) {
    Status splits = checkBvhSplits(config);
    if (!splits.ok()) return std::fprintf(stderr, "%s\n", splits.error().format().c_str()), 2;
    auto own = collectionJointSet(config.dataDir, config.trainFiles.front());
    if (!own) return std::fprintf(stderr, "%s\n", own.error().format().c_str()), 2;
    set = std::move(*own);
    config.spec.nodeCount = set.nodeCount();
  } else {
    set = *motion::findJointSet(config.spec.jointSet);
  }

  std::fprintf(stderr, "loading %s data from %s ...\n", datasetName(config.dataset).c_str(),
               config.dataDir.c_str());
  std::vector<motion::JointMap> maps;
  if (config.dataset == Dataset::Bvh) {
    auto loaded = motion::loadJointMaps(request.jointMapsDir.empty() ? "configs/jointmaps"
                                                                     : request.jointMapsDir);
    if (!loaded) return std::fprintf(stderr, "%s\n", loaded.error().format().c_str()), 2;
    maps = std::move(*loaded);
  }
  auto data = loadTrainData(config, maps, set);
  if (!data) return std::fprintf(stderr, "%s\n", data.error().format().c_str()), 2;
  for (const std::string& note : data->notes) std::fprintf(stderr, "note: %s\n", note.c_str());
  if (set.own)
    std::fprintf(stderr,
                 "joint set: the collection's own %d joints below %s (%zu predicted), matched by "
                 "name\n",
                 set.skeletonJoints, set.own->joints.front().name.c_str(), set.used.size());
  else if (!data->mapUsed.empty())
    std::fprintf(stderr, "joint map: %s\n", data->mapUsed.c_str());
  auto testSet = config.dataset == Dataset::H36m
                     ? buildTestSet(Dataset::H36m, config.dataDir, Protocol::Ltd8,
                                    config.spec.inputN, config.spec.outputN, config.testSubject)
                 : config.dataset == Dataset::Cmu
                     ? buildTestSet(Dataset::Cmu, config.dataDir, Protocol::Ltd8,
                                    config.spec.inputN, config.spec.outputN)
                     : buildBvhTestSet(config.dataDir, config.testFiles, set, maps, data->mapUsed,
                                       config.spec.inputN);
  if (!testSet) return std::fprintf(stderr, "%s\n", testSet.error().format().c_str()), 2;

  auto net = makeNet(config.spec);
  net->seeds.step = config.seed;
  if (config.attIdentityInit) {
    torch::NoGradGuard guard;
    for (auto& p : net->named_parameters())
      if (fs::path(p.key()).extension() == ".att" || p.key() == "att")
        p.value().add_(torch::eye(p.value().size(0)));
  }
  torch::optim::Adam optimizer(net->parameters(),
                               torch::optim::AdamOptions(config.lr).weight_decay(config.weightDecay));
  int firstEpoch = 0;
  double lr = config.lr;
  double wallBefore = 0;
  double bestValidation = 1e30;  // the best/ checkpoint's validation error (LTD keeps that epoch)
  nlohmann::json history = nlohmann::json::array();
  if (!resumeDir.empty()) {
    auto weights = readStateDict(resumeDir + "/weights.pt");
    if (!weights) return std::fprintf(stderr, "%s\n", weights.error().format().c_str()), 2;
    Status applied = applyStateDict(*net, *weights, resumeDir + "/weights.pt");
    if (!applied.ok()) return std::fprintf(stderr, "%s\n", applied.error().format().c_str()), 2;
    try {
      torch::serialize::InputArchive archive;
      archive.load_from(resumeDir + "/optimizer.pt");
      optimizer.load(archive);
      firstEpoch = resumeState.at("epochs_done").get<int>();
      lr = resumeState.at("lr").get<double>();
      net->seeds.step = resumeState.at("dropout_seed").get<std::uint64_t>();
      wallBefore = resumeState.value("wall_time_s", 0.0);
      bestValidation = resumeState.value("best_validation_mm", bestValidation);
      history = resumeState.value("history", nlohmann::json::array());
    } catch (const std::exception& e) {
      std::fprintf(
          stderr,
          "%s:0:0: error: cannot resume: %s\nhint: resume from a folder written by mocast train\n",
          resumeDir.c_str(), e.what());
      return 2;
    }
    for (auto& group : optimizer.param_groups())
      static_cast<torch::optim::AdamOptions&>(group.options()).lr(lr);
    std::fprintf(stderr, "resuming after epoch %d (lr %.6g)\n", firstEpoch, lr);
  }

  const int T = config.spec.seqLen(), n = set.nodeCount(), B = config.batchSize;
  const DctBasis dct = DctBasis::make(T, config.spec.dctN);
  std::fprintf(stderr,
               "%s: %s, %lld parameters, %zu training windows from %d files, validation: %s (%zu "
               "windows), %d threads\n",
               config.name.c_str(), archName(config.spec.arch).c_str(), parameterCount(config.spec),
               data->train.size(), data->trainFiles, data->validationKind.c_str(),
               data->validation.size(), config.threads);

  auto previousHandler = std::signal(SIGINT, onInterrupt);
  std::signal(SIGTERM, onInterrupt);
  gInterrupted = false;
  PredictorInfo info;
  info.name = config.name;
  info.spec = config.spec;
  info.jointSet = set;
  // BVH collections are sampled at the rate prediction feeds the set's models (MappedMotion).
  info.fps = config.dataset == Dataset::Bvh ? motion::trainingFramesHz(set) : 25.0;
  double lastEpochSeconds = 0;
  int status = 0;
  for (int epoch = firstEpoch; epoch < config.epochs; ++epoch) {
    auto epochStart = std::chrono::steady_clock::now();
    if ((epoch + 1) % config.lrDecayEvery == 0) {  // LTD: decay at the start of every 2nd epoch
      lr *= config.lrGamma;
      for (auto& group : optimizer.param_groups())
        static_cast<torch::optim::AdamOptions&>(group.options()).lr(lr);
    }
    std::vector<Window> order = data->train;
    std::mt19937_64 shuffleRng(config.seed * 1000003ull + std::uint64_t(epoch));
    std::shuffle(order.begin(), order.end(), shuffleRng);
    if (config.maxTrainWindows > 0 && int(order.size()) > config.maxTrainWindows)
      order.resize(size_t(config.maxTrainWindows));
    int batches = int(order.size() / size_t(B)) + (order.size() % size_t(B) > 1 ? 1 : 0);
    net->train();
    ProgressBar bar(epoch, config.epochs, batches, lastEpochSeconds);
    double lossSum = 0;
    int lossCount = 0;
    std::vector<float> buffer(size_t(B) * T * n);
    for (int k = 0; k < batches && !gInterrupted; ++k) {
      size_t from = size_t(k) * B;
      int batch = int(std::min(size_t(B), order.size() - from));
      if (batch < 2) continue;  // LTD skips batches of one (BatchNorm needs two)
      fillBatch(*data, order, from, batch, T, n, buffer.data());
      auto target = torch::from_blob(buffer.data(), {batch, T, n}, torch::kFloat32);
      auto observed = target.slice(1, 0, config.spec.inputN);
      auto out = net->forward(toCoefficients(padObserved(observed, config.spec.outputN), dct));
      auto loss = trajectoryLoss(toTrajectories(out, dct), target);
      optimizer.zero_grad();
      loss.backward();
      torch::nn::utils::clip_grad_norm_(net->parameters(), config.maxNorm);
      optimizer.step();
      lossSum += loss.item<double>() * batch;
      lossCount += batch;
      bar.update(k + 1, lossSum / std::max(lossCount, 1));
    }
    if (gInterrupted) {
      std::fprintf(stderr,
                   "\ninterrupted: epoch %d was not finished; the checkpoint in %s holds %d "
                   "complete epochs.\n"
                   "hint: continue with mocast train --resume %s\n",
                   epoch + 1, outDir.c_str(), epoch, outDir.c_str());
      status = 130;
      break;
    }
    // Validation: LTD's val (the training loss over every validation window, eval mode).
    net->eval();
    double valSum = 0;
    size_t valCount = 0;
    {
      torch::NoGradGuard guard;
      std::vector<float> vbuf(size_t(256) * T * n);
      for (size_t from = 0; from < data->validation.size(); from += 256) {
        int batch = int(std::min<size_t>(256, data->validation.size() - from));
        fillBatch(*data, data->validation, from, batch, T, n, vbuf.data());
        auto target = torch::from_blob(vbuf.data(), {batch, T, n}, torch::kFloat32);
        auto out = net->forward(toCoefficients(
            padObserved(target.slice(1, 0, config.spec.inputN), config.spec.outputN), dct));
        valSum += trajectoryLoss(toTrajectories(out, dct), target).item<double>() * batch;
        valCount += size_t(batch);
      }
    }
    GcnPredictor predictor(net, info);
    EvalTable table = evaluate({&predictor}, *testSet);
    net->train();
    const EvalRow& average = table.rows.back();
    double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - epochStart).count();
    lastEpochSeconds = seconds;
    wallBefore += seconds;
    nlohmann::json test = nlohmann::json::array();
    std::string testText;
    for (const auto& v : average.mpjpe) {
      test.push_back(v ? nlohmann::json(*v) : nlohmann::json(nullptr));
      char buf[16];
      std::snprintf(buf, sizeof buf, "%s%.1f", testText.empty() ? "" : "/", v ? *v : 0.0);
      testText += buf;
    }
    nlohmann::json record = {
        {"epoch", epoch + 1},
        {"lr", lr},
        {"train_loss_mm", lossSum / std::max(lossCount, 1)},
        {"validation_mm", valCount ? nlohmann::json(valSum / valCount) : nlohmann::json(nullptr)},
        {"test_mpjpe_mm", test},
        {"seconds", seconds}};
    history.push_back(record);
    std::string horizons;
    for (int ms : table.horizonsMs) horizons += (horizons.empty() ? "" : "/") + std::to_string(ms);
    std::fprintf(stderr, "epoch %d/%d  lr %.6f  train %.2f mm  val %s  test %s mm (%s ms)  %s\n",
                 epoch + 1, config.epochs, lr, lossSum / std::max(lossCount, 1),
                 valCount ? (std::to_string(valSum / valCount).substr(0, 6) + " mm").c_str() : "-",
                 testText.c_str(), horizons.c_str(), clock(seconds).c_str());
    if (request.json) std::printf("%s\n", record.dump().c_str()), std::fflush(stdout);

    CheckpointMeta meta;
    meta.name = config.name;
    meta.spec = config.spec;
    meta.jointSet = set;
    meta.dataset = datasetName(config.dataset);
    meta.skeleton = meta.dataset;
    meta.skeletonJoints = set.skeletonJoints;
    if (config.dataset == Dataset::Cmu)
      meta.fpsConvention =
          "every second frame of the (about 120 Hz) CMU files, labelled 40 ms apart (LearnTrajDep)";
    if (config.dataset == Dataset::Bvh) {
      meta.skeleton = set.own ? "bvh" : set.skeleton == motion::Format::H36m ? "h36m" : "cmu";
      meta.fps = info.fps;
      meta.fpsConvention =
          (set.own ? std::string("BVH clips by joint name (the collection's own joints)")
                   : "BVH clips through joint map " + data->mapUsed) +
          ", resampled to the set's training rate";
    }
    meta.training = {{"command", request.commandLine},
                     {"config", config.source},
                     {"config_dir", configDir},
                     {"epochs", epoch + 1},
                     {"wall_time_s", wallBefore},
                     {"threads", config.threads},
                     {"seed", config.seed},
                     {"batch_size", config.batchSize},
                     {"git_revision", revision},
                     {"train_files", data->trainFiles},
                     {"train_windows", data->train.size()},
                     {"validation", data->validationKind},
                     {"validation_windows", data->validation.size()},
                     {"notes", data->notes},
                     {"final_validation_mpjpe_mm", record["validation_mm"]},
                     {"final_test_mpjpe_mm", test},
                     {"history", history}};
    if (config.dataset == Dataset::Bvh)
      meta.training["bvh"] = {{"folder", fs::absolute(config.dataDir).lexically_normal().string()},
                              {"joint_set", set.name},
                              {"joint_map", data->mapUsed},
                              {"train_files", config.trainFiles},
                              {"validation_files", config.validationFiles},
                              {"test_files", config.testFiles}};
    meta.evaluation = tableToJson(table);
    std::ostringstream optimizerBytes;
    {
      torch::serialize::OutputArchive archive;
      optimizer.save(archive);
      archive.save_to(optimizerBytes);
    }
    const bool isBest = valCount && valSum / valCount < bestValidation;
    if (isBest) bestValidation = valSum / valCount;
    nlohmann::json state = {{"epochs_done", epoch + 1},
                            {"lr", lr},
                            {"dropout_seed", net->seeds.step},
                            {"wall_time_s", wallBefore},
                            {"best_validation_mm", bestValidation},
                            {"history", history},
                            {"config_dir", meta.training["config_dir"]}};
    Status saved = saveCheckpoint(
        outDir, *net, meta, false,
        {{"optimizer.pt", optimizerBytes.str()}, {"train_state.json", state.dump(2)}});
    // DIR-best: the epoch with the lowest validation error so far, which LTD keeps. A sibling,
    // because each epoch's write replaces DIR whole.
    if (saved.ok() && isBest) {
      meta.training["kept_epoch"] = "the lowest validation error of the epochs so far";
      saved = saveCheckpoint(bestCheckpointFolder(outDir), *net, meta, false);
    }
    if (!saved.ok()) {
      std::fprintf(stderr, "%s\n", saved.error().format().c_str());
      status = 2;
      break;
    }
  }
  std::signal(SIGINT, previousHandler);
  std::signal(SIGTERM, SIG_DFL);
  if (status == 0) std::fprintf(stderr, "done: %s\n", outDir.c_str());
  return status;
}

}  // namespace mocast::model
