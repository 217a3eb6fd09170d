// CLI dispatch: builds the CLI11 app from the command table, maps parse errors to mocast's error
// format, and runs the chosen command.
#include "cli/command_table.h"

#include <cstdio>
#include <iostream>

namespace mocast::app {

CommandRun setupInfoCommand(CLI::App* cmd);
CommandRun setupPositionsCommand(CLI::App* cmd);
CommandRun setupTrainCommand(CLI::App* cmd);
CommandRun setupEvalCommand(CLI::App* cmd);
CommandRun setupPredictCommand(CLI::App* cmd);
CommandRun setupImportCommand(CLI::App* cmd);
CommandRun setupPackCommand(CLI::App* cmd);
CommandRun setupRenderCommand(CLI::App* cmd);
CommandRun setupExportCommand(CLI::App* cmd);
CommandRun setupViewCommand(CLI::App* cmd);
CommandRun setupDemoClipCommand(CLI::App* cmd);
void recordCommandLine(int argc, char** argv);

const std::vector<CliCommand>& cliCommands() {
  static const std::vector<CliCommand> commands = {
      {"info", "Describe a clip (format, joints, frames, rate, units) or a checkpoint",
       setupInfoCommand},
      {"positions", "World joint positions in mm after forward kinematics", setupPositionsCommand},
      {"train", "Train a LearnTraj GCN or Dense-GCN from a config", setupTrainCommand},
      {"eval", "Evaluate models on the H3.6M or CMU test protocol", setupEvalCommand},
      {"predict", "Forecast one window of a clip and score it", setupPredictCommand},
      {"import-pytorch", "Turn PyTorch weights into a mocast checkpoint", setupImportCommand},
      {"pack-checkpoint", "Copy a checkpoint's meta.json and weights (optionally float16)",
       setupPackCommand},
      {"render", "Draw the viewer's scene offscreen to PNG (no display needed)",
       setupRenderCommand},
      {"export", "Write a forecast as GIF, glTF/GLB, BVH or PNG frames", setupExportCommand},
      {"view", "Open the 3D viewer (the built-in demo when no file is given)", setupViewCommand},
      {"demo-clip", "Write mocast's own demo walk (CMU exp-map text, 120 Hz)",
       setupDemoClipCommand},
  };

  return commands;
}

int runCli(int argc, char** argv) {
  recordCommandLine(argc, argv);
  CLI::App app{
      "mocast: see, measure and export human motion predictions (LearnTraj GCN, Dense-GCN, "
      "siMLPe)",
      "mocast"};
  app.require_subcommand(0, 1);
  app.set_version_flag("--version", "mocast 0.1.0");
  std::vector<std::pair<CLI::App*, CommandRun>> runs;
  for (const CliCommand& c : cliCommands()) {
    CLI::App* cmd = app.add_subcommand(c.name, c.summary);
    runs.push_back({cmd, c.setup(cmd)});
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::string sub;
    for (auto& [cmd, run] : runs)
      if (cmd->parsed()) sub = " " + cmd->get_name();
    return reportError(usageError(e.what(), "run 'mocast" + sub + " --help' for the options"));
  }
  for (auto& [cmd, run] : runs)
    if (cmd->parsed()) return run();
  std::cout << app.help();
  return 0;
}

}  // namespace mocast::app
