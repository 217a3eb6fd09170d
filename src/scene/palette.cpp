// Palette loading (see palette.h).
#include "scene/palette.h"

#include <cstdio>

#include <nlohmann/json.hpp>

#include "base/file_io.h"
#include "session/resources.h"

namespace mocast::app {

bool parseHexColor(const std::string& hex, glm::vec4& out) {
  if ((hex.size() != 7 && hex.size() != 9) || hex[0] != '#') return false;
  unsigned v[4] = {0, 0, 0, 255};
  for (size_t i = 0; i < (hex.size() - 1) / 2; ++i) {
    unsigned byte = 0;
    if (std::sscanf(hex.substr(1 + 2 * i, 2).c_str(), "%2x", &byte) != 1) return false;
    v[i] = byte;
  }
  out = glm::vec4(v[0] / 255.0f, v[1] / 255.0f, v[2] / 255.0f, v[3] / 255.0f);
  return true;
}

glm::vec4 Palette::modelColor(const std::string& name, int index) const {
  if (name.rfind("zero-velocity", 0) == 0) return zeroVelocity;
  if (name.find("simlpe") != std::string::npos) return simlpe;
  if (name.find("dense") != std::string::npos) return dense;
  if (name.find("ltd") != std::string::npos) return ltd;
  if (!others.empty()) return others[size_t(index) % others.size()];
  return glm::vec4(0.0f, 0.62f, 0.45f, 1.0f);
}

glm::vec4 newTrackColor(const Session& session) {
  const std::vector<Track>& tracks = session.tracks();
  const Palette& p = palette();
  auto taken = [&](const glm::vec4& c) {
    for (size_t t = 0; t + 1 < tracks.size(); ++t)
      if (tracks[t].color == c) return true;
    return false;
  };
  const int index = int(tracks.size()) - 1;
  const glm::vec4 family = p.modelColor(tracks.back().name, index);
  if (!taken(family)) return family;
  for (const glm::vec4& c : p.others)
    if (!taken(c)) return c;
  return family;
}

const Palette& palette() {
  static const Palette p = [] {
    Palette out;
    std::string path = resourcePath("configs/palette.json");
    auto text = readWholeFile(path, 1 << 20);
    if (!text) {
      std::fprintf(stderr, "%s:0:0: warning: palette not found; using built-in colours\n",
                   path.c_str());
      return out;
    }
    nlohmann::json j = nlohmann::json::parse(*text, nullptr, false);
    if (j.is_discarded()) {
      std::fprintf(stderr, "%s:0:0: warning: palette is not valid JSON; using built-in colours\n",
                   path.c_str());
      return out;
    }
    glm::vec4 c;
    auto color3 = [&](const nlohmann::json& v, glm::vec3& dst) {
      if (v.is_string() && parseHexColor(v.get<std::string>(), c)) dst = glm::vec3(c);
    };
    auto color4 = [&](const nlohmann::json& v, glm::vec4& dst) {
      if (v.is_string() && parseHexColor(v.get<std::string>(), c)) dst = c;
    };
    if (j.contains("background")) color3(j["background"], out.background);
    if (j.contains("floor") && j["floor"].is_array() && j["floor"].size() == 2) {
      color3(j["floor"][0], out.floorA);
      color3(j["floor"][1], out.floorB);
    }
    if (j.contains("ground_truth")) color4(j["ground_truth"], out.groundTruth);
    if (j.contains("observed_band")) color4(j["observed_band"], out.observedBand);
    if (j.contains("models")) {
      const auto& m = j["models"];
      if (m.contains("ltd")) color4(m["ltd"], out.ltd);
      if (m.contains("dense")) color4(m["dense"], out.dense);
      if (m.contains("simlpe")) color4(m["simlpe"], out.simlpe);
      if (m.contains("zero-velocity")) color4(m["zero-velocity"], out.zeroVelocity);
      if (m.contains("other") && m["other"].is_array())
        for (const auto& o : m["other"]) {
          glm::vec4 x;
          color4(o, x);
          out.others.push_back(x);
        }
    }
    if (j.contains("heat")) {
      const auto& h = j["heat"];
      if (h.contains("max_mm") && h["max_mm"].is_number())
        out.heat.maxMm = h["max_mm"].get<float>();
      if (h.contains("stops") && h["stops"].is_array() && h["stops"].size() >= 2) {
        out.heat.stops.clear();
        for (const auto& s : h["stops"]) {
          glm::vec3 x(0.0f);
          color3(s, x);
          out.heat.stops.push_back(x);
        }
      }
    }
    return out;
  }();
  return p;
}

}  // namespace mocast::app
