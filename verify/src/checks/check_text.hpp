#pragma once
// Text helpers of the reports and the checks' details. Private to verify/.

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>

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

/// Bytes from an input, fit for a message: in single quotes, at most `limit` of them ("…" after
/// a cut), printable ASCII as it is and every other byte (a control character, UTF-8, NUL) as \xNN.
std::string quoted_bytes(std::string_view text, std::size_t limit = 20);

}  // namespace mintime::detail
