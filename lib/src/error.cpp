#include "mintime/error.hpp"

#include <charconv>
#include <cmath>

namespace mintime {

InvalidInput::InvalidInput(std::string field, const std::string& value,
                           const std::string& requirement)
    : std::invalid_argument(field + " = " + value + ": " + requirement),
      field_(std::move(field)),
      value_(value),
      requirement_(requirement) {}

std::string format_value(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

void require_finite(const std::string& field, double value) {
  if (!std::isfinite(value)) throw InvalidInput(field, format_value(value), "must be finite");
}

void require_positive(const std::string& field, double value) {
  if (!std::isfinite(value) || value <= 0.0)
    throw InvalidInput(field, format_value(value), "must be finite and positive");
}

void require_negative(const std::string& field, double value) {
  if (!std::isfinite(value) || value >= 0.0)
    throw InvalidInput(field, format_value(value), "must be finite and negative");
}

void require_non_negative(const std::string& field, double value) {
  if (!std::isfinite(value) || value < 0.0)
    throw InvalidInput(field, format_value(value), "must be finite and non-negative");
}

void require_between(const std::string& field, double value, double low, double high, const std::string& unit) {
  require_finite(field, value);
  if (!(value >= low && value <= high))
    throw InvalidInput(field, format_value(value),
                       "must be between " + format_value(low) + " and " + format_value(high) + " " + unit);
}

}  // namespace mintime
