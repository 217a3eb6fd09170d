// bench_model: speed of mocast's LibTorch LtdGcn and DenseGcn (issue 3 §6) — training samples/s
// at batch 16 and 256, eval latency at batch 1, eval throughput at batch 256 and a rolling
// prediction over every window of a 1,500-frame clip; on a CPU with AVX512_BF16 the three eval
// measures again in bfloat16 (`_bf16`, the viewer's default there). siMLPe (issue 20, preset
// h36m-3d-50-25, no training): one network call at batch 1 (`eval_b1_step`), the rolled 25 frames
// at batch 1 and 256 and the rolling prediction, in float32. With --bvh-config, also a BVH
// collection (issue 6 §3): loading its training files as the trainer does, and training samples/s
// at batch 16 on its real windows. One JSON object per measurement on stdout; scripts/bench model
// runs it interleaved with bench/model_peer.py (PyTorch, no BVH rows) and takes medians.
//   bench_model --threads T [--round N] [--min-seconds S] [--arch ltd|dense|simlpe]...
//               [--preset P]... [--bvh-config CONFIG.json [--bvh-data FOLDER]] [--no-training]
//               [--growth G] [--blocks N]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include <time.h>

#include <torch/torch.h>

#include "base/heap_policy.h"
#include "model/bvh_collection.h"
#include "model/gcn_predictor.h"
#include "model/simlpe_predictor.h"
#include "model/tensor_cache.h"
#include "model/thread_budget.h"
#include "model/train_config.h"
#include "motion/joint_set.h"

namespace {

using Clock = std::chrono::steady_clock;
using namespace mocast::model;

constexpr int kClipFrames = 1500;  // the rolling prediction's clip (issue 3 §6)
constexpr int kRollingBatch = 256;
constexpr int kTrainB256WarmUps = 3;  // see timeIt (model_peer.py uses the same)
constexpr const char* kSimlpePreset = "h36m-3d-50-25";

struct Options {
  int threads = 1, round = 0;
  double minSeconds = 1.0;
  std::vector<std::string> archs, presets;
  std::string bvhConfig, bvhData;  // a "joint_set": "collection" train config; its data_dir
  bool training = true;            // --no-training: the eval rows only (for profiling them)
  int onlyTrainBatch = 0;          // --train-batch N: that training row only (for profiling it)
  int denseGrowth = 0;             // --growth G: Dense-GCN's growth (0: the shipped config's)
  int denseBlocks = 0;             // --blocks N: Dense-GCN's dense blocks (0: the shipped config's)
};

// The preset column of the BVH rows.
constexpr const char* kBvhLabel = "bvh-collection";

// Synthetic smooth trajectories (mm), the same formula as model_peer.py: timings do not depend
// on the values, but denormals or saturated tanh could, so they stay in a realistic range.
std::vector<float> syntheticClip(int frames, int nodes) {
  std::vector<float> c(size_t(frames) * nodes);
  for (int t = 0; t < frames; ++t)
    for (int k = 0; k < nodes; ++k)
      c[size_t(t) * nodes + k] = float(300.0 * std::sin(0.05 * t + 0.7 * k) + 10.0 * k);
  return c;
}

// Windows of `len` frames starting at 0, 7, 14, ... (wrapping) as one [B, len, nodes] tensor.
torch::Tensor windows(const std::vector<float>& clip, int nodes, int batch, int len) {
  auto t = torch::empty({batch, len, nodes});
  const int starts = kClipFrames - len + 1;
  for (int b = 0; b < batch; ++b)
    std::memcpy(t[b].data_ptr<float>(), &clip[size_t((7 * b) % starts) * nodes],
                sizeof(float) * len * nodes);
  return t;
}

// The trainer's loss (trainer.cpp): mean L2 distance per joint over batch × frames.
torch::Tensor trajectoryLoss(const torch::Tensor& predicted, const torch::Tensor& target) {
  return (predicted - target)
      .reshape({predicted.size(0), predicted.size(1), -1, 3})
      .norm(2, 3)
      .mean();
}

// One training step as the trainer takes it: DCT → net → IDCT → loss, Adam, gradient-norm clip 1.
void trainStep(GcnNet& net, torch::optim::Adam& optimizer, const torch::Tensor& target,
               const DctBasis& dct, int inN, int outN) {
  auto observed = target.slice(1, 0, inN);
  auto out =
      net.forward(toCoefficients(padObserved(observed, outN, ObservedPadding::LastFrame), dct));
  auto loss = trajectoryLoss(toTrajectories(out, dct), target);
  optimizer.zero_grad();
  loss.backward();
  torch::nn::utils::clip_grad_norm_(net.parameters(), 1.0);
  optimizer.step();
}

// `warmUps` untimed calls, then calls until minSeconds have passed. Batch-256 training takes three:
// until the heap has grown to a step's peak, steps fault fresh pages in (Dense-GCN CMU, one
// thread: 8.4 s for the first step, 2.5 s averaged over the next two, 1.9 s over fourteen).
// A training run pays that once, not every step.
struct Timing {
  double seconds = 0;     // mean wall time per call
  double cpuSeconds = 0;  // mean CPU time of the whole process (all threads) per call
  int iterations = 0;
};
// Process CPU time: on this shared, oversubscribed machine it leaves out the time spent waiting
// for a core, so it shows the work done (wall time is what the speedups use first).
double processCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}
Timing timeIt(const std::function<void()>& f, double minSeconds, int minIterations,
              int warmUps = 1) {
  for (int i = 0; i < warmUps; ++i) f();
  Timing t;
  const double cpuStart = processCpuSeconds();
  auto start = Clock::now();
  double elapsed = 0;
  while (t.iterations < minIterations || elapsed < minSeconds) {
    f();
    ++t.iterations;
    elapsed = std::chrono::duration<double>(Clock::now() - start).count();
  }
  t.seconds = elapsed / t.iterations;
  t.cpuSeconds = (processCpuSeconds() - cpuStart) / t.iterations;
  return t;
}

