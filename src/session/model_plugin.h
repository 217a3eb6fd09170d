// Loads the LibTorch model plugin (libmocast_model.so, beside the executable) on first use. Only
// commands that need a GCN call this, so the others never pay LibTorch's start-up.
#pragma once

#include "base/result.h"
#include "model/model_api.h"

namespace mocast::app {

Result<model::ModelApi*> modelApi();

// The plugin if a command has loaded it already, else nullptr (never loads it).
model::ModelApi* loadedModelApi();

// The folder holding the running executable.
std::string executableDir();

}  // namespace mocast::app
