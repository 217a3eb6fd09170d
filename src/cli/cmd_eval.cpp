// `mocast eval --checkpoint DIR [--checkpoint DIR ...] [--zero-velocity] --data DIR
// [--protocol ltd8|hri256] [--json] [--list-windows]`: MPJPE per action at 80/160/320/400 ms
// (+560/1000 ms for 25-frame models), LearnTrajDep's way, beside the published numbers in
// configs/published/*.json, naming the actions the data cannot cover. Models of different input
// lengths predict the same frames. A folder of BVH files is scored on the test files its
// checkpoint was trained beside (meta.json training.bvh).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>

#include <nlohmann/json.hpp>

#include "base/file_io.h"
#include "base/heap_policy.h"
#include "cli/command_table.h"
#include "cli/eval_clips.h"
#include "cli/pick_options.h"
#include "cli/precision_option.h"
#include "model/bvh_collection.h"
#include "model/checkpoint_meta.h"
#include "model/evaluate.h"
#include "model/protocol.h"
#include "session/joint_maps.h"
#include "session/model_plugin.h"
#include "session/predictors.h"
#include "session/resources.h"

namespace mocast::app {

namespace fs = std::filesystem;

namespace {

struct EvalOptions {
  std::vector<std::string> checkpoints;
  bool zeroVelocity = false;
  std::string data;
  std::string protocol = "ltd8";
  bool json = false;
  bool listWindows = false;
  int threads = 0;
  int inputN = 10;
  // float32 by default: eval reports numbers to compare with the published ones.
  model::Precision precision = model::Precision::Float32;
};

Result<model::Dataset> datasetOfFolder(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    return makeError(dir, 0, 0, "data folder not found",
                     "e.g. --data ../shared/data/h36m or --data ../shared/data/cmu");
  if (fs::is_directory(dir + "/S5", ec) || fs::is_directory(dir + "/S1", ec))
    return model::Dataset::H36m;
  if (fs::is_directory(dir + "/test", ec)) return model::Dataset::Cmu;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.path().extension() == ".bvh") return model::Dataset::Bvh;
  return makeError(dir, 0, 0,
                   "not an H3.6M (S1/, S5/ ...), CMU (train/, test/) or BVH (*.bvh) data folder",
                   "e.g. --data ../shared/data/h36m or --data ../shared/data/cmu");
}

// A BVH folder's test set: the test files and map the first BVH-trained checkpoint records when
// the folder holds them all, else every file through the detected map.
Result<model::TestSet> bvhTestSet(const std::string& folder,
                                  const std::vector<std::string>& checkpoints,
                                  const motion::JointSet& set, int inputN) {
  MOCAST_ASSIGN_OR_RETURN(auto listed, model::listBvhFolder(folder));
  std::vector<std::string> files = listed;
  std::string map;
  for (const std::string& c : checkpoints) {
    auto meta = model::readMeta(c);
    if (!meta || !meta->training.contains("bvh")) continue;
    const auto& b = meta->training["bvh"];
    auto test = b.value("test_files", std::vector<std::string>{});
    bool all = !test.empty();
    for (const auto& f : test)
      all = all && std::find(listed.begin(), listed.end(), f) != listed.end();
    if (all)
      files = test, map = b.value("joint_map", std::string());
    else
      std::fprintf(stderr, "note: %s's test files are not all in %s; evaluating every file\n",
                   c.c_str(), folder.c_str());
    break;
  }
  MOCAST_ASSIGN_OR_RETURN(auto maps, shippedJointMaps());
  return model::buildBvhTestSet(folder, files, set, maps, map, inputN);
}

struct PublishedRow {
  std::string model, action;
  std::vector<std::optional<double>> mpjpe;
};

// Published rows for this dataset and protocol, aligned to `horizonsMs`.
std::vector<PublishedRow> publishedRows(const std::string& dataset, const std::string& protocol,
                                        const std::vector<int>& horizonsMs,
                                        const std::vector<std::string>& evaluatedActions) {
  std::vector<PublishedRow> rows;
  std::string dir = resourcePath("configs/published");
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return rows;
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.path().extension() == ".json") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (const fs::path& f : files) {
    auto text = readWholeFile(f.string(), 1 << 20);
    if (!text) continue;
    nlohmann::json j = nlohmann::json::parse(*text, nullptr, false);
    if (j.is_discarded() || j.value("protocol", "") != protocol || !j.contains("datasets") ||
        !j["datasets"].contains(dataset))
      continue;
    const auto& d = j["datasets"][dataset];
    std::vector<int> ms = d.value("horizons_ms", std::vector<int>{});
    auto align = [&](const nlohmann::json& values) {
      std::vector<std::optional<double>> out(horizonsMs.size());
      for (size_t h = 0; h < horizonsMs.size(); ++h)
        for (size_t k = 0; k < ms.size() && k < values.size(); ++k)
          if (ms[k] == horizonsMs[h] && values[k].is_number()) out[h] = values[k].get<double>();
      return out;
    };
    std::string name = j.value("model", f.stem().string());
    std::vector<double> sum(horizonsMs.size(), 0.0);
    std::vector<int> count(horizonsMs.size(), 0);
    for (const std::string& action : evaluatedActions) {
      if (!d.contains("actions") || !d["actions"].contains(action)) continue;
      PublishedRow r{name, action, align(d["actions"][action])};
      for (size_t h = 0; h < r.mpjpe.size(); ++h)
        if (r.mpjpe[h]) sum[h] += *r.mpjpe[h], ++count[h];
      rows.push_back(r);
    }
    PublishedRow same{name, "average (same actions)", {}};
    for (size_t h = 0; h < horizonsMs.size(); ++h)
      same.mpjpe.push_back(count[h] == int(evaluatedActions.size()) && count[h] > 0
                               ? std::optional<double>(sum[h] / count[h])
                               : std::nullopt);
    if (d.contains("actions") && !d["actions"].empty()) rows.push_back(same);
    if (d.contains("average")) {
      // A paper that gives averages only says over how many actions ("average_actions").
      std::string over = d.contains("average_actions") ? d["average_actions"].dump() : "all";
      rows.push_back({name, "average (as published, " + over + " actions)", align(d["average"])});
    }
  }
  return rows;
}

