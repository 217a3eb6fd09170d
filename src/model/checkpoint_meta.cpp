// meta.json and atomic checkpoint folders (see checkpoint_meta.h).
#include "model/checkpoint_meta.h"

#include <filesystem>
#include <fstream>

#include "base/file_io.h"
#include "base/json_text.h"
#include "model/joint_set_meta.h"
#include "motion/joint_set.h"

namespace mocast::model {

namespace fs = std::filesystem;

nlohmann::json metaToJson(const CheckpointMeta& m) {
  const ModelSpec& s = m.spec;
  nlohmann::json hyper = {{"hidden", s.hidden}, {"num_stage", s.numStage}, {"dropout", s.dropout}};
  if (s.arch == Arch::Dense) {
    hyper["first_layer"] = kDenseFirstLayerNames[s.firstLayer];
    hyper["growth"] = s.growth;
    hyper["leaky_slope"] = s.leakySlope;
  }
  if (s.arch == Arch::Simlpe) hyper["step_n"] = s.stepN;
  if (s.padding != ObservedPadding::LastFrame) hyper["padding"] = kObservedPaddingNames[s.padding];
  nlohmann::json j = {{"magic", kCheckpointMagic},
                      {"format_version", kCheckpointVersion},
                      {"name", m.name},
                      {"arch", archName(s.arch)},
                      {"hyper", hyper},
                      {"node_n", s.nodeCount},
                      {"dct_n", s.dctN},
                      {"input_n", s.inputN},
                      {"output_n", s.outputN},
                      {"dataset", m.dataset},
                      {"joint_set", s.jointSet},
                      {"skeleton", {{"format", m.skeleton}, {"joints", m.skeletonJoints}}},
                      {"units", m.units},
                      {"fps", m.fps},
                      {"frame_step", m.frameStep},
                      {"fps_convention", m.fpsConvention},
                      {"parameters", m.parameters},
                      {"weights", {{"file", m.weightsFile}, {"dtype", m.weightsDtype}}},
                      {"training", m.training},
                      {"evaluation", m.evaluation}};
  if (s.jointSet == motion::kCollectionJointSet) j["joints"] = ownJointsToJson(m.jointSet);
  if (!m.source.empty()) j["source"] = m.source;
  return j;
}

namespace {

struct Reader {
  const nlohmann::json& j;
  const std::string& path;
  Error bad(const std::string& key, const std::string& want) const {
    return makeError(
        path, 0, 0, "meta.json: '" + key + "' " + want,
        "meta.json is written by mocast train/import-pytorch; re-create the checkpoint");
  }
  template <class T>
  Status get(const nlohmann::json& obj, const std::string& key, T& out,
             const std::string& want) const {
    auto it = obj.find(key);
    if (it == obj.end()) return bad(key, "is missing");
    try {
      out = it->get<T>();
    } catch (const nlohmann::json::exception&) {
      return bad(key, want);
    }
    return okStatus();
  }
};

// siMLPe's sizes follow from its window (docs/models.md §12.2): width = nodes, DCT over the
// observed frames, at most input_n frames per call.
Status checkSimlpeShape(const Reader& r, const ModelSpec& s) {
  if (s.hidden != s.nodeCount)
    return r.bad("hyper.hidden", "is " + std::to_string(s.hidden) + "; siMLPe's width is node_n (" +
                                     std::to_string(s.nodeCount) + ")");
  if (s.dctN != s.inputN)
    return r.bad("dct_n", "is " + std::to_string(s.dctN) + "; siMLPe's DCT covers input_n (" +
                              std::to_string(s.inputN) + ") frames");
  if (s.stepN < 1 || s.stepN > s.inputN)
    return r.bad("hyper.step_n", "is " + std::to_string(s.stepN) + "; expected 1 to input_n");
  return okStatus();
}

}  // namespace

namespace {

Status checkHeader(const Reader& r) {
  const nlohmann::json& j = r.j;
  if (!j.is_object()) return r.bad("(top level)", "must be an object");
  std::string magic;
  MOCAST_TRY(r.get(j, "magic", magic, "must be a string"));
  if (magic != kCheckpointMagic)
    return r.bad("magic", "is '" + magic + "', not '" + kCheckpointMagic + "'");
  int version = 0;
  MOCAST_TRY(r.get(j, "format_version", version, "must be an integer"));
  if (version != kCheckpointVersion)
    return makeError(r.path, 0, 0,
                     "meta.json format_version " + std::to_string(version) +
                         " is not supported (this mocast reads " +
                         std::to_string(kCheckpointVersion) + ")",
                     "use the mocast version that wrote this checkpoint, or re-train");
  return okStatus();
}

// The name, the architecture and the window's sizes.
Status readShape(const Reader& r, CheckpointMeta& m) {
  const nlohmann::json& j = r.j;
  std::string arch;
  MOCAST_TRY(r.get(j, "name", m.name, "must be a string"));
  MOCAST_TRY(r.get(j, "arch", arch, "must be a string"));
  std::optional<Arch> parsedArch = parseTrainableArch(arch);
  if (!parsedArch) return r.bad("arch", "is '" + arch + "'; expected " + kCheckpointArchChoices);
  m.spec.arch = *parsedArch;
  MOCAST_TRY(r.get(j, "node_n", m.spec.nodeCount, "must be an integer"));
  MOCAST_TRY(r.get(j, "dct_n", m.spec.dctN, "must be an integer"));
  MOCAST_TRY(r.get(j, "input_n", m.spec.inputN, "must be an integer"));
  MOCAST_TRY(r.get(j, "output_n", m.spec.outputN, "must be an integer"));
  MOCAST_TRY(r.get(j, "joint_set", m.spec.jointSet, "must be a string"));
  return r.get(j, "dataset", m.dataset, "must be a string");
}

// "hyper": the layer sizes, and each architecture's own settings.
Status readHyper(const Reader& r, ModelSpec& spec) {
  if (!r.j.contains("hyper") || !r.j["hyper"].is_object())
    return r.bad("hyper", "must be an object");
  const auto& h = r.j["hyper"];
  MOCAST_TRY(r.get(h, "hidden", spec.hidden, "must be an integer"));
  MOCAST_TRY(r.get(h, "num_stage", spec.numStage, "must be an integer"));
  MOCAST_TRY(r.get(h, "dropout", spec.dropout, "must be a number"));
  if (spec.arch == Arch::Dense) {
    std::string first;
    MOCAST_TRY(r.get(h, "first_layer", first, "must be a string"));
    std::optional<DenseFirstLayer> parsedFirst = kDenseFirstLayerNames.parse(first);
    if (!parsedFirst) return r.bad("hyper.first_layer", "must be keep or bottleneck");
    spec.firstLayer = *parsedFirst;
    MOCAST_TRY(r.get(h, "growth", spec.growth, "must be an integer"));
    MOCAST_TRY(r.get(h, "leaky_slope", spec.leakySlope, "must be a number"));
  }
  if (spec.arch == Arch::Simlpe) MOCAST_TRY(r.get(h, "step_n", spec.stepN, "must be an integer"));
  if (h.contains("padding")) {  // absent: LearnTrajDep's last-frame padding
    std::string padding;
    MOCAST_TRY(r.get(h, "padding", padding, "must be a string"));
    std::optional<ObservedPadding> parsed = kObservedPaddingNames.parse(padding);
    if (!parsed) return r.bad("hyper.padding", "must be " + kObservedPaddingNames.choices());
    spec.padding = *parsed;
  }
  return okStatus();
}

Status checkLimits(const Reader& r, const ModelSpec& spec) {
  auto limits = [&](const std::string& key, int v, int lo, int hi) -> Status {
    if (v < lo || v > hi)
      return r.bad(key, "is " + std::to_string(v) + "; expected " + std::to_string(lo) + " to " +
                            std::to_string(hi));
    return okStatus();
  };
  MOCAST_TRY(limits("input_n", spec.inputN, 1, 1000));
  MOCAST_TRY(limits("output_n", spec.outputN, 1, 1000));
  MOCAST_TRY(limits("dct_n", spec.dctN, 1, spec.inputN + spec.outputN));
  MOCAST_TRY(limits("hyper.hidden", spec.hidden, 1, 8192));
  MOCAST_TRY(limits("hyper.num_stage", spec.numStage, 0, 256));
  if (spec.arch == Arch::Dense) MOCAST_TRY(limits("hyper.growth", spec.growth, 1, 8192));
  if (spec.arch == Arch::Simlpe) MOCAST_TRY(checkSimlpeShape(r, spec));
  return okStatus();
}

// The joint set named (or, for a collection, listed), which must give node_n nodes.
Status readJointSet(const Reader& r, CheckpointMeta& m) {
  const nlohmann::json& j = r.j;
  if (m.spec.jointSet == motion::kCollectionJointSet) {
    MOCAST_ASSIGN_OR_RETURN(
        auto own, ownJointsFromJson(j.contains("joints") ? j["joints"] : nlohmann::json(), r.path));
    m.jointSet = std::move(own);
    m.skeleton = "bvh";
  } else if (auto set = motion::findJointSet(m.spec.jointSet)) {
    m.jointSet = *set;
    m.skeleton = set->skeleton == motion::Format::H36m ? "h36m" : "cmu";
  } else {
    return r.bad("joint_set",
                 "is '" + m.spec.jointSet +
                     "', which this mocast does not know (h36m-22, cmu-25, collection)");
  }
  if (m.jointSet.nodeCount() != m.spec.nodeCount)
    return r.bad("node_n", "is " + std::to_string(m.spec.nodeCount) + " but joint set " +
                               m.jointSet.name + " has " + std::to_string(m.jointSet.nodeCount()) +
                               " nodes");
  m.skeletonJoints = m.jointSet.skeletonJoints;
  return okStatus();
}

// What the model needs no check for: rates, sizes, the weights file and the records.
Status readDescription(const Reader& r, CheckpointMeta& m) {
  const nlohmann::json& j = r.j;
  if (j.contains("units") && j["units"].is_string()) m.units = j["units"];
  if (j.contains("fps") && j["fps"].is_number()) m.fps = j["fps"];
  if (j.contains("frame_step")) {
    if (!j["frame_step"].is_number_integer() || j["frame_step"].get<int>() < 1 ||
        j["frame_step"].get<int>() > 12)
      return r.bad("frame_step", "must be a whole number from 1 to 12");
    m.frameStep = j["frame_step"];
  }
  if (j.contains("fps_convention") && j["fps_convention"].is_string())
    m.fpsConvention = j["fps_convention"];
  if (j.contains("parameters") && j["parameters"].is_number_integer())
    m.parameters = j["parameters"];
  if (j.contains("weights") && j["weights"].is_object()) {
    const auto& w = j["weights"];
    if (w.contains("file") && w["file"].is_string()) m.weightsFile = w["file"];
    if (w.contains("dtype") && w["dtype"].is_string()) m.weightsDtype = w["dtype"];
  }
  if (m.weightsFile.find('/') != std::string::npos || m.weightsFile.find("..") != std::string::npos)
    return r.bad("weights.file", "must be a file name inside the checkpoint folder");
  if (j.contains("source") && j["source"].is_object()) m.source = j["source"];
  if (j.contains("training")) m.training = j["training"];
  if (j.contains("evaluation")) m.evaluation = j["evaluation"];
  return okStatus();
}

}  // namespace

Result<CheckpointMeta> metaFromJson(const nlohmann::json& j, const std::string& path) {
  Reader r{j, path};
  MOCAST_TRY(checkHeader(r));
  CheckpointMeta m;
  MOCAST_TRY(readShape(r, m));
  MOCAST_TRY(readHyper(r, m.spec));
  MOCAST_TRY(checkLimits(r, m.spec));
  MOCAST_TRY(readJointSet(r, m));
  MOCAST_TRY(readDescription(r, m));
  return m;
}

std::string resolveCheckpointFolder(const std::string& dir) {
  std::error_code ec;
  if (fs::is_directory(dir, ec)) return dir;
  std::string previous = dir + ".previous";
  if (fs::is_directory(previous, ec)) return previous;
  return dir;
}

Result<CheckpointMeta> readMeta(const std::string& checkpointDir) {
  std::string dir = resolveCheckpointFolder(checkpointDir);
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    return makeError(
        checkpointDir, 0, 0, "checkpoint folder not found",
        "a checkpoint is a folder with meta.json and weights.pt (see assets/checkpoints/)");
  std::string path = dir + "/meta.json";
  MOCAST_ASSIGN_OR_RETURN(auto text, readWholeFile(path, 64 << 20));
  MOCAST_ASSIGN_OR_RETURN(auto j,
                          parseJsonText(path, text, "meta.json", "re-create the checkpoint"));
  return metaFromJson(j, path);
}

Status writeCheckpointFolder(const std::string& dir,
                             const std::map<std::string, std::string>& files) {
  fs::path target(dir);
  std::error_code ec;
  if (target.has_parent_path() && !fs::is_directory(target.parent_path(), ec))
    fs::create_directories(target.parent_path(), ec);
  std::string staging = temporaryPathFor(dir);
  fs::create_directories(staging, ec);
  if (ec)
    return makeError(dir, 0, 0, "cannot create " + staging + ": " + ec.message(),
                     "check that the folder is writable");
  for (const auto& [name, bytes] : files) {
    std::ofstream out(staging + "/" + name, std::ios::binary);
    out.write(bytes.data(), std::streamsize(bytes.size()));
    out.flush();
    if (!out) {
      fs::remove_all(staging, ec);
      return makeError(dir, 0, 0, "cannot write " + name, "is the disk full?");
    }
  }
  // Swap: dir → dir.previous, staging → dir, drop dir.previous. A kill between the two renames
  // leaves dir.previous, which resolveCheckpointFolder() finds.
  std::string previous = dir + ".previous";
  fs::remove_all(previous, ec);
  if (fs::exists(dir, ec)) fs::rename(dir, previous, ec);
  if (ec) {
    fs::remove_all(staging, ec);
    return makeError(dir, 0, 0, "cannot replace the checkpoint folder", "check permissions");
  }
  fs::rename(staging, dir, ec);
  if (ec)
    return makeError(dir, 0, 0, "cannot move the new checkpoint into place: " + ec.message(),
                     "check permissions");
  fs::remove_all(previous, ec);
  return okStatus();
}

}  // namespace mocast::model
