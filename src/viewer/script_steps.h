// The shapes of a viewer script's steps (script.h), checked when the script is loaded: a step
// of a kind nobody knows, or a value of the wrong type, is the script author's error, reported
// with the step's number before the window opens, instead of failing half-way through a run.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace mocast::app {

// "" when every step of `steps` (a JSON array) has a known kind and values of its shape;
// otherwise what is wrong with the first step that does not, e.g. "step 3: drag is [DX, DY]".
std::string checkScriptSteps(const nlohmann::json& steps);

// The keys a step may have, from the one table of them, for the hint beside a refusal.
std::string scriptStepKeys();

}  // namespace mocast::app