nlohmann::json valuesJson(const std::vector<std::optional<double>>& v) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& x : v)
    a.push_back(x ? nlohmann::json(std::round(*x * 1000) / 1000) : nlohmann::json(nullptr));
  return a;
}

// Column widths of the text table, wide enough for its longest label.
struct TableWidths {
  int action = 24;
  int model = 36;
};

void printRow(const TableWidths& w, const std::string& action, const std::string& model,
              const std::vector<std::optional<double>>& v) {
  std::printf("%-*s %-*s", w.action, action.c_str(), w.model, model.c_str());
  for (const auto& x : v) {
    if (x)
      std::printf(" %7.1f", *x);
    else
      std::printf(" %7s", "-");
  }
  std::printf("\n");
}

// The data folder's dataset and the protocol named by --protocol, which must suit it.
Status checkDataAndProtocol(const EvalOptions& o, model::Dataset& dataset,
                            model::Protocol& protocol) {
  if (o.protocol != "ltd8" && o.protocol != "hri256")
    return usageError("--protocol must be ltd8 or hri256",
                      "ltd8: LearnTrajDep's 8 windows per action; hri256: 256");
  protocol = o.protocol == "ltd8" ? model::Protocol::Ltd8 : model::Protocol::Hri256;
  MOCAST_ASSIGN_OR_RETURN(dataset, datasetOfFolder(o.data));
  if (dataset == model::Dataset::Bvh && protocol != model::Protocol::Ltd8)
    return usageError("the hri256 protocol is defined for H3.6M only",
                      "use --protocol ltd8 for BVH folders");
  return okStatus();
}

