#pragma once
// Text helpers of the reports and the checks' details. Private to verify/.

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

namespace mintime::detail {

/// A number exactly as JSON can hold it: NaN as null, an infinity as "inf" / "-inf".
nlohmann::json exact_json(double value);

/// The number exact_json wrote; InvalidInput naming `field` for anything else.
double exact_number(const nlohmann::json& json, const std::string& field);

/// A CSV field: format_value, or empty for NaN (nothing measured).
std::string csv_number(double value);

/// A CSV field as csv_number writes it (empty is NaN; "inf", "-inf", "nan" as written); nullopt
/// for anything else.
std::optional<double> csv_field_number(const std::string& field);

/// "(x0, x1, …)" with format_value.
std::string format_state(const Eigen::VectorXd& x);

}  // namespace mintime::detail
