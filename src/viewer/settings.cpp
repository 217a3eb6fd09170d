// Viewer settings persistence (see settings.h).
#include "viewer/settings.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "base/file_io.h"

namespace mocast::app {

namespace fs = std::filesystem;

std::string ViewerSettings::configPath() {
  if (const char* d = std::getenv("MOCAST_CONFIG_DIR"); d && *d)
    return std::string(d) + "/viewer.json";
  if (const char* x = std::getenv("XDG_CONFIG_HOME"); x && *x)
    return std::string(x) + "/mocast/viewer.json";
  if (const char* h = std::getenv("HOME"); h && *h)
    return std::string(h) + "/.config/mocast/viewer.json";
  return "mocast-viewer.json";
}

// A setting's flag: its value as CLI11 reads it, or by name for an enum with a name table.
template <class T>
void addSettingFlag(CLI::App* cmd, const char* flag, T& value, const std::string& help) {
  cmd->add_option(flag, value, help)->capture_default_str();
}
void addSettingFlag(CLI::App* cmd, const char* flag, Layout& value, const std::string& help) {
  cmd->add_option_function<std::string>(
         flag, [&value](const std::string& text) { value = *kLayoutNames.parse(text); }, help)
      ->check([](const std::string& text) {
        return kLayoutNames.parse(text) ? std::string() : "must be " + kLayoutNames.choices();
      })
      ->default_str(std::string(kLayoutNames[value]));
}

// Settings files spell an enum by its name.
void to_json(nlohmann::json& j, Layout l) {
  j = std::string(kLayoutNames[l]);
}
void from_json(const nlohmann::json& j, Layout& l) {
  std::optional<Layout> parsed = kLayoutNames.parse(j.get<std::string>());
  if (!parsed) throw nlohmann::json::other_error::create(501, "unknown layout", &j);
  l = *parsed;
}

void ViewerSettings::addFlags(CLI::App* cmd) {
#define MOCAST_FLAG(type, name, key, flag, def, help) addSettingFlag(cmd, flag, name, help);
  MOCAST_VIEWER_SETTINGS(MOCAST_FLAG)
#undef MOCAST_FLAG
}

void ViewerSettings::load() {
  auto text = readWholeFile(configPath(), 1 << 20);
  if (!text) return;
  nlohmann::json j = nlohmann::json::parse(*text, nullptr, false);
  if (!j.is_object()) return;
#define MOCAST_LOAD(type, name, key, flag, def, help) \
  if (j.contains(key)) try {                          \
      name = j[key].get<type>();                      \
    } catch (const nlohmann::json::exception&) {      \
    }
  MOCAST_VIEWER_SETTINGS(MOCAST_LOAD)
#undef MOCAST_LOAD
  if (j.contains("recent_files") && j["recent_files"].is_array())
    for (const auto& f : j["recent_files"])
      if (f.is_string()) recentFiles.push_back(f.get<std::string>());
  if (j.contains("clip_overrides") && j["clip_overrides"].is_object())
    for (const auto& [path, o] : j["clip_overrides"].items())
      if (o.is_object())
        clipOverrides[path] = {o.value("units", std::string()), o.value("up", std::string())};
}

bool ViewerSettings::save() const {
  nlohmann::json j;
#define MOCAST_SAVE(type, name, key, flag, def, help) j[key] = name;
  MOCAST_VIEWER_SETTINGS(MOCAST_SAVE)
#undef MOCAST_SAVE
  j["recent_files"] = recentFiles;
  j["clip_overrides"] = nlohmann::json::object();
  for (const auto& [path, o] : clipOverrides)
    j["clip_overrides"][path] = {{"units", o.units}, {"up", o.up}};
  fs::path p(configPath());
  std::error_code ec;
  if (p.has_parent_path()) fs::create_directories(p.parent_path(), ec);
  return writeFileAtomic(p.string(), j.dump(2) + "\n").ok();
}

namespace {
std::string settingsKey(const std::string& path) {
  std::error_code ec;
  fs::path absolute = fs::absolute(path, ec);
  return (ec ? fs::path(path) : absolute).lexically_normal().string();
}
}  // namespace

const ClipOverride* ViewerSettings::clipOverride(const std::string& path) const {
  auto it = clipOverrides.find(settingsKey(path));
  return it == clipOverrides.end() ? nullptr : &it->second;
}

void ViewerSettings::setClipOverride(const std::string& path, const ClipOverride& o) {
  if (o.units.empty() && o.up.empty())
    clipOverrides.erase(settingsKey(path));
  else
    clipOverrides[settingsKey(path)] = o;
}

void ViewerSettings::addRecent(const std::string& path) {
  std::string absolute = settingsKey(path);
  recentFiles.erase(std::remove(recentFiles.begin(), recentFiles.end(), absolute),
                    recentFiles.end());
  recentFiles.insert(recentFiles.begin(), absolute);
  if (recentFiles.size() > 12) recentFiles.resize(12);
}

}  // namespace mocast::app