void emit(const Options& o, const std::string& arch, const std::string& preset, const char* kind,
          int batch, const Timing& t, double samples) {
  std::printf(
      "{\"impl\": \"mocast\", \"round\": %d, \"threads\": %d, \"arch\": \"%s\", \"preset\": "
      "\"%s\", "
      "\"kind\": \"%s\", \"batch\": %d, \"seconds\": %.9g, \"cpu_seconds\": %.9g, \"iterations\": "
      "%d, "
      "\"samples\": %.0f}\n",
      o.round, o.threads, arch.c_str(), preset.c_str(), kind, batch, t.seconds, t.cpuSeconds,
      t.iterations, samples);
  std::fflush(stdout);
}

// The shipped config of `arch` on `preset`: configs/train/DATASET-ARCH-REST.json for preset
// DATASET-REST (cmu-dense-3d-10-25.json for dense on cmu-3d-10-25), whose network the rows measure.
std::string shippedConfig(const std::string& arch, const std::string& preset) {
  const size_t dash = preset.find('-');
  return "configs/train/" + preset.substr(0, dash) + "-" + arch + preset.substr(dash) + ".json";
}

// The network every row measures: the shipped config's (--growth and --blocks change
// Dense-GCN's), untrained from seed 1.
std::shared_ptr<GcnNet> benchNet(const Options& o, const std::string& arch,
                                 const std::string& preset, ModelSpec& spec) {
  auto config = readTrainConfig(shippedConfig(arch, preset));
  if (!config.ok()) {
    std::fprintf(stderr, "bench_model: %s\n", config.error().format().c_str());
    std::exit(2);
  }
  spec = config->spec;
  if (spec.arch == Arch::Dense && o.denseGrowth > 0) spec.growth = o.denseGrowth;
  if (spec.arch == Arch::Dense && o.denseBlocks > 0) spec.numStage = o.denseBlocks;
  torch::manual_seed(1);
  return makeNet(spec);
}

