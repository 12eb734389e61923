#pragma once
// The files naowalk reads when no flag names one (the robot model and profile of urdf/), found
// wherever naowalk runs from: next to the executable (a build folder holds the link urdf -> the
// source's urdf/), else in the installed data folder (<prefix>/share/naowalk beside
// <prefix>/bin), else relative to the working directory.

#include <string>

namespace naowalk::app {

// The first existing of <executable's folder>/relative and <data folder>/relative; relative
// itself when neither exists.
std::string DataFile(const std::string& relative);

}  // namespace naowalk::app
