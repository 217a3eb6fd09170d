// `mocast train --config configs/train/NAME.json [--out DIR] [--epochs N] [--resume DIR]`: trains
// LearnTraj GCN or Dense-GCN with LearnTrajDep's schedule, checkpointing every epoch.
#include <memory>

#include "cli/command_table.h"
#include "session/joint_maps.h"
#include "session/model_plugin.h"

namespace mocast::app {

namespace {

struct TrainOptions {
  model::TrainRequest request;
};

std::string joinArgs(int argc, char** argv) {
  std::string s;
  for (int i = 0; i < argc; ++i) s += (i ? " " : "") + std::string(argv[i]);
  return s;
}

}  // namespace

std::string& recordedCommandLine() {
  static std::string line;
  return line;
}

void recordCommandLine(int argc, char** argv) {
  recordedCommandLine() = joinArgs(argc, argv);
}

CommandRun setupTrainCommand(CLI::App* cmd) {
  auto o = std::make_shared<TrainOptions>();
  cmd->add_option("--config", o->request.configPath,
                  "training config, e.g. configs/train/cmu-dense-3d-10-25.json");
  cmd->add_option("--out", o->request.outDir, "checkpoint folder (default runs/<name>)");
  cmd->add_option("--epochs", o->request.epochs,
                  "train up to this many epochs (overrides the config)");
  cmd->add_option("--resume", o->request.resumeDir, "continue from this checkpoint folder");
  cmd->add_option("--threads", o->request.threads, "LibTorch threads (overrides the config)");
  cmd->add_flag("--json", o->request.json, "print one JSON object per epoch on stdout");
  return [o] {
    if (o->request.configPath.empty() && o->request.resumeDir.empty())
      return reportError(usageError("train needs --config or --resume",
                                    "mocast train --config configs/train/NAME.json"));
    auto api = modelApi();
    if (!api) return reportError(api.error());
    o->request.commandLine = recordedCommandLine();
    o->request.jointMapsDir = jointMapsDir();
    auto outcome = (*api)->train(o->request);
    if (!outcome) return reportError(outcome.error());
    return outcome->interrupted ? 130 : 0;  // 128 + SIGINT, as a shell reports an interruption
  };
}

}  // namespace mocast::app