// The Predictor the app uses (DCT → net → IDCT, NoGradGuard).
GcnPredictor benchPredictor(std::shared_ptr<GcnNet> net, const ModelSpec& spec) {
  PredictorInfo info;
  info.spec = spec;
  info.jointSet = *mocast::motion::findJointSet(spec.jointSet);
  return GcnPredictor(std::move(net), info);
}

// The observed frames of every window start of the clip, window after window.
std::vector<float> rollingInputs(const std::vector<float>& clip, const ModelSpec& spec) {
  const int n = spec.nodeCount, inN = spec.inputN, starts = kClipFrames - spec.seqLen() + 1;
  std::vector<float> observed(size_t(starts) * inN * n);
  for (int s = 0; s < starts; ++s)
    std::memcpy(&observed[size_t(s) * inN * n], &clip[size_t(s) * n], sizeof(float) * inN * n);
  return observed;
}

// Rolling prediction: every window start, in batches of 256.
void predictRolling(GcnPredictor& predictor, const ModelSpec& spec,
                    const std::vector<float>& observed, std::vector<float>& future) {
  const int n = spec.nodeCount, inN = spec.inputN, starts = kClipFrames - spec.seqLen() + 1;
  future.resize(size_t(kRollingBatch) * spec.outputN * n);
  for (int s = 0; s < starts; s += kRollingBatch)
    predictor.predictNodes(&observed[size_t(s) * inN * n], std::min(kRollingBatch, starts - s),
                           future.data());
}

void benchOne(const Options& o, const std::string& arch, const std::string& preset) {
  ModelSpec spec;
  std::shared_ptr<GcnNet> net = benchNet(o, arch, preset, spec);
  const int n = spec.nodeCount, T = spec.seqLen(), inN = spec.inputN, outN = spec.outputN;
  const std::vector<float> clip = syntheticClip(kClipFrames, n);
  const DctBasis dct = DctBasis::make(T, spec.dctN);

  // Training: the trainer's step (Adam 5e-4, gradient-norm clip 1, dropout on).
  torch::optim::Adam optimizer(net->parameters(), torch::optim::AdamOptions(5e-4));
  for (int batch : {16, 256}) {
    if (!o.training) break;
    if (o.onlyTrainBatch && batch != o.onlyTrainBatch) continue;
    auto target = windows(clip, n, batch, T);
    net->train();
    Timing t = timeIt([&] { trainStep(*net, optimizer, target, dct, inN, outN); }, o.minSeconds,
                      batch == 256 ? 1 : 5, batch == 256 ? kTrainB256WarmUps : 1);
    emit(o, arch, preset, batch == 16 ? "train_b16" : "train_b256", batch, t, batch);
  }

  GcnPredictor predictor = benchPredictor(net, spec);
  const int starts = kClipFrames - T + 1;
  const std::vector<float> observed = rollingInputs(clip, spec);
  std::vector<float> future;
  auto benchInference = [&](const std::string& suffix) {
    for (int batch : {1, 256}) {
      auto obs = windows(clip, n, batch, inN).contiguous();
      std::vector<float> out(size_t(batch) * outN * n);
      Timing t = timeIt([&] { predictor.predictNodes(obs.data_ptr<float>(), batch, out.data()); },
                        o.minSeconds, batch == 1 ? 20 : 1);
      emit(o, arch, preset, ((batch == 1 ? "eval_b1" : "eval_b256") + suffix).c_str(), batch, t,
           batch);
    }
    Timing t = timeIt([&] { predictRolling(predictor, spec, observed, future); }, 0.0, 1,
                      0);  // eval_b256 warmed the same path up
    emit(o, arch, preset, ("rolling_1500" + suffix).c_str(), kRollingBatch, t, starts);
  };
  if (o.onlyTrainBatch) return;
  benchInference("");
  // What the viewer runs by default (--precision auto) on a CPU with native bfloat16.
  if (cpuHasNativeBfloat16()) {
    predictor.setPrecision(Precision::BFloat16);
    benchInference("_bf16");
  }
}

