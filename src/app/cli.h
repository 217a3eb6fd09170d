// The command-line interface: one table of commands (name, summary, setup function). Each command
// lives in its own cmd_*.cpp, adds its options to a CLI11 subcommand and returns an exit status:
// 0 success, 1 a failed check (e.g. a test command), 2 a user error (printed with a hint).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "motion/result.h"

namespace mocast::app {

using CommandRun = std::function<int()>;

// Registers a subcommand's options on `parent` and returns the function that runs it.
using CommandSetup = CommandRun (*)(CLI::App& parent);

struct CliCommand {
  const char* name;
  const char* summary;
  CommandSetup setup;
};

const std::vector<CliCommand>& cliCommands();

int runCli(int argc, char** argv);

// Prints `FILE:LINE:COL: error: WHAT` and `hint:` to stderr; returns exit status 2.
int reportError(const Error& error);
// An error about the command line itself (no file).
Error usageError(std::string what, std::string hint);

}  // namespace mocast::app
