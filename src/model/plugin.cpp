// The mocast_model plugin: implements ModelApi (model_api.h) on top of LibTorch. Loaded by the
// app with dlopen; everything that needs LibTorch is reached from here.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <dlfcn.h>

#include <ATen/Parallel.h>

#include <nlohmann/json.hpp>

#include "base/file_io.h"
#include "base/heap_policy.h"
#include "base/sha256.h"
#include "base/user_error.h"
#include "model/gcn_predictor.h"
#include "model/model_api.h"
#include "model/simlpe_predictor.h"
#include "model/tensor_cache.h"
#include "model/thread_budget.h"
#include "model/trainer.h"
#include "motion/joint_set.h"

namespace mocast::model {

namespace fs = std::filesystem;

namespace {

// tools/convert_legacy_checkpoint.py: beside $MOCAST_HOME, in the source tree above the plugin
// (build/libmocast_model.so → tools/), in an installed share/mocast, or under the working folder.
std::string findConvertTool() {
  const std::string rel = "tools/convert_legacy_checkpoint.py";
  std::vector<fs::path> roots;
  if (const char* home = std::getenv("MOCAST_HOME")) roots.emplace_back(home);
  Dl_info info;
  if (::dladdr(reinterpret_cast<void*>(&findConvertTool), &info) && info.dli_fname) {
    fs::path dir = fs::absolute(fs::path(info.dli_fname)).parent_path();
    for (int up = 0; up < 4 && !dir.empty(); ++up, dir = dir.parent_path()) {
      roots.push_back(dir);
      roots.push_back(dir / "share/mocast");
    }
  }
  roots.emplace_back(".");
  std::error_code ec;
  for (const fs::path& root : roots)
    if (fs::is_regular_file(root / rel, ec)) return (root / rel).string();
  return "";
}

std::string shellQuoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// Runs the conversion tool on a legacy file; the converted bytes, or why it failed.
Result<std::string> convertLegacyFile(const std::string& file) {
  const std::string python = "/usr/bin/python3";
  std::string tool = findConvertTool();
  std::string hint = "install python3-torch and run: " + python +
                     " tools/convert_legacy_checkpoint.py " + file +
                     " converted.pt, then import converted.pt";
  if (tool.empty() || !fs::exists(python))
    return makeError(
        file, 0, 0,
        "legacy (pre-1.6) PyTorch checkpoint, and " +
            std::string(tool.empty() ? "tools/convert_legacy_checkpoint.py was not found"
                                     : python + " is not installed"),
        hint);
  std::string tmp = temporaryPathFor((fs::temp_directory_path() / "mocast-legacy.pt").string());
  std::string log = tmp + ".log";
  std::string command = python + " " + shellQuoted(tool) + " " + shellQuoted(file) + " " +
                        shellQuoted(tmp) + " >" + shellQuoted(log) + " 2>&1";
  int status = std::system(command.c_str());
  auto output = readWholeFile(log, 1 << 20);
  std::remove(log.c_str());
  if (status != 0) {
    std::remove(tmp.c_str());
    std::string why = output ? *output : "";
    while (!why.empty() && (why.back() == '\n' || why.back() == ' ')) why.pop_back();
    size_t lastLine = why.find_last_of('\n');
    if (lastLine != std::string::npos) why = why.substr(lastLine + 1);
    return makeError(
        file, 0, 0,
        "legacy (pre-1.6) PyTorch checkpoint that " + tool + " could not convert" +
            (why.empty() ? std::string() : ": " + why),
        "the file is damaged or holds no state dict; check that torch.load(FILE) works in Python");
  }
  auto converted = readWholeFile(tmp, size_t(2) << 30);
  std::remove(tmp.c_str());
  return converted;
}

// The spec --arch and --preset name (a preset of its own for an arch that has one).
Result<ModelSpec> importSpec(const ImportRequest& r, std::string& dataset) {
  ModelSpec spec;
  std::optional<Arch> arch = parseTrainableArch(r.arch);
  if (!arch)
    return usageError("--arch must be " + std::string(kCheckpointArchChoices), "e.g. --arch ltd");
  spec.arch = *arch;
  std::string preset = r.preset.empty() ? std::string(defaultPreset(*arch)) : r.preset;
  if (preset.empty())
    return usageError("--arch " + r.arch + " needs a --preset", "use " + presetChoices());
  if (!applyPreset(preset, spec, &dataset))
    return usageError("unknown --preset '" + preset + "'", "use " + presetChoices());
  applyArchDefaults(spec);
  return spec;
}

// meta.json's "source": the --provenance object (repository, commit, file, licence, training
// data) with the sha256 of the file as read, which a provenance that names one must match.
Result<nlohmann::json> sourceRecord(const ImportRequest& r, std::string_view bytes) {
  nlohmann::json source = nlohmann::json::object();
  if (!r.provenanceFile.empty()) {
    MOCAST_ASSIGN_OR_RETURN(auto text, readWholeFile(r.provenanceFile, 1 << 20));
    source = nlohmann::json::parse(text, nullptr, false);
    if (!source.is_object())
      return makeError(r.provenanceFile, 0, 0, "provenance is not a JSON object",
                       "e.g. {\"repository\": \"owner/name\", \"commit\": \"...\", \"file\": "
                       "\"path/in/repo.pth\", \"licence\": {...}}");
  }
  const std::string sha = sha256Hex(bytes);
  if (source.contains("sha256") && source["sha256"] != sha)
    return makeError(
        r.file, 0, 0,
        "sha256 is " + sha + ", but " + r.provenanceFile + " names " + source["sha256"].dump(),
        "the provenance describes another file; check both paths");
  source["sha256"] = sha;
  if (!source.contains("file")) source["file"] = fs::path(r.file).filename().string();
  return source;
}

Status importPytorchFile(const ImportRequest& r) {
  std::string dataset;
  MOCAST_ASSIGN_OR_RETURN(ModelSpec spec, importSpec(r, dataset));
  MOCAST_ASSIGN_OR_RETURN(auto bytes, readWholeFile(r.file, size_t(2) << 30));
  MOCAST_ASSIGN_OR_RETURN(nlohmann::json sourceJson, sourceRecord(r, bytes));
  std::string source = r.file;
  if (sniffCheckpointFile(bytes) == CheckpointFileKind::LegacyPickle) {
    // Legacy files need PyTorch itself; Debian's python3-torch converts them when present.
    MOCAST_ASSIGN_OR_RETURN(auto convertedBytes, convertLegacyFile(r.file));
    bytes = std::move(convertedBytes);
    source = r.file + " (converted from the legacy format)";
  }
  MOCAST_ASSIGN_OR_RETURN(auto weights, readStateDictBytes(bytes, r.file));
  CheckpointMeta meta;
  const std::string preset = r.preset.empty() ? std::string(defaultPreset(spec.arch)) : r.preset;
  meta.name = r.name.empty() ? r.arch + "-" + preset + "-imported" : r.name;
  meta.spec = spec;
  meta.dataset = dataset;
  auto set = motion::findJointSet(spec.jointSet);
  meta.skeleton = dataset;
  meta.skeletonJoints = set->skeletonJoints;
  meta.jointSet = *set;
  meta.source = std::move(sourceJson);
  meta.training = {
      {"command", r.commandLine}, {"imported_from", source}, {"layout", weights.layout}};
  if (spec.arch == Arch::Simlpe) {
    // mocast writes its own weights.pt, in today's names, from the checked tensors.
    MOCAST_ASSIGN_OR_RETURN(auto w, simlpeWeightsFromStateDict(weights, spec, r.file));
    return saveSimlpeCheckpoint(r.outDir, w, meta, r.half);
  }
  auto net = makeNet(spec);
  MOCAST_TRY(applyStateDict(*net, weights, r.file));
  return saveCheckpoint(r.outDir, *net, meta, r.half);
}

Status pack(const std::string& inDir, const std::string& outDir, bool half) {
  MOCAST_ASSIGN_OR_RETURN(auto meta, readMeta(inDir));
  if (meta.spec.arch == Arch::Simlpe) {
    std::string path = resolveCheckpointFolder(inDir) + "/" + meta.weightsFile;
    MOCAST_ASSIGN_OR_RETURN(auto dict, readStateDict(path));
    MOCAST_ASSIGN_OR_RETURN(auto w, simlpeWeightsFromStateDict(dict, meta.spec, path));
    return saveSimlpeCheckpoint(outDir, w, meta, half);
  }
  MOCAST_ASSIGN_OR_RETURN(auto predictor, loadGcnPredictor(inDir));
  CheckpointMeta m = meta;
  return saveCheckpoint(outDir, predictor->net(), m, half);
}

// A checkpoint folder's predictor, by the architecture its meta.json names.
Result<std::unique_ptr<Predictor>> loadAnyPredictor(const std::string& dir, Precision precision) {
  MOCAST_ASSIGN_OR_RETURN(auto meta, readMeta(dir));
  if (meta.spec.arch == Arch::Simlpe) {
    MOCAST_ASSIGN_OR_RETURN(auto p, loadSimlpePredictor(dir, meta));
    return std::unique_ptr<Predictor>(std::move(p));
  }
  MOCAST_ASSIGN_OR_RETURN(auto p, loadGcnPredictor(dir, precision));
  return std::unique_ptr<Predictor>(std::move(p));
}

class TorchModelApi final : public ModelApi {
 public:
  Result<std::unique_ptr<Predictor>> loadPredictor(const std::string& dir,
                                                   Precision precision) override {
    return loadAnyPredictor(dir, precision);
  }
  Result<TrainOutcome> train(const TrainRequest& request) override {
    setHeapUse(HeapUse::Batch);
    return runTraining(request);
  }
  Status importPytorch(const ImportRequest& request) override { return importPytorchFile(request); }
  Status packCheckpoint(const std::string& in, const std::string& out, bool half) override {
    return pack(in, out, half);
  }
  void setThreads(int threads) override { at::set_num_threads(threads); }
  void useThreadsOnThisThread(int threads) override { model::useThreadsOnThisThread(threads); }
  std::size_t releaseCachedMemory() override { return releaseTensorCache(); }
};

}  // namespace

}  // namespace mocast::model

extern "C" mocast::model::ModelApi* mocast_model_api_v1() {
  static mocast::model::TorchModelApi api;
  mocast::model::installTensorCache();
  return &api;
}
