// Length units and up axis of a clip, detected from the rest pose and overridable. Inside mocast
// positions are millimetres; conversion happens once, after forward kinematics.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "base/enum_names.h"

namespace mocast::motion {

struct Clip;

enum class Units { Millimetre, Centimetre, Metre, Inch, Foot, CmuUnit };
inline constexpr EnumNames<Units, 6> kUnitsNames{{"mm", "cm", "m", "in", "ft", "cmu"}};
static_assert(kUnitsNames.size() == std::size_t(Units::CmuUnit) + 1, "a name per Units");
inline std::string_view unitsName(Units u) {
  return kUnitsNames[u];
}
inline std::optional<Units> parseUnits(std::string_view s) {
  return kUnitsNames.parse(s);
}
double millimetresPer(Units u);

enum class UpAxis { Y, Z };
inline constexpr EnumNames<UpAxis, 2> kUpAxisNames{{"y", "z"}};
static_assert(kUpAxisNames.size() == std::size_t(UpAxis::Z) + 1, "a name per UpAxis");
inline std::string_view upAxisName(UpAxis a) {
  return kUpAxisNames[a];
}
// "y" or "z", either case.
std::optional<UpAxis> parseUpAxis(std::string_view s);

struct UnitsDecision {
  Units units = Units::Millimetre;
  Units detected = Units::Millimetre;  // the guess, kept when the user overrides it
  double figureHeight = 0.0;           // estimated standing height, in file units
  bool overridden = false;             // set by the user instead of detected
  bool unusualHeight = false;  // even the best guess reads no adult height (a non-standard unit)
  std::string reason;          // one line: why this unit was chosen

  double mmPerUnit() const { return millimetresPer(units); }
};

// Up axis: Z when the first frame's non-root joints span Z clearly further than Y, else Y.
UpAxis detectUpAxis(const Clip& clip);

// Guesses units from the skeleton's size. The longest joint-to-joint path through the rest-pose
// bones (fingertip to toe) is about 1.5 standing heights for a human, whatever the pose of the
// rest skeleton; the unit that reads that height closest to 1.7 m wins. When even that reading is
// outside 1.26-2.3 m the file likely uses a unit of its own, and the reason says so.
UnitsDecision detectUnits(const Clip& clip);

}  // namespace mocast::motion