// Both models' rolling prediction as the viewer makes it when it has two threads or more: each
// model on a thread of its own with half of them (model/thread_budget.h), at the same time.
void benchBothModels(const Options& o, const std::string& preset) {
  struct Model {
    ModelSpec spec;
    std::vector<float> observed, future;
  };
  std::vector<Model> models(2);
  std::vector<GcnPredictor> predictors;
  const char* archs[] = {"ltd", "dense"};
  for (int i = 0; i < 2; ++i) {
    Model& m = models[size_t(i)];
    std::shared_ptr<GcnNet> net = benchNet(o, archs[i], preset, m.spec);
    m.observed = rollingInputs(syntheticClip(kClipFrames, m.spec.nodeCount), m.spec);
    predictors.push_back(benchPredictor(net, m.spec));
  }
  auto concurrentPass = [&] {
    std::vector<std::thread> workers;
    for (size_t i = 0; i < models.size(); ++i)
      workers.emplace_back([&, i] {
        useThreadsOnThisThread(std::max(1, o.threads / 2));
        predictRolling(predictors[i], models[i].spec, models[i].observed, models[i].future);
      });
    for (std::thread& w : workers) w.join();
  };
  const int starts = kClipFrames - models[0].spec.seqLen() + 1;
  for (bool bf16 : {false, true}) {
    if (bf16 && !cpuHasNativeBfloat16()) break;
    for (GcnPredictor& p : predictors)
      p.setPrecision(bf16 ? Precision::BFloat16 : Precision::Float32);
    // One untimed pass makes the primitives for the workers' thread count.
    Timing t = timeIt(concurrentPass, 0.0, 1, 1);
    emit(o, "both", preset, bf16 ? "rolling_1500_both_bf16" : "rolling_1500_both", kRollingBatch, t,
         starts);
  }
}

// siMLPe of preset h36m-3d-50-25 with seeded uniform weights (timings do not depend on values;
// the layer norms keep every activation in range).
SimlpePredictor benchSimlpe(ModelSpec& spec) {
  spec.arch = Arch::Simlpe;
  applyPreset(kSimlpePreset, spec);
  applyArchDefaults(spec);
  SimlpeWeights w = SimlpeWeights::zeros(spec);
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> u(-0.2f, 0.2f);
  for (SimlpeTensor& t : simlpeTensors(w)) {
    long long n = 1;
    for (auto d : t.shape) n *= d;
    for (long long i = 0; i < n; ++i) t.values[i] = u(rng);
  }
  for (float& a : w.alpha) a += 1.0f;
  PredictorInfo info;
  info.spec = spec;
  info.jointSet = *mocast::motion::findJointSet(spec.jointSet);
  return SimlpePredictor(std::make_shared<const SimlpeNet>(w, spec.stepN), info);
}