// --list-windows: the test windows the protocol draws, without any model.
int listTestWindows(const EvalOptions& o, model::Dataset dataset, model::Protocol protocol) {
  auto set = dataset == model::Dataset::Bvh
                 ? bvhTestSet(o.data, o.checkpoints, motion::h36m22(), o.inputN)
                 : model::buildTestSet(dataset, o.data, protocol, o.inputN, 0);
  if (!set) return reportError(set.error());
  if (!o.json) {
    for (const auto& w : set->windows)
      std::printf("%-18s %d %6d  %s\n", w.action.c_str(), w.subaction, w.firstFrame,
                  w.file.c_str());
    if (!set->incomplete.empty()) {
      std::printf("incomplete (not evaluated):");
      for (const auto& a : set->incomplete) std::printf(" %s", a.c_str());
      std::printf("\n");
    }
    return 0;
  }
  nlohmann::json windows = nlohmann::json::array();
  for (const auto& w : set->windows)
    windows.push_back({{"action", w.action},
                       {"subaction", w.subaction},
                       {"file", w.file},
                       {"first_frame", w.firstFrame}});
  std::cout << nlohmann::json{{"protocol", o.protocol},
                              {"dataset", model::datasetName(dataset)},
                              {"input_n", o.inputN},
                              {"windows", windows},
                              {"incomplete_actions", set->incomplete}}
                   .dump(1)
            << "\n";
  return 0;
}

// Every model predicts the data's joint set (BVH: the first model's); returns them with the
// longest input length among them, which the test windows observe (each model sees their end).
Result<std::vector<model::Predictor*>> checkModels(
    const std::vector<std::unique_ptr<model::Predictor>>& predictors, model::Dataset dataset,
    int& inputN) {
  std::vector<model::Predictor*> models;
  inputN = -1;
  for (const auto& p : predictors) {
    const auto& info = p->info();
    const std::string where = info.checkpoint.empty() ? info.name : info.checkpoint;
    const bool bvh = dataset == model::Dataset::Bvh;
    std::string expected = dataset == model::Dataset::H36m  ? "h36m-22"
                           : dataset == model::Dataset::Cmu ? "cmu-25"
                           : models.empty() ? info.jointSet.name  // BVH: any set, one for all
                                            : models.front()->info().jointSet.name;
    const bool same = bvh && !models.empty()
                          ? motion::sameJointSet(info.jointSet, models.front()->info().jointSet)
                          : info.jointSet.name == expected;
    const std::string nodes =
        std::to_string(info.jointSet.nodeCount()) + " nodes (" + info.jointSet.name + ")";
    if (!same && bvh)
      return makeError(where, 0, 0,
                       "checkpoint predicts " + nodes + ", other joints than the first model's (" +
                           expected + ")",
                       "evaluate models of one joint set together");
    if (!same)
      return makeError(where, 0, 0, "checkpoint expects " + nodes + "; this data gives " + expected,
                       "evaluate it on the dataset it was trained on");
    if (!models.empty() && info.frameStep != models.front()->info().frameStep)
      return makeError(where, 0, 0,
                       "checkpoint sees " + motion::everyNthFrame(info.frameStep) +
                           " of the files; the first model " +
                           motion::everyNthFrame(models.front()->info().frameStep),
                       "evaluate models of one frame step together");
    inputN = std::max(inputN, info.spec.inputN);
    models.push_back(p.get());
  }
  return models;
}

// Where models observe different numbers of frames, the table says how they were fed
// (docs/models.md §12.5); "" otherwise.
std::string inputLengthsNote(const std::vector<model::Predictor*>& models, int longest) {
  std::string lengths;
  bool mixed = false;
  for (const model::Predictor* m : models) {
    if (model::isBaseline(m->info().spec.arch)) continue;  // they need the last frames only
    mixed = mixed || m->info().spec.inputN != longest;
    lengths += (lengths.empty() ? "" : ", ") + m->info().name + " " +
               std::to_string(m->info().spec.inputN);
  }
  if (!mixed) return "";
  return "; each model observes its own number of frames (" + lengths +
         "), ending at the same frame, and all predict the same frames (the windows drawn for " +
         std::to_string(longest) + " observed frames)";
}

// What eval prints, in either form.
struct EvalReport {
  std::string dataset;  // its name
  model::TestSet set;
  model::EvalTable table;
  std::vector<PublishedRow> published;
  model::Precision precision = model::Precision::Float32;  // what the GCNs ran in
  std::string note;
};

