// CLI dispatch: builds the CLI11 app from the command table, maps parse errors to mocast's error
// format, and runs the chosen command.
#include "app/cli.h"

#include <cstdio>
#include <iostream>

namespace mocast::app {

CommandRun setupInfoCommand(CLI::App& parent);
CommandRun setupPositionsCommand(CLI::App& parent);
CommandRun setupTrainCommand(CLI::App& parent);
CommandRun setupEvalCommand(CLI::App& parent);
CommandRun setupPredictCommand(CLI::App& parent);
CommandRun setupImportCommand(CLI::App& parent);
CommandRun setupPackCommand(CLI::App& parent);
CommandRun setupRenderCommand(CLI::App& parent);
CommandRun setupExportCommand(CLI::App& parent);
CommandRun setupViewCommand(CLI::App& parent);
CommandRun setupDemoClipCommand(CLI::App& parent);
void recordCommandLine(int argc, char** argv);

const std::vector<CliCommand>& cliCommands() {
  static const std::vector<CliCommand> commands = {
      {"info", "describe a clip: format, joints, frames, rate, units", setupInfoCommand},
      {"positions", "world joint positions in mm after forward kinematics", setupPositionsCommand},
      {"train", "train a LearnTraj GCN or Dense-GCN", setupTrainCommand},
      {"eval", "score models on the H3.6M or CMU test protocol", setupEvalCommand},
      {"predict", "forecast one window of a clip", setupPredictCommand},
      {"import-pytorch", "turn PyTorch weights into a checkpoint", setupImportCommand},
      {"pack-checkpoint", "copy a checkpoint's meta and weights", setupPackCommand},
      {"render", "draw the scene offscreen to PNG", setupRenderCommand},
      {"export", "write a forecast as GIF, glTF/GLB, BVH or PNG frames", setupExportCommand},
      {"view", "the 3D viewer", setupViewCommand},
      {"demo-clip", "write mocast's own demo walk", setupDemoClipCommand},
  };
  return commands;
}

int reportError(const Error& error) {
  std::fprintf(stderr, "%s\n", error.format().c_str());
  return 2;
}

Error usageError(std::string what, std::string hint) {
  return makeError("command-line", 1, 0, std::move(what), std::move(hint));
}

int runCli(int argc, char** argv) {
  recordCommandLine(argc, argv);
  CLI::App app{
      "mocast: see, measure and export human motion predictions (LearnTraj GCN, Dense-GCN)",
      "mocast"};
  app.require_subcommand(0, 1);
  app.set_version_flag("--version", "mocast 0.1.0");
  std::vector<std::pair<CLI::App*, CommandRun>> runs;
  for (const CliCommand& c : cliCommands()) {
    CommandRun run = c.setup(app);
    runs.push_back({app.get_subcommand(c.name), std::move(run)});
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
