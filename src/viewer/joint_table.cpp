// The per-joint panel (see joint_table.h).
#include "viewer/joint_table.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <imgui.h>

#include "model/averaged_predictor.h"
#include "session/landmarks.h"
#include "viewer/viewer.h"

namespace mocast::app {

namespace {

std::string familyName(const Track& track) {
  if (track.name.size() <= 12) return track.name;
  if (track.name.find(model::kAverageJoin) != std::string::npos) return "average";  // §3.9
  switch (track.predictor->info().spec.arch) {
    case model::Arch::Ltd:
      return "LearnTraj";
    case model::Arch::Dense:
      return "Dense-GCN";
    case model::Arch::Simlpe:
      return "siMLPe";
    case model::Arch::ZeroVelocity:
      return "zero-velocity";
    case model::Arch::ConstantVelocity:
      return "const-velocity";
  }
  return track.name;
}

// The '-'-separated parts of `name` that the other names do not all share at their start and
// end: "bandai-a" of "ltd-h36m-bandai-a-3d-10-10" beside "ltd-h36m-bandai-b-3d-10-10".
std::string ownParts(const std::string& name, const std::vector<std::string>& others) {
  auto split = [](const std::string& n) {
    std::vector<std::string> parts;
    for (size_t at = 0, dash; at <= n.size(); at = dash + 1) {
      dash = std::min(n.find('-', at), n.size());
      parts.push_back(n.substr(at, dash - at));
    }
    return parts;
  };
  const std::vector<std::string> mine = split(name);
  size_t front = mine.size(), back = mine.size();
  for (const std::string& o : others) {
    const std::vector<std::string> theirs = split(o);
    size_t f = 0, b = 0;
    while (f < mine.size() && f < theirs.size() && mine[f] == theirs[f]) ++f;
    while (b < mine.size() - f && b < theirs.size() &&
           mine[mine.size() - 1 - b] == theirs[theirs.size() - 1 - b])
      ++b;
    front = std::min(front, f);
    back = std::min(back, b);
  }
  std::string out;
  for (size_t k = front; k + back < mine.size(); ++k) out += (out.empty() ? "" : "-") + mine[k];
  return out;
}

}  // namespace

std::string shortTrackName(const Session& session, size_t track) {
  const std::vector<Track>& tracks = session.tracks();
  const std::string family = familyName(tracks[track]);
  std::vector<std::string> kin;  // the other tracks shown under the same short name
  int ordinal = 1;
  for (size_t t = 0; t < tracks.size(); ++t) {
    if (t == track || familyName(tracks[t]) != family) continue;
    kin.push_back(tracks[t].name);
    if (t < track && tracks[t].name == tracks[track].name) ++ordinal;
  }
  if (kin.empty()) return family;
  const std::string own = ownParts(tracks[track].name, kin);
  std::string out = own.empty() ? family : family + " " + own;
  if (ordinal > 1) out += " " + std::to_string(ordinal);
  return out;
}

JointTable jointTable(Session& session, int compareA, int compareB, int sortColumn) {
  JointTable table;
  if (!session.hasClip()) return table;
  std::vector<std::shared_ptr<const Forecast>> forecasts;
  for (size_t t = 0; t < session.tracks().size(); ++t) {
    if (!session.tracks()[t].visible) continue;
    auto f = session.forecast(t, session.windowStart());
    if (!f) continue;
    if (int(t) == compareA) table.differenceA = int(table.tracks.size());
    if (int(t) == compareB) table.differenceB = int(table.tracks.size());
    table.tracks.push_back(t);
    forecasts.push_back(f);
  }
  if (table.differenceA < 0 || table.differenceB < 0 || table.differenceA == table.differenceB)
    table.differenceA = table.differenceB = -1;
  const int frame =
      std::min(session.predictionStart() + session.horizon() - 1, session.frameCount() - 1);
  const float* truth = session.truth().frame(frame);
  for (int j = 0; j < session.truth().joints; ++j) {
    JointRow row{j, displayJointName(session.clip().skeleton, j), {}, NAN};
    float most = 0.0f;
    for (const auto& f : forecasts) {
      const float* p = f->predicted.at(std::min(session.horizon(), f->predicted.frames) - 1, j);
      const float* q = truth + 3 * j;
      const float e = std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) +
                                (p[2] - q[2]) * (p[2] - q[2]));
      row.errors.push_back(e);
      most = std::max(most, e);
    }
    if (forecasts.empty() || most < 1e-3f) continue;  // constant joints
    if (table.differenceA >= 0)
      row.difference =
          row.errors[size_t(table.differenceA)] - row.errors[size_t(table.differenceB)];
    table.rows.push_back(std::move(row));
  }
  const int columns = int(table.tracks.size());
  if (sortColumn >= 0 &&
      (sortColumn < columns || (sortColumn == columns && table.differenceA >= 0)))
    std::stable_sort(table.rows.begin(), table.rows.end(),
                     [&](const JointRow& x, const JointRow& y) {
                       return sortColumn == columns
                                  ? x.difference > y.difference
                                  : x.errors[size_t(sortColumn)] > y.errors[size_t(sortColumn)];
                     });
  return table;
}

