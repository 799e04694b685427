#pragma once
// Validation errors that name the offending field and its value.

#include <stdexcept>
#include <string>

namespace mintime {

/// An input that failed validation; what() reads "FIELD = VALUE: REQUIREMENT".
class InvalidInput : public std::invalid_argument {
 public:
  /// Builds the message from the field's name, its value as text and the rule it broke.
  InvalidInput(std::string field, const std::string& value, const std::string& requirement);
  /// The name of the field that failed validation.
  [[nodiscard]] const std::string& field() const noexcept { return field_; }

 private:
  std::string field_;
};

/// Formats a double for messages: shortest round-trip form, "nan", "inf", "-inf".
std::string format_value(double value);

/// Throws InvalidInput unless value is finite.
void require_finite(const std::string& field, double value);
/// Throws InvalidInput unless value is finite and strictly positive.
void require_positive(const std::string& field, double value);
/// Throws InvalidInput unless value is finite and strictly negative.
void require_negative(const std::string& field, double value);
/// Throws InvalidInput unless value is finite and not negative.
void require_non_negative(const std::string& field, double value);

}  // namespace mintime
