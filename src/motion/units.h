// Length units and up axis of a clip, detected from the rest pose and overridable. Inside mocast
// positions are millimetres; conversion happens once, after forward kinematics.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace mocast::motion {

struct Clip;

enum class Units { Millimetre, Centimetre, Metre, Inch, Foot, CmuUnit };
inline constexpr Units kAllUnits[] = {Units::Millimetre, Units::Centimetre, Units::Metre,
                                      Units::Inch,       Units::Foot,       Units::CmuUnit};
enum class UpAxis { Y, Z };

std::string_view unitsName(Units u);  // "mm", "cm", "m", "in", "ft", "cmu"
std::optional<Units> parseUnits(std::string_view s);
double millimetresPer(Units u);
std::string_view upAxisName(UpAxis a);  // "y", "z"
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
