// The mocast_model plugin: implements ModelApi (model_api.h) on top of LibTorch. Loaded by the
// app with dlopen; everything that needs LibTorch is reached from here.
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <malloc.h>

#include <ATen/Parallel.h>

#include "model/gcn_predictor.h"
#include "model/model_api.h"
#include "model/trainer.h"
#include "motion/file_io.h"
#include "motion/joint_set.h"

namespace mocast::model {

namespace fs = std::filesystem;

namespace {

Status importPytorchFile(const ImportRequest& r) {
  ModelSpec spec;
  std::string dataset;
  if (r.arch == "ltd") spec.arch = Arch::Ltd;
  else if (r.arch == "dense") spec.arch = Arch::Dense;
  else return makeError("command-line", 1, 0, "--arch must be ltd or dense", "e.g. --arch ltd");
  if (!applyPreset(r.preset, spec, &dataset))
    return makeError("command-line", 1, 0, "unknown --preset '" + r.preset + "'",
                     "use h36m-3d-10-10, h36m-3d-10-25 or cmu-3d-10-25");
  auto bytes = readWholeFile(r.file, size_t(2) << 30);
  if (!bytes) return bytes.error();
  std::string converted;
  std::string source = r.file;
  if (sniffCheckpointFile(*bytes) == CheckpointFileKind::LegacyPickle) {
    // Legacy files need PyTorch itself; Debian's python3-torch converts them when present.
    std::string tmp = temporaryPathFor((fs::temp_directory_path() / "mocast-legacy.pt").string());
    std::string tool = "tools/convert_legacy_checkpoint.py";
    std::string command = "/usr/bin/python3 " + tool + " '" + r.file + "' '" + tmp + "' >/dev/null 2>&1";
    bool ok = fs::exists(tool) && fs::exists("/usr/bin/python3") && std::system(command.c_str()) == 0;
    if (!ok)
      return makeError(r.file, 0, 0, "legacy (pre-1.6) PyTorch checkpoint, and it could not be converted here",
                       "install python3-torch and run: /usr/bin/python3 tools/convert_legacy_checkpoint.py " + r.file + " converted.pt");
    auto convertedBytes = readWholeFile(tmp, size_t(2) << 30);
    std::remove(tmp.c_str());
    if (!convertedBytes) return convertedBytes.error();
    *bytes = std::move(*convertedBytes);
    source = r.file + " (converted from the legacy format)";
  }
  auto weights = readStateDictBytes(*bytes, r.file);
  if (!weights) return weights.error();
  auto net = makeNet(spec);
  MOCAST_TRY(applyStateDict(*net, *weights, r.file));
  CheckpointMeta meta;
  meta.name = r.name.empty() ? r.arch + "-" + r.preset + "-imported" : r.name;
  meta.spec = spec;
  meta.dataset = dataset;
  auto set = motion::findJointSet(spec.jointSet);
  meta.skeleton = dataset;
  meta.skeletonJoints = set->skeletonJoints;
  meta.training = {{"command", r.commandLine}, {"imported_from", source}, {"layout", weights->layout}};
  return saveCheckpoint(r.outDir, *net, meta, r.half);
}

Status pack(const std::string& inDir, const std::string& outDir, bool half) {
  auto meta = readMeta(inDir);
  if (!meta) return meta.error();
  auto predictor = loadGcnPredictor(inDir);
  if (!predictor) return predictor.error();
  CheckpointMeta m = *meta;
  return saveCheckpoint(outDir, (*predictor)->net(), m, half);
}

class TorchModelApi final : public ModelApi {
 public:
  Result<std::unique_ptr<Predictor>> loadPredictor(const std::string& dir) override {
    auto p = loadGcnPredictor(dir);
    if (!p) return p.error();
    return std::unique_ptr<Predictor>(std::move(*p));
  }
  int train(const TrainRequest& request) override { return runTraining(request); }
  Status importPytorch(const ImportRequest& request) override { return importPytorchFile(request); }
  Status packCheckpoint(const std::string& in, const std::string& out, bool half) override { return pack(in, out, half); }
  void setThreads(int threads) override { at::set_num_threads(threads); }
};

}  // namespace

}  // namespace mocast::model

extern "C" mocast::model::ModelApi* mocast_model_api_v1() {
  // LibTorch allocates and frees megabyte tensors every layer. glibc would hand each back to the
  // kernel and page-fault it in again on the next step (2.4x slower training, measured): keep
  // freed memory in the heap instead.
  static const bool tuned = [] {
    mallopt(M_MMAP_THRESHOLD, 512 << 20);
    mallopt(M_TRIM_THRESHOLD, 1 << 30);
    mallopt(M_TOP_PAD, 64 << 20);
    return true;
  }();
  (void)tuned;
  static mocast::model::TorchModelApi api;
  return &api;
}
