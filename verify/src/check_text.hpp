#pragma once
// Text helpers of the reports and the checks' details. Private to verify/.

#include <Eigen/Core>
#include <string>

namespace mintime::detail {

/// printf into a string (up to 255 characters).
std::string text(const char* format, double a, double b = 0.0, double c = 0.0);

/// "(x0, x1, …)" with format_value.
std::string format_state(const Eigen::VectorXd& x);

}  // namespace mintime::detail