// siMLPe's rows: one network call and the rolled 25 frames at batch 1, batch 256, and every
// window start of the clip, as for the GCNs (float32 only: siMLPe has no bfloat16 path).
void benchSimlpeRows(const Options& o) {
  ModelSpec spec;
  SimlpePredictor predictor = benchSimlpe(spec);
  const int n = spec.nodeCount, inN = spec.inputN, outN = spec.outputN;
  const std::vector<float> clip = syntheticClip(kClipFrames, n);
  {
    SimlpeNet::Scratch scratch = predictor.net().makeScratch();
    std::vector<float> window(size_t(inN) * n), out(size_t(spec.stepN) * n);
    for (size_t i = 0; i < window.size(); ++i) window[i] = clip[i] * 0.001f;
    Timing t = timeIt([&] { predictor.net().step(window.data(), out.data(), spec.stepN, scratch); },
                      o.minSeconds, 20);
    emit(o, "simlpe", kSimlpePreset, "eval_b1_step", 1, t, 1);
  }
  for (int batch : {1, 256}) {
    auto obs = windows(clip, n, batch, inN).contiguous();
    std::vector<float> out(size_t(batch) * outN * n);
    Timing t = timeIt([&] { predictor.predictNodes(obs.data_ptr<float>(), batch, out.data()); },
                      o.minSeconds, batch == 1 ? 20 : 1);
    emit(o, "simlpe", kSimlpePreset, batch == 1 ? "eval_b1" : "eval_b256", batch, t, batch);
  }
  const std::vector<float> observed = rollingInputs(clip, spec);
  std::vector<float> future(size_t(kRollingBatch) * outN * n);
  const int starts = kClipFrames - spec.seqLen() + 1;
  Timing t = timeIt(
      [&] {
        for (int s = 0; s < starts; s += kRollingBatch)
          predictor.predictNodes(&observed[size_t(s) * inN * n],
                                 std::min(kRollingBatch, starts - s), future.data());
      },
      0.0, 1, 0);
  emit(o, "simlpe", kSimlpePreset, "rolling_1500", kRollingBatch, t, starts);
}

