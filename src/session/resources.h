// Where mocast's own files are at run time (configs/, assets/, shaders/): $MOCAST_HOME, or the
// source tree above the build folder, or an installed share/mocast.
#pragma once

#include <string>

namespace mocast::app {

// The folder holding configs/ and assets/ ("" if none is found).
std::string resourceRoot();
// resourceRoot() + "/" + relative.
std::string resourcePath(const std::string& relative);

}  // namespace mocast::app