namespace {

ImVec4 toImVec4(const glm::vec4& c, float alpha = 1.0f) {
  return ImVec4(c.r, c.g, c.b, c.a * alpha);
}

// A header cell that sorts by its column when clicked, with a small arrow when it does.
void sortHeader(const char* label, int column, const ImVec4& color, Viewer& v, const char* tip) {
  const bool sorted = v.settings().sortJointBars && v.state().jointSortColumn == column;
  ImGui::PushStyleColor(ImGuiCol_Text, color);
  ImGui::PushID(column);
  if (ImGui::Selectable(label, sorted)) {
    const bool off = column < 0 || sorted;
    v.settings().sortJointBars = !off;
    if (column >= 0) v.state().jointSortColumn = column;
  }
  ImGui::PopID();
  ImGui::PopStyleColor();
  if (ImGui::IsItemHovered() && tip) ImGui::SetTooltip("%s", tip);
  if (sorted) {  // a downward arrow at the right of the cell: worst first
    const ImVec2 hi = ImGui::GetItemRectMax(), lo = ImGui::GetItemRectMin();
    const float s = 4.0f, cx = hi.x - 8.0f, cy = 0.5f * (lo.y + hi.y);
    ImGui::GetWindowDrawList()->AddTriangleFilled(
        ImVec2(cx - s, cy - s * 0.6f), ImVec2(cx + s, cy - s * 0.6f), ImVec2(cx, cy + s * 0.7f),
        ImGui::ColorConvertFloat4ToU32(color));
  }
}

// The value as text over a thin bar of its share of the table's largest error.
void errorCell(float value, float most, const glm::vec4& color) {
  const ImVec2 o = ImGui::GetCursorScreenPos();
  const float w = ImGui::GetContentRegionAvail().x, h = ImGui::GetTextLineHeight();
  const float share = std::clamp(value / std::max(most, 1.0f), 0.0f, 1.0f);
  ImGui::GetWindowDrawList()->AddRectFilled(ImVec2(o.x, o.y + h - 3.0f),
                                            ImVec2(o.x + std::max(1.0f, w * share), o.y + h),
                                            ImGui::ColorConvertFloat4ToU32(toImVec4(color, 0.7f)));
  ImGui::TextColored(toImVec4(color), "%.0f", value);
}

}  // namespace