// A BVH collection with its own joints (the config's training files): the load as the trainer
// does it (own joint set, every file through MappedMotion at 25 Hz), then the trainer's step at
// batch 16 on its windows in a fixed shuffled order, batch filled from the sequences each step.
// The network is the default one (hidden 256, 12 stages), as in the other rows, not the config's.
int benchBvh(const Options& o) {
  auto config = readTrainConfig(o.bvhConfig);
  if (!config) return std::fprintf(stderr, "%s\n", config.error().format().c_str()), 2;
  if (!o.bvhData.empty()) config->dataDir = o.bvhData;
  if (config->spec.jointSet != mocast::motion::kCollectionJointSet) {
    std::fprintf(stderr, "bench_model: %s must have \"joint_set\": \"collection\"\n",
                 o.bvhConfig.c_str());
    return 2;
  }
  mocast::motion::JointSet set;
  LoadedSplit split;
  auto load = [&]() -> bool {
    auto own = collectionJointSet(config->dataDir, config->trainFiles.front());
    if (!own) return std::fprintf(stderr, "%s\n", own.error().format().c_str()), false;
    auto loaded = loadBvhSplit(config->dataDir, config->trainFiles, *own, {}, "");
    if (!loaded) return std::fprintf(stderr, "%s\n", loaded.error().format().c_str()), false;
    set = std::move(*own), split = std::move(*loaded);
    return true;
  };
  if (!load()) return 2;
  double frames = 0;
  for (const auto& p : split.sequences) frames += p.frames;
  emit(o, "-", kBvhLabel, "bvh_load", 0, timeIt([&] { load(); }, o.minSeconds, 1), frames);

  const int n = set.nodeCount(), T = config->spec.seqLen(), inN = config->spec.inputN,
            outN = config->spec.outputN, batch = 16;
  std::vector<std::vector<float>> nodes;
  std::vector<std::pair<int, int>> windows;  // (sequence, first frame)
  for (const auto& p : split.sequences) {
    std::vector<float> seq(size_t(p.frames) * n);
    for (int f = 0; f < p.frames; ++f)
      for (size_t k = 0; k < set.used.size(); ++k)
        std::memcpy(&seq[size_t(f) * n + 3 * k], p.at(f, set.used[k]), 3 * sizeof(float));
    for (int s = 0; s + T <= p.frames; ++s) windows.push_back({int(nodes.size()), s});
    nodes.push_back(std::move(seq));
  }
  std::mt19937 shuffleRng(1);
  std::shuffle(windows.begin(), windows.end(), shuffleRng);
  for (const std::string& arch : o.archs) {
    ModelSpec spec;
    spec.arch = arch == "dense" ? Arch::Dense : Arch::Ltd;
    spec.jointSet = set.name, spec.nodeCount = n;
    spec.inputN = inN, spec.outputN = outN, spec.dctN = config->spec.dctN;
    torch::manual_seed(1);
    std::shared_ptr<GcnNet> net = makeNet(spec);
    const DctBasis dct = DctBasis::make(T, spec.dctN);
    torch::optim::Adam optimizer(net->parameters(), torch::optim::AdamOptions(5e-4));
    net->train();
    std::vector<float> buffer(size_t(batch) * T * n);
    size_t next = 0;
    Timing t = timeIt(
        [&] {
          for (int b = 0; b < batch; ++b, next = (next + 1) % windows.size()) {
            auto [seq, start] = windows[next];
            std::memcpy(&buffer[size_t(b) * T * n], &nodes[size_t(seq)][size_t(start) * n],
                        sizeof(float) * size_t(T) * n);
          }
          auto target = torch::from_blob(buffer.data(), {batch, T, n}, torch::kFloat32);
          trainStep(*net, optimizer, target, dct, inN, outN);
        },
        o.minSeconds, 5);
    emit(o, arch, kBvhLabel, "train_bvh_b16", batch, t, batch);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  // The heap policy and tensor cache of `mocast train` and `mocast eval` (the plugin installs the
  // cache), whose speed this measures.
  mocast::setHeapUse(mocast::HeapUse::Batch);
  mocast::model::installTensorCache();
  Options o;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "bench_model: %s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--threads")
      o.threads = std::atoi(value().c_str());
    else if (a == "--round")
      o.round = std::atoi(value().c_str());
    else if (a == "--min-seconds")
      o.minSeconds = std::atof(value().c_str());
    else if (a == "--arch")
      o.archs.push_back(value());
    else if (a == "--preset")
      o.presets.push_back(value());
    else if (a == "--bvh-config")
      o.bvhConfig = value();
    else if (a == "--bvh-data")
      o.bvhData = value();
    else if (a == "--no-training")
      o.training = false;
    else if (a == "--growth")
      o.denseGrowth = std::atoi(value().c_str());
    else if (a == "--blocks")
      o.denseBlocks = std::atoi(value().c_str());
    else if (a == "--train-batch")
      o.onlyTrainBatch = std::atoi(value().c_str());
    else {
      std::fprintf(stderr, "bench_model: unknown option %s\n", a.c_str());
      return 2;
    }
  }
  if (o.archs.empty()) o.archs = {"ltd", "dense", "simlpe"};
  const auto has = [](const std::vector<std::string>& v, const std::string& x) {
    return std::find(v.begin(), v.end(), x) != v.end();
  };
  // siMLPe runs on its own preset, once, unless --preset names others only.
  const bool simlpe =
      has(o.archs, "simlpe") && (o.presets.empty() || has(o.presets, kSimlpePreset));
  o.archs.erase(std::remove(o.archs.begin(), o.archs.end(), "simlpe"), o.archs.end());
  const bool defaultPresets = o.presets.empty();
  o.presets.erase(std::remove(o.presets.begin(), o.presets.end(), kSimlpePreset), o.presets.end());
  if (defaultPresets) o.presets = {"cmu-3d-10-25", "h36m-3d-10-10"};
  // Both intra-op and inter-op pools fixed, as model_peer.py does with torch.set_num_threads.
  at::set_num_threads(o.threads);
  at::set_num_interop_threads(1);
  for (const auto& preset : o.presets) {
    ModelSpec probe;
    if (!applyPreset(preset, probe)) {
      std::fprintf(stderr, "bench_model: unknown preset %s\n", preset.c_str());
      return 2;
    }
    for (const auto& arch : o.archs) benchOne(o, arch, preset);
    if (o.threads >= 2 && has(o.archs, "ltd") && has(o.archs, "dense") && !o.onlyTrainBatch)
      benchBothModels(o, preset);
  }
  if (simlpe && !o.onlyTrainBatch) benchSimlpeRows(o);
  return o.bvhConfig.empty() ? 0 : benchBvh(o);
}
