// Positions as JSON (see positions_json.h).
#include "cli/positions_json.h"

#include <cmath>

namespace mocast::app {

nlohmann::json positionsJson(const motion::Positions& p, int decimals) {
  const double scale = std::pow(10.0, decimals);
  auto round = [scale](float v) { return std::round(double(v) * scale) / scale; };
  nlohmann::json out = nlohmann::json::array();
  for (int f = 0; f < p.frames; ++f) {
    nlohmann::json frame = nlohmann::json::array();
    for (int j = 0; j < p.joints; ++j) {
      const float* q = p.at(f, j);
      frame.push_back({round(q[0]), round(q[1]), round(q[2])});
    }
    out.push_back(std::move(frame));
  }
  return out;
}

}  // namespace mocast::app
