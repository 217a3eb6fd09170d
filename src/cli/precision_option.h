// --precision auto|float32|bfloat16, on every command that opens models (model/precision.h).
#pragma once

#include <CLI/CLI.hpp>

#include "model/precision.h"

namespace mocast::app {

// `precision` holds the command's default (float32 where numbers are reported, auto in the
// viewer) and receives the flag's value.
void addPrecisionOption(CLI::App* cmd, model::Precision& precision);

}  // namespace mocast::app
