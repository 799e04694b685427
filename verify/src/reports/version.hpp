#pragma once
// Versions written into every report.

#include <string>

namespace mintime {

/// mintime's own version, from the top-level CMakeLists.txt.
std::string mintime_version();
/// Eigen's version as "major.minor.patch".
std::string eigen_version();
/// The compiler that built mintime.
std::string compiler_version();

}  // namespace mintime
