// One table of the step kinds and the expectations a viewer script may use, with each value's
// shape (see script_steps.h). script.h describes what each step does.
#include "viewer/script_steps.h"

#include <array>
#include <string_view>

namespace mocast::app {

namespace {

enum class Shape { Any, Bool, Int, Number, String, Object, Pair, IntList, BoolOrObject };

struct Field {
  std::string_view key;
  Shape shape;
  std::string_view spelled;  // how the shape is written in the error
};

constexpr std::array kStepFields{
    Field{"open", Shape::String, "a path"},
    Field{"wait_models", Shape::Bool, "true"},
    Field{"wait_forecasts", Shape::Bool, "true"},
    Field{"wait_clip_check", Shape::Bool, "true"},
    Field{"wait_export", Shape::BoolOrObject, "true or {\"done\": N}"},
    Field{"frames", Shape::Int, "a frame count"},
    Field{"command", Shape::String, "a command id"},
    Field{"key", Shape::String, "a key name"},
    Field{"shift", Shape::Bool, "true or false"},
    Field{"ctrl", Shape::Bool, "true or false"},
    Field{"drag", Shape::Pair, "[DX, DY]"},
    Field{"scroll", Shape::Number, "a number of steps"},
    Field{"set_start", Shape::Int, "a frame"},
    Field{"set_horizon", Shape::Int, "a frame count"},
    Field{"toggle_track", Shape::Int, "a track index"},
    Field{"set_units", Shape::Object, "{\"units\": U, \"up\": A}"},
    Field{"screenshot", Shape::String, "a path"},
    Field{"compare", Shape::Pair, "[A, B]"},
    Field{"compare_row", Shape::Int, "a row index"},
    Field{"sort_joints", Shape::Int, "a column (-1: skeleton order)"},
    Field{"export", Shape::Object, "an object of export options"},
    Field{"cancel_export", Shape::Bool, "true"},
    Field{"expect", Shape::Object, "an object of expectations"},
};

constexpr std::array kExpectFields{
    Field{"layout", Shape::String, "a layout name"},
    Field{"heat", Shape::Bool, "true or false"},
    Field{"tracks", Shape::Int, "a track count"},
    Field{"units", Shape::String, "a unit name"},
    Field{"up", Shape::String, "an axis"},
    Field{"horizon", Shape::Int, "a frame count"},
    Field{"start", Shape::Int, "a frame"},
    Field{"playing", Shape::Bool, "true or false"},
    Field{"export_dialog", Shape::Bool, "true or false"},
    Field{"export", Shape::String, "an export state"},
    Field{"messages", Shape::Int, "a message count"},
    Field{"onion", Shape::Bool, "true or false"},
    Field{"trails", Shape::Bool, "true or false"},
    Field{"follow", Shape::Bool, "true or false"},
    Field{"framed", Shape::Number, "a margin"},
    Field{"pitch_above", Shape::Number, "degrees"},
    Field{"compare_rank", Shape::Int, "a row (1-based)"},
};

constexpr std::array kExportFields{
    Field{"format", Shape::String, "a format name"}, Field{"out", Shape::String, "a path"},
    Field{"size", Shape::String, "\"WxH\""},         Field{"fps", Shape::Int, "frames per second"},
    Field{"range", Shape::String, "window or clip"}, Field{"horizon", Shape::Int, "a frame count"},
    Field{"tracks", Shape::IntList, "[I, ...]"},     Field{"dither", Shape::Bool, "true or false"},
    Field{"legend", Shape::Bool, "true or false"},
};

bool fits(const nlohmann::json& v, Shape shape) {
  switch (shape) {
    case Shape::Any:
      return true;
    case Shape::Bool:
      return v.is_boolean();
    case Shape::Int:
      return v.is_number_integer();
    case Shape::Number:
      return v.is_number();
    case Shape::String:
      return v.is_string();
    case Shape::Object:
      return v.is_object();
    case Shape::Pair:
      return v.is_array() && v.size() == 2 && v[0].is_number() && v[1].is_number();
    case Shape::IntList:
      if (!v.is_array()) return false;
      for (const auto& e : v)
        if (!e.is_number_unsigned()) return false;
      return true;
    case Shape::BoolOrObject:
      return v.is_boolean() || v.is_object();
  }
  return false;
}

template <size_t N>
std::string checkFields(const nlohmann::json& object, const std::array<Field, N>& fields,
                        const std::string& what) {
  for (const auto& [key, value] : object.items()) {
    const Field* field = nullptr;
    for (const Field& f : fields)
      if (f.key == key) field = &f;
    if (!field) return what + ": unknown key " + key;
    if (!fits(value, field->shape))
      return what + ": " + key + " is " + std::string(field->spelled) + ", not " + value.dump();
  }
  return "";
}

}  // namespace

std::string scriptStepKeys() {
  std::string keys;
  for (const Field& f : kStepFields) keys += (keys.empty() ? "" : ", ") + std::string(f.key);
  return keys;
}

std::string checkScriptSteps(const nlohmann::json& steps) {
  if (!steps.is_array()) return "steps is a list";
  for (size_t i = 0; i < steps.size(); ++i) {
    const std::string what = "step " + std::to_string(i + 1);
    const nlohmann::json& s = steps[i];
    if (!s.is_object()) return what + " is not an object";
    std::string error = checkFields(s, kStepFields, what);
    if (error.empty() && s.contains("expect"))
      error = checkFields(s["expect"], kExpectFields, what + " expect");
    if (error.empty() && s.contains("export"))
      error = checkFields(s["export"], kExportFields, what + " export");
    if (!error.empty()) return error;
  }
  return "";
}

}  // namespace mocast::app
