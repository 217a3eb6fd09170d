// The command-line interface: one table of commands (name, summary, setup function), the only
// place that names a command. Each command lives in its own cmd_*.cpp, adds its options to the
// CLI11 subcommand the table made for it and returns an exit status:
// 0 success, 1 a failed check (e.g. a test command), 2 a user error (printed with a hint).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "base/user_error.h"

namespace mocast::app {

using CommandRun = std::function<int()>;

// Adds a command's options to its subcommand and returns the function that runs it.
using CommandSetup = CommandRun (*)(CLI::App* cmd);

struct CliCommand {
  const char* name;
  const char* summary;
  CommandSetup setup;
};

const std::vector<CliCommand>& cliCommands();

int runCli(int argc, char** argv);

}  // namespace mocast::app
