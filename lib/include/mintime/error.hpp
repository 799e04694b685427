#pragma once
// Validation errors that name the offending field and its value, and output errors.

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
  /// The offending value as text.
  [[nodiscard]] const std::string& value() const noexcept { return value_; }
  /// The rule the value broke.
  [[nodiscard]] const std::string& requirement() const noexcept { return requirement_; }
  /// The same error under another name: how a command line reports a library field as its flag.
  [[nodiscard]] InvalidInput renamed(std::string field) const { return {std::move(field), value_, requirement_}; }

 private:
  std::string field_, value_, requirement_;
};

/// A computation that could not be completed -- a solver that did not converge where a result
/// is required, a recursion that did not converge, a law that gave no control, a worker process
/// that died: the command line's exit status 3, Python's mintime.SolverError. Apart from bad
/// input (InvalidInput), output (OutputError) and a bug (std::logic_error and anything else).
class NumericalFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// An output that could not be written (a file, a directory, a figure): the command line's
/// exit status 4, apart from bad input (2) and a solver or numerical failure (3).
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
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
/// Throws InvalidInput unless value is finite and within [low, high] (a physical scale, in `unit`).
void require_between(const std::string& field, double value, double low, double high, const std::string& unit);

}  // namespace mintime