void printEvalJson(const EvalOptions& o, const EvalReport& r) {
  nlohmann::json rows = nlohmann::json::array(), pub = nlohmann::json::array();
  for (const auto& row : r.table.rows)
    rows.push_back({{"model", row.model},
                    {"action", row.action},
                    {"mpjpe_mm", valuesJson(row.mpjpe)},
                    {"windows", row.windows}});
  for (const auto& row : r.published)
    pub.push_back(
        {{"model", row.model}, {"action", row.action}, {"mpjpe_mm", valuesJson(row.mpjpe)}});
  std::cout << nlohmann::json{{"protocol", o.protocol},
                              {"dataset", r.dataset},
                              {"horizons_ms", r.table.horizonsMs},
                              {"rows", rows},
                              {"published", pub},
                              {"actions", r.set.actions},
                              {"incomplete_actions", r.set.incomplete},
                              {"too_short_actions", r.set.tooShort},
                              {"missing_files", r.set.missingFiles},
                              {"precision", model::precisionName(r.precision)},
                              {"note", r.note}}
                   .dump(1)
            << "\n";
}

void printEvalText(const EvalOptions& o, const EvalReport& r) {
  std::printf("protocol %s on %s (%s)\n%s\n", o.protocol.c_str(), r.dataset.c_str(), o.data.c_str(),
              r.note.c_str());
  if (!r.set.incomplete.empty()) {
    std::printf("not evaluated, files missing from the data:");
    for (const auto& a : r.set.incomplete)
      if (std::find(r.set.tooShort.begin(), r.set.tooShort.end(), a) == r.set.tooShort.end())
        std::printf(" %s", a.c_str());
    if (!r.set.tooShort.empty()) std::printf("; too short for a window at this frame step:");
    for (const auto& a : r.set.tooShort) std::printf(" %s", a.c_str());
    const bool same = std::any_of(r.published.begin(), r.published.end(), [](const auto& row) {
      return row.action == "average (same actions)";
    });
    std::printf("\n(averages below cover the %zu evaluated actions; %s)\n", r.set.actions.size(),
                same ? "compare them with the published 'same actions' rows"
                     : "the published averages cover every action of the paper");
  }
  std::vector<std::string> actions = r.set.actions;
  actions.push_back("average");
  // Published labels ("average (as published, all actions)"), BVH file stems and meta.json
  // names can be long.
  TableWidths widths;
  for (const auto& a : actions) widths.action = std::max(widths.action, int(a.size()));
  for (const auto& row : r.published) {
    widths.action = std::max(widths.action, int(row.action.size()));
    widths.model = std::max(widths.model, int(row.model.size()));
  }
  for (const auto& row : r.table.rows) widths.model = std::max(widths.model, int(row.model.size()));
  std::printf("\n%-*s %-*s", widths.action, "action", widths.model, "model");
  for (int ms : r.table.horizonsMs) std::printf(" %5dms", ms);
  std::printf("\n");
  for (const std::string& action : actions) {
    for (const auto& row : r.table.rows)
      if (row.action == action) printRow(widths, action, row.model, row.mpjpe);
    for (const auto& row : r.published)
      if (row.action == action || (action == "average" && row.action.rfind("average", 0) == 0))
        printRow(widths, row.action, row.model, row.mpjpe);
    std::printf("\n");
  }
}

// The models named, checked, scored on the protocol's test set, beside the published rows.
Result<EvalReport> evaluateModels(const EvalOptions& o, model::Dataset dataset,
                                  model::Protocol protocol) {
  if (o.threads > 0 && !o.checkpoints.empty()) {
    MOCAST_ASSIGN_OR_RETURN(model::ModelApi * api, modelApi());
    api->setThreads(o.threads);
  }
  EvalReport r;
  r.dataset = std::string(model::datasetName(dataset));
  MOCAST_ASSIGN_OR_RETURN(auto predictors,
                          openPredictors(o.checkpoints, o.zeroVelocity, dataset, o.precision));
  int inputN = 0;
  MOCAST_ASSIGN_OR_RETURN(std::vector<model::Predictor*> models,
                          checkModels(predictors, dataset, inputN));
  MOCAST_ASSIGN_OR_RETURN(
      r.set, dataset == model::Dataset::Bvh
                 ? bvhTestSet(o.data, o.checkpoints, models.front()->info().jointSet, inputN)
                 : model::buildTestSet(dataset, o.data, protocol, inputN, 0, 5,
                                       models.front()->info().frameStep));
  r.table = model::evaluate(models, r.set);
  // The published rows count LTD's frames, 40 ms apart; another step's are other frames.
  if (r.set.frameStep == motion::kDatasetFrameStep)
    r.published = publishedRows(r.dataset, o.protocol, r.table.horizonsMs, r.set.actions);
  r.note = "MPJPE in mm averaged over all " +
           std::to_string(models.front()->info().jointSet.skeletonJoints) +
           " skeleton joints (LearnTrajDep's convention); " + std::to_string(r.set.windows.size()) +
           " test windows";
  r.note += inputLengthsNote(models, inputN);
  if (r.set.frameStep != motion::kDatasetFrameStep)
    r.note += "; " + motion::everyNthFrame(r.set.frameStep) + " of the files, " +
              std::to_string(int(std::lround(r.set.frameMs))) + " ms apart";
  for (const model::Predictor* m : models)  // zero-velocity has no arithmetic to speak of
    if (!m->info().checkpoint.empty()) r.precision = m->info().precision;
  if (r.precision != model::Precision::Float32)
    r.note += "; GCN matrix products in " + std::string(model::precisionName(r.precision));
  return r;
}

