// The comparison list: window starts ranked by how much worse one model does than another (its
// rolling error minus the other's), or by one model's error alone, worst first. Neighbouring
// starts share most of their frames and errors, so a start closer than one horizon to a better
// ranked one is left out: each row is a moment of its own (docs/viewer.md §1.12).
#pragma once

#include <vector>

#include "session/session.h"

namespace mocast::app {

struct RankedWindow {
  int start = 0;       // window start
  float value = 0.0f;  // mm: error of A, or error of A minus error of B
};

// Tracks `a` and `b` (b < 0: A's error alone); windows not computed yet are left out.
std::vector<RankedWindow> rankWindows(const Session& session, int a, int b);

// The value of one window start (NaN where not computed).
float windowValue(const Session& session, int a, int b, int start);

// From the current start's value: the listed window with the next larger value (`worse`) or the
// next smaller one; -1 when there is none. A start without a value goes to the worst or the best.
int nextRankedWindow(const std::vector<RankedWindow>& ranked, float currentValue, bool worse);

}  // namespace mocast::app
