#pragma once
// Text helpers of the reports and the checks' details. Private to verify/.

#include <Eigen/Core>
#include <optional>
#include <string>

namespace mintime::detail {

/// A CSV field: format_value, or empty for NaN (nothing measured).
std::string csv_number(double value);

/// A CSV field as csv_number writes it (empty is NaN; "inf", "-inf", "nan" as written); nullopt
/// for anything else.
std::optional<double> csv_field_number(const std::string& field);

/// "(x0, x1, …)" with format_value.
std::string format_state(const Eigen::VectorXd& x);

}  // namespace mintime::detail