int runEval(EvalOptions& o) {
  setHeapUse(HeapUse::Batch);  // a batch command: batch after batch of tensors
  model::Dataset dataset{};
  model::Protocol protocol{};
  if (Status s = checkDataAndProtocol(o, dataset, protocol); !s.ok()) return reportError(s.error());
  if (o.listWindows) return listTestWindows(o, dataset, protocol);
  if (o.checkpoints.empty() && !o.zeroVelocity)
    return reportError(
        usageError("eval needs at least one --checkpoint or --zero-velocity",
                   "e.g. mocast eval --checkpoint assets/checkpoints/ltd-cmu-3d-10-25 "
                   "--zero-velocity --data ../shared/data/cmu"));
  auto report = evaluateModels(o, dataset, protocol);
  if (!report) return reportError(report.error());
  if (o.json)
    printEvalJson(o, *report);
  else
    printEvalText(o, *report);
  return 0;
}

}  // namespace

CommandRun setupEvalCommand(CLI::App* cmd) {
  auto o = std::make_shared<EvalOptions>();
  auto clips = std::make_shared<EvalClipsOptions>();
  cmd->add_option("--checkpoint", o->checkpoints,
                  "a checkpoint folder (repeat for several models)");
  cmd->add_flag("--zero-velocity", o->zeroVelocity, "add the zero-velocity baseline");
  CLI::Option* data = cmd->add_option(
      "--data", o->data,
      "dataset folder: ../shared/data/h36m (S5 is the test subject) or ../shared/data/cmu");
  CLI::Option* clipsOption =
      cmd->add_option("--clips", clips->clips,
                      "instead of --data: any clips (files or folders of .bvh/.txt) scored with "
                      "rolling windows beside both baselines; no --checkpoint: the committed ones");
  data->excludes(clipsOption);
  cmd->add_flag("--pick", clips->pick,
                "with --clips: per clip, the model mocast picks on its first half, scored on its "
                "second half");
  addBlendOption(cmd, clips->blend);
  clips->clipOptions.addTo(cmd, true);
  cmd->add_option("--protocol", o->protocol,
                  "ltd8 (LearnTrajDep, 8 windows per action) or hri256 (HisRepItself, 256)");
  cmd->add_flag("--json", o->json,
                "print {protocol, horizons_ms, rows: [{model, action, mpjpe_mm}], ...}");
  cmd->add_flag("--list-windows", o->listWindows, "print the test windows instead of evaluating");
  cmd->add_option("--input-n", o->inputN,
                  "observed frames, for --list-windows without a checkpoint (default 10)");
  cmd->add_option("--threads", o->threads,
                  "LibTorch threads; with --clips, clips scored side by side (default: one per "
                  "core), one thread each");
  addPrecisionOption(cmd, o->precision);
  return [o, clips] {
    if (!clips->clips.empty()) {
      clips->checkpoints = o->checkpoints;
      clips->json = o->json;
      clips->threads = o->threads;
      clips->precision = o->precision;
      return runEvalClips(*clips);
    }
    if (o->data.empty())
      return reportError(
          usageError("eval needs --data DIR (a test protocol) or --clips PATH",
                     "e.g. mocast eval --checkpoint assets/checkpoints/ltd-cmu-3d-10-25 "
                     "--data ../shared/data/cmu"));
    return runEval(*o);
  };
}

}  // namespace mocast::app
