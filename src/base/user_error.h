// Errors about how mocast was asked to do something (a flag, a dialog field) rather than about a
// file, and the one way the command line prints any error. Beside Error (base/result.h) so that
// every room can report them without knowing the command line.
#pragma once

#include <string>

#include "base/result.h"

namespace mocast {

// A usage error (ErrorKind::Usage): the CLI prints it at `command-line:1:0`, a window without one.
Error usageError(std::string what, std::string hint);

// Prints `FILE:LINE:COL: error: WHAT` and `hint:` to stderr; returns exit status 2.
int reportError(const Error& error);

}  // namespace mocast
