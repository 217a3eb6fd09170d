// The per-joint panel: one row per joint at the current horizon step, one column per visible
// model with its error in the model's legend colour, and the difference between the two compared
// models; sortable by any of those columns. End Sites are named after their parent ("RightToeBase
// end") so that no two rows read "Site" (docs/viewer.md §1.5).
#pragma once

#include <string>
#include <vector>

#include "session/session.h"

namespace mocast::app {

class Viewer;

struct JointRow {
  int joint = 0;
  std::string name;
  std::vector<float> errors;  // mm, one per column track
  float difference = 0.0f;    // errors[a] − errors[b] where a difference is shown, else NaN
};

struct JointTable {
  std::vector<size_t> tracks;  // the column tracks: visible, with a forecast of this window
  int differenceA = -1, differenceB = -1;  // column indices of the compared pair, -1: none
  std::vector<JointRow> rows;              // skeleton order, or sorted
};

// Rows at the session's horizon; constant joints (no error in any model) are left out. `sortColumn`
// < 0 keeps the skeleton order; 0..n-1 sorts by that track's error, n by the difference, worst
// first.
JointTable jointTable(Session& session, int compareA, int compareB, int sortColumn);

// Draws the table in the current ImGui child; clicking a column header sorts by it.
void drawJointTable(Viewer& viewer);

// "LearnTraj", "Dense-GCN", "zero-velocity", "average" (of several models) or the track's own
// name: short enough for a header.
// Beside another track of that family it adds the part of its name the other's lacks
// ("LearnTraj bandai-a"), or a number when the names are the same ("zero-velocity 2").
std::string shortTrackName(const Session& session, size_t track);

}  // namespace mocast::app