namespace {

// Columns wide enough for their header and a value, the joint column for the longest name; the
// table scrolls sideways rather than clipping them when the panel is narrow (ui-scale 1.5).
void setupColumns(const Session& s, const JointTable& table, bool difference) {
  float nameWidth = ImGui::CalcTextSize("joint").x;
  for (const JointRow& r : table.rows)
    nameWidth = std::max(nameWidth, ImGui::CalcTextSize(r.name.c_str()).x);
  ImGui::TableSetupScrollFreeze(1, 1);
  ImGui::TableSetupColumn("joint", ImGuiTableColumnFlags_WidthFixed, nameWidth);
  const float value = ImGui::CalcTextSize("-0000").x;
  for (size_t c = 0; c < table.tracks.size(); ++c) {
    const std::string header = shortTrackName(s, table.tracks[c]);
    ImGui::TableSetupColumn(header.c_str(), ImGuiTableColumnFlags_WidthFixed,
                            std::max(value, ImGui::CalcTextSize(header.c_str()).x));
  }
  if (difference)
    ImGui::TableSetupColumn("A - B", ImGuiTableColumnFlags_WidthFixed,
                            std::max(value, ImGui::CalcTextSize("A - B").x));
}

void headerRow(Viewer& v, const JointTable& table, bool difference) {
  Session& s = v.session();
  ImGui::TableNextRow(ImGuiTableRowFlags_Headers);
  ImGui::TableSetColumnIndex(0);
  sortHeader("joint", -1, ImVec4(0.85f, 0.85f, 0.85f, 1.0f), v, "skeleton order");
  for (size_t c = 0; c < table.tracks.size(); ++c) {
    const Track& t = s.tracks()[table.tracks[c]];
    ImGui::TableSetColumnIndex(int(c) + 1);
    const std::string tip = t.name + ": error in mm; click to sort by it";
    sortHeader(shortTrackName(s, table.tracks[c]).c_str(), int(c), toImVec4(t.color), v,
               tip.c_str());
  }
  if (!difference) return;
  const std::string a = shortTrackName(s, table.tracks[size_t(table.differenceA)]);
  const std::string b = shortTrackName(s, table.tracks[size_t(table.differenceB)]);
  ImGui::TableSetColumnIndex(int(table.tracks.size()) + 1);
  const std::string tip = a + " minus " + b + " (mm): positive where " + a +
                          " is worse; pick the pair under Compare windows";
  sortHeader("A - B", int(table.tracks.size()), ImVec4(0.85f, 0.85f, 0.85f, 1.0f), v, tip.c_str());
}

// Every model's error for this joint, with the models' full names.
void rowTooltip(const Session& s, const JointTable& table, const JointRow& r) {
  std::string tip = r.name + " at +" +
                    std::to_string(int(std::lround(s.horizon() * s.labelledFrameMs()))) + " ms";
  char buf[96];
  for (size_t c = 0; c < table.tracks.size(); ++c) {
    std::snprintf(buf, sizeof buf, "\n%s: %.1f mm", s.tracks()[table.tracks[c]].name.c_str(),
                  r.errors[c]);
    tip += buf;
  }
  ImGui::SetTooltip("%s", tip.c_str());
}

void bodyRows(const Session& s, const JointTable& table, bool difference) {
  float most = 1.0f;
  for (const JointRow& r : table.rows)
    for (float e : r.errors) most = std::max(most, e);
  for (const JointRow& r : table.rows) {
    ImGui::TableNextRow();
    ImGui::TableSetColumnIndex(0);
    ImGui::TextUnformatted(r.name.c_str());
    if (ImGui::IsItemHovered()) rowTooltip(s, table, r);
    for (size_t c = 0; c < table.tracks.size(); ++c) {
      ImGui::TableSetColumnIndex(int(c) + 1);
      errorCell(r.errors[c], most, s.tracks()[table.tracks[c]].color);
    }
    if (!difference) continue;
    ImGui::TableSetColumnIndex(int(table.tracks.size()) + 1);
    // In the colour of the model that does worse on this joint.
    const size_t worse = size_t(r.difference >= 0 ? table.differenceA : table.differenceB);
    ImGui::TextColored(toImVec4(s.tracks()[table.tracks[worse]].color), "%+.0f", r.difference);
  }
}

}  // namespace

void drawJointTable(Viewer& v) {
  Session& s = v.session();
  const int sortColumn = v.settings().sortJointBars ? v.state().jointSortColumn : -1;
  JointTable table = jointTable(s, v.state().compareA, v.state().compareB, sortColumn);
  if (table.tracks.empty()) {
    ImGui::TextDisabled(v.pendingModels() ? "loading models..." : "no model: open a checkpoint");
    return;
  }
  const bool difference = table.differenceA >= 0;
  const int columns = 1 + int(table.tracks.size()) + (difference ? 1 : 0);
  const ImGuiTableFlags flags = ImGuiTableFlags_RowBg | ImGuiTableFlags_ScrollX |
                                ImGuiTableFlags_ScrollY | ImGuiTableFlags_BordersInnerV;
  if (!ImGui::BeginTable("joint-table", columns, flags,
                         ImVec2(0, ImGui::GetContentRegionAvail().y)))
    return;
  setupColumns(s, table, difference);
  headerRow(v, table, difference);
  bodyRows(s, table, difference);
  ImGui::EndTable();
}

}  // namespace mocast::app
