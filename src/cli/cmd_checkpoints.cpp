// Checkpoint commands: `mocast import-pytorch` (weights from PyTorch, in the forms people have:
// a zip state_dict OrderedDict, LTD's {'state_dict': ...} dict, legacy .pth.tar through
// tools/convert_legacy_checkpoint.py; siMLPe's in either spelling of its names) and
// `mocast pack-checkpoint` (meta + weights only, e.g. float16, for committing).
#include <cstdio>
#include <memory>

#include "cli/command_table.h"
#include "model/model_spec.h"
#include "session/model_plugin.h"

namespace mocast::app {

std::string& recordedCommandLine();

namespace {

struct PackOptions {
  std::string in, out;
  bool half = false;
};

}  // namespace

CommandRun setupImportCommand(CLI::App* cmd) {
  auto o = std::make_shared<model::ImportRequest>();
  cmd->add_option("FILE", o->file, "a torch.save file (.pt, .pth, .pth.tar)")->required();
  cmd->add_option("--arch", o->arch, model::kCheckpointArchChoices)->required();
  cmd->add_option("--preset", o->preset,
                  model::presetChoices() + " (ltd and dense: required; simlpe: h36m-3d-50-25)");
  cmd->add_option("--out", o->outDir, "checkpoint folder to write")->required();
  cmd->add_option("--name", o->name, "model name for meta.json (default <arch>-<preset>-imported)");
  cmd->add_option("--provenance", o->provenanceFile,
                  "a JSON object for meta.json's \"source\" (repository, commit, file, licence, "
                  "training data); its sha256, if given, must match FILE");
  cmd->add_flag("--half", o->half, "store the weights as float16");
  return [o] {
    auto api = modelApi();
    if (!api) return reportError(api.error());
    o->commandLine = recordedCommandLine();
    Status s = (*api)->importPytorch(*o);
    if (!s.ok()) return reportError(s.error());
    std::printf("wrote %s\n", o->outDir.c_str());
    return 0;
  };
}

CommandRun setupPackCommand(CLI::App* cmd) {
  auto o = std::make_shared<PackOptions>();
  cmd->add_option("CHECKPOINT", o->in, "checkpoint folder, e.g. runs/ltd-cmu-3d-10-25")->required();
  cmd->add_option("--out", o->out, "folder to write, e.g. assets/checkpoints/ltd-cmu-3d-10-25")
      ->required();
  cmd->add_flag("--half", o->half, "store the weights as float16 (half the size)");
  return [o] {
    auto api = modelApi();
    if (!api) return reportError(api.error());
    Status s = (*api)->packCheckpoint(o->in, o->out, o->half);
    if (!s.ok()) return reportError(s.error());
    std::printf("wrote %s\n", o->out.c_str());
    return 0;
  };
}

}  // namespace mocast::app
